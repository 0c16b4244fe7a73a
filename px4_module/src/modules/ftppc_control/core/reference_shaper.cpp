#include "reference_shaper.hpp"

#include <cmath>

namespace ftppc {
namespace {
constexpr float kMaxOmegaStep = 0.5f;  // w h of one Euler sub-step
constexpr float kMaxSubSteps = 16.f;   // the stack's range (50 rad/s, 0.1 s) needs 10
}  // namespace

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
	// Semi-implicit Euler: stable and free of oscillation for w h <= 0.5 (both eigenvalues
	// real, in [0, 1)); a slow loop with a fast shaper (up to 50 rad/s at 10 Hz) takes
	// equal sub-steps that keep it there.
	const float wdt = w * dt_s;
	const int n = wdt > kMaxOmegaStep ? static_cast<int>(std::ceil(std::fmin(wdt, kMaxSubSteps * kMaxOmegaStep) / kMaxOmegaStep)) : 1;
	const float h = n == 1 ? dt_s : dt_s / static_cast<float>(n);
	Vec3f a = acc;
	for (int i = 0; i < n; i++) {
		if (i > 0) { a = (command_rad - _x) * (w * w) - _v * (2.f * w); }
		_v += a * h;
		_x += _v * h;
	}
}

}  // namespace ftppc
