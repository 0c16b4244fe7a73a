#include "reference_shaper.hpp"

namespace ftppc {

void ReferenceShaper::update(const Vec3f &command_rad, float dt_s, ReferenceOutput &out)
{
	if (!_initialised) {
		_x = command_rad;
		_v = Vec3f{};
		_initialised = true;
	}
	const float w = _omega;
	const Vec3f acc = (command_rad - _x) * (w * w) - _v * (2.f * w);
	out.x1d_rad = _x;
	out.x1d_dot_radps = _v;
	out.x1d_ddot_radps2 = acc;
	// Semi-implicit Euler: stable for w dt < 1, which every sane loop rate gives.
	_v += acc * dt_s;
	_x += _v * dt_s;
}

}  // namespace ftppc
