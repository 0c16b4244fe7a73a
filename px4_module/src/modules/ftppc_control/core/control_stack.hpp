// CONTRACT between the core and its two shells (the PX4 module and ftppc_sitl).
// The core helper implements it; the shells use only what is declared here.
// Extend freely; change a signature only together with every user of it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "math3.hpp"  // Vec3f, Mat3f, Quatf: fixed-size, header-only, no heap
#include "airframe_model.hpp"
#include "airspeed_hold.hpp"
#include "bsc_controller.hpp"
#include "cascade_controller.hpp"
#include "pidftppc_controller.hpp"
#include "prescribed_performance.hpp"
#include "reference_shaper.hpp"
#include "param_info.hpp"
#include "stack_params.hpp"
#include "wind_axes.hpp"

namespace ftppc {

enum class ControllerType : int32_t {
	Pidftppc = 0,         // the paper's law with docs/control-law.md section 4 corrections
	PidftppcLiteral = 1,  // the law exactly as the paper writes it (reference only)
	Bsc = 2,              // backstepping, K1 = K2 = 20 (paper's comparison, fair gains)
	BscSoft = 3,          // backstepping, K = 5
	Cascade = 4,          // PX4-style attitude P -> rate PI + FF with airspeed scaling
	Count = 5
};

const char *controllerName(ControllerType t);              // "pidftppc", "bsc", ...
bool controllerFromName(const char *name, ControllerType &out);

// ISA sea-level density: what the core flies with when Measurement.air_density_kgpm3 is not
// usable (not finite or below 0.01 kg/m^3); the shells use it when their baro data is not.
constexpr float kIsaSeaLevelDensityKgpm3 = 1.225f;

// What any autopilot measures (PX4: vehicle_attitude, vehicle_angular_velocity,
// vehicle_local_position, airspeed_validated, wind).
struct Measurement {
	Quatf q_body_to_ned;        // Hamilton, w first (PX4 vehicle_attitude.q)
	Vec3f rates_body_radps;     // p, q, r
	Vec3f vel_ned_mps;          // ground velocity
	Vec3f accel_ned_mps2;       // kinematic acceleration (d/dt of vel_ned)
	Vec3f wind_ned_mps;         // wind estimate (zero if none)
	float airspeed_mps;         // true airspeed
	float air_density_kgpm3;    // from baro/temperature, or standard atmosphere
};

// What the pilot / mission / harness asks for.
struct Setpoint {
	float mu_rad;       // bank about the velocity vector
	float alpha_rad;    // angle of attack
	float beta_rad;     // sideslip
	float airspeed_mps; // for the throttle's airspeed hold
};

struct StackOutput {
	Vec3f surfaces_rad;   // aileron, elevator, rudder after saturation
	Vec3f surfaces_norm;  // surfaces_rad / surface limit, in [-1, 1]
	float throttle;       // [0, 1]
	bool saturated[3];
};

// Everything the logs and the judge want from one step.
struct ControllerStatus {
	float time_s;             // time since engage (the prescribed bounds' clock)
	Vec3f x1_rad;             // measured mu, alpha, beta
	Vec3f x1d_rad;            // shaped reference
	Vec3f error_rad;          // x1 - x1d
	Vec3f bound_lower_rad;    // -kl eps(t)  (negative)
	Vec3f bound_upper_rad;    //  ku eps(t)
	Vec3f s;                  // transformed error
	Vec3f e;                  // PID-type filtered error
	Vec3f d_hat;              // disturbance-observer output
	Vec3f nn_out;             // W^T phi
	float w_norm;             // Frobenius norm of W^
	Vec3f u_unclipped_rad;    // before saturation
	bool bound_reached[3];    // transform clamp active this step
	float chi_dot_radps;
	float gamma_dot_radps;
};

// Parameter table: one row (ParamInfo) per user-settable value of the stack. Shared by
// the MAVLink parameter protocol of ftppc_sitl and checked against the PX4 module's
// module.yaml.

// All parameters of the stack (controller selection, gains, prescribed performance,
// airframe model, surface limits, airspeed hold). Plain data; defaults = paper's values.
// StackParams is defined in stack_params.hpp. Values are in the units of their row
// (degrees for angles the user types); the core converts to radians internally.

size_t paramCount();
const ParamInfo &paramInfo(size_t index);
int paramIndex(const char *name);                       // -1 if unknown
float getParam(const StackParams &p, size_t index);
bool setParam(StackParams &p, size_t index, float value); // false if out of range

class ControlStack {
public:
	ControlStack();
	// Takes effect next update. A new FTC_CTRL re-engages (reset()); a changed gain restarts
	// only the controller it belongs to (the bounds' clock runs on); an identical table
	// changes nothing.
	void setParams(const StackParams &p);
	const StackParams &params() const;
	void reset();                           // re-engage: prescribed-bound clock to zero
	// One control step. dt_s > 0. Never returns non-finite output.
	void update(const Measurement &m, const Setpoint &sp, float dt_s, StackOutput &out);
	const ControllerStatus &status() const;

	// Extras for logs and tests (not needed by the shells).
	ControllerType controller() const { return _type; }
	float surfaceLimitRad() const { return _limit_rad; }
	uint32_t controllerRestarts() const { return _restarts; }  // after a non-finite internal state

private:
	void applyParams(bool pid = true, bool bsc = true, bool cascade = true);
	AttitudeController &active();

	StackParams _params{};
	ControllerType _type{ControllerType::Pidftppc};
	float _limit_rad{0.436f};
	AirframeModel _model;
	PrescribedPerformance _ppf;
	ReferenceShaper _shaper;
	PidftppcController _pid;
	BscController _bsc;
	CascadeController _cascade;
	AirspeedHold _speed;
	ControllerStatus _status{};
	WindAxesAttitude _wind_axes{};
	bool _engaged{false};
	float _time_s{0.f};
	uint32_t _restarts{0};
};

}  // namespace ftppc
