// Backstepping on (x1, x2) with the nominal model (docs/control-law.md section 6), the paper's
// comparison: z1 = x~, x2c = g1^-1 (-K1 z1 - f1 + x1d'), z2 = x2 - x2c,
// u0 = g2^-1 (-K2 z2 - f2 + x2c' - g1^T z1), x2c' from a first-order filter of x2c.
// No integrator, so saturation needs no anti-windup beyond the clip.
#pragma once

#include "attitude_controller.hpp"

namespace ftppc {

struct BscConfig {
	float k1{20.f}, k2{20.f};
	float tau_s{0.02f};
};

class BscController final : public AttitudeController {
public:
	void setConfig(const BscConfig &c) { _c = c; _started = false; }
	void reset() override { _started = false; }
	void update(const ControlInput &in, ControlOutput &out) override;

private:
	BscConfig _c{};
	Vec3f _x2c_filtered;
	Vec3f _u_last;
	bool _started{false};
};

}  // namespace ftppc
