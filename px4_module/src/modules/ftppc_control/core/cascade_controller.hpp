// A PX4-style cascade, written fresh: attitude P on (mu, alpha, beta) -> body-rate
// set-point through the kinematics g1^-1, rate loop PI + feed-forward producing an
// angular-acceleration set-point, allocation through the model's effectiveness g2 at
// the trim airspeed (as PX4's control allocation does with its effectiveness matrix),
// airspeed scaling (V_trim/V)^2 on PI and V_trim/V on the feed-forward, surface trims.
#pragma once

#include "attitude_controller.hpp"
#include "stack_params.hpp"

namespace ftppc {

class CascadeController final : public AttitudeController {
public:
	void setConfig(const CascadeParams &c) { _c = c; _started = false; }
	void reset() override { _started = false; }
	void update(const ControlInput &in, ControlOutput &out) override;

private:
	CascadeParams _c{};
	Vec3f _integrator;
	Vec3f _rate_sp_last;  // kept when g1 cannot be inverted
	Vec3f _u_last;
	bool _sat_last[3]{false, false, false};
	bool _started{false};
};

}  // namespace ftppc
