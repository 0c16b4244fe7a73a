// Simulator side of ftppc_sitl: lockstep on HIL_SENSOR.time_usec, as PX4 SITL.
// HIL_STATE_QUATERNION, WIND_COV, HIL_GPS and FTPPC_REFERENCE are stored as they come;
// each HIL_SENSOR then runs exactly one control step with the latest of them (the
// simulator sends them before that step's HIL_SENSOR) and queues FTPPC_STATUS followed
// by HIL_ACTUATOR_CONTROLS.
#pragma once

#include <cstdint>

#include "control_stack.hpp"
#include "links.hpp"
#include "surface_fault_stage.hpp"
#include "sitl_mavlink.hpp"

namespace ftppc_sitl {

// Pure conversions from simulator messages to the core's Measurement (unit-tested).
ftppc::Vec3f nedAcceleration(const ftppc::Quatf &q_body_to_ned, const ftppc::Vec3f &specific_force_body_mps2);
float airDensity(float abs_pressure_hpa, float temperature_degc);  // ideal gas, dry air

// HIL_ACTUATOR_CONTROLS channel map (documented in README.md):
// controls[0] aileron, [1] elevator, [2] rudder: applied deflection / surface limit, [-1, 1];
// controls[3] throttle, [0, 1]; the other channels 0.
constexpr int kAileronChannel = 0;
constexpr int kElevatorChannel = 1;
constexpr int kRudderChannel = 2;
constexpr int kThrottleChannel = 3;

enum class StepResult { NoStep, Stepped, ProtocolError };

class SimBridge {
public:
	SimBridge(ftppc::ControlStack &stack, ftppc::SurfaceFaultStage &faults);

	// One received message; after a step tx holds the two replies.
	StepResult onMessage(const mavlink_message_t &msg, TxBuffer &tx);
	const char *lastError() const { return _error; }

	uint64_t steps() const { return _steps; }
	// Latest attitude for GCS telemetry.
	const mavlink_hil_state_quaternion_t &state() const { return _state; }
	uint64_t lastSensorTimeUsec() const { return _last_sensor_usec; }

private:
	StepResult step(const mavlink_hil_sensor_t &sensor, TxBuffer &tx);
	ftppc::Setpoint holdSetpoint(const ftppc::Measurement &m) const;

	ftppc::ControlStack &_stack;
	ftppc::SurfaceFaultStage &_faults;

	mavlink_hil_state_quaternion_t _state{};
	bool _have_state{false};
	ftppc::Vec3f _wind_ned_mps{};
	ftppc::Setpoint _setpoint{};
	bool _have_setpoint{false};

	uint64_t _last_sensor_usec{0};
	uint64_t _steps{0};
	char _error[160]{};
};

}  // namespace ftppc_sitl
