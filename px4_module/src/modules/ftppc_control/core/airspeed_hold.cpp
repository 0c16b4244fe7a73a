#include "airspeed_hold.hpp"

#include "math3.hpp"

namespace ftppc {

float AirspeedHold::update(float airspeed_sp_mps, float airspeed_mps, float dt_s)
{
	float err = 0.f;
	if (std::isfinite(airspeed_sp_mps) && airspeed_sp_mps > 0.f && std::isfinite(airspeed_mps)) {
		err = airspeed_sp_mps - airspeed_mps;
	}
	const float unsat = _p.trim_throttle + _p.p_per_mps * err + _integral;
	const bool push_high = unsat >= 1.f && err > 0.f;
	const bool push_low = unsat <= 0.f && err < 0.f;
	if (!push_high && !push_low) {
		_integral = clampf(_integral + _p.i_per_mps_s * err * dt_s, -_p.int_max, _p.int_max);
	}
	const float thr = _p.trim_throttle + _p.p_per_mps * err + _integral;
	return std::isfinite(thr) ? clampf(thr, 0.f, 1.f) : _p.trim_throttle;
}

}  // namespace ftppc
