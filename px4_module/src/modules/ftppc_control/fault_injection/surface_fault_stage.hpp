// The applying half of fault injection, as an apply-site of PX4's failure_injection:
// between the controller's surface commands and the actuators. The control law never
// reads it; it sees a fault only through the aircraft's response.
#pragma once

#include "../core/math3.hpp"
#include "fault_params.hpp"
#include "servo_failure_command.hpp"
#include "surface_fault.hpp"

namespace ftppc {

struct SurfaceFaultState {
	SurfaceFault type;
	float effectiveness;
	float bias_rad;
	float stuck_rad;
};

class SurfaceFaultStage {
public:
	// surface: 0 aileron, 1 elevator, 2 rudder; others are ignored.
	void set(int surface, SurfaceFault type, float effectiveness, float bias_rad);
	// Wrong takes its sizes from FaultParams (FTC_FLT_*); Stuck, Off and Ok take none.
	void setFromParams(int surface, SurfaceFault type, const FaultParams &p);
	// An accepted request: its type on every surface of its mask.
	void inject(const FailureRequest &request, const FaultParams &p);
	// u = rho u0 + b (Wrong), held value (Stuck), 0 (Off); then clipped to +-limit_rad
	void apply(const Vec3f &commanded_rad, float limit_rad, Vec3f &applied_rad);
	const SurfaceFaultState &state(int surface) const;

private:
	SurfaceFaultState _state[kSurfaceCount]{{SurfaceFault::Ok, 1.f, 0.f, 0.f}, {SurfaceFault::Ok, 1.f, 0.f, 0.f},
						{SurfaceFault::Ok, 1.f, 0.f, 0.f}};
	Vec3f _last_applied;
};

}  // namespace ftppc
