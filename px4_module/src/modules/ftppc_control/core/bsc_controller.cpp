#include "bsc_controller.hpp"

namespace ftppc {

void BscController::update(const ControlInput &in, ControlOutput &out)
{
	const FlightState &st = in.state;
	const Vec3f z1 = st.x1_rad - in.ref.x1d_rad;
	const Mat3f &g1 = in.g1;
	const Mat3f &g2 = in.g2;
	Mat3f g1_inv, g2_inv;
	const bool ok = g1.inverse(g1_inv) && g2.inverse(g2_inv);
	if (!_started || in.first) { _u_last = Vec3f{}; }
	Vec3f u_unclipped = _u_last;
	if (ok) {
		const Vec3f x2c = g1_inv * (-z1 * _c.k1 - in.f1 + in.ref.x1d_dot_radps);
		if (!_started || in.first) {
			_x2c_filtered = x2c;
			_started = true;
		}
		const float tau = _c.tau_s > in.dt_s ? _c.tau_s : in.dt_s;
		const Vec3f x2c_dot = (x2c - _x2c_filtered) / tau;
		_x2c_filtered += x2c_dot * in.dt_s;
		const Vec3f z2 = st.x2_radps - x2c;
		u_unclipped = g2_inv * (-z2 * _c.k2 - in.model->f2(st) + x2c_dot - g1.transpose() * z1);
	}
	out = clippedOutput(u_unclipped, in.limit_rad);
	_u_last = out.u_rad;
}

}  // namespace ftppc
