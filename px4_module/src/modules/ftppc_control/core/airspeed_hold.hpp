// Throttle from an airspeed-hold PI around the trim throttle (feed-forward), with
// the integrator held while the throttle is saturated in the direction it pushes.
#pragma once

#include "stack_params.hpp"

namespace ftppc {

class AirspeedHold {
public:
	void setParams(const AirspeedHoldParams &p) { _p = p; }
	void reset() { _integral = 0.f; }
	// A non-finite or non-positive set-point holds the present airspeed.
	float update(float airspeed_sp_mps, float airspeed_mps, float dt_s);
	float integral() const { return _integral; }

private:
	AirspeedHoldParams _p{};
	float _integral{0.f};
};

}  // namespace ftppc
