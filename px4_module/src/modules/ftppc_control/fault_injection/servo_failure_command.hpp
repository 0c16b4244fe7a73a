// The deciding half of fault injection, as PX4's failure_injection_manager: a
// MAV_CMD_INJECT_FAILURE (param1 unit, param2 type, param3 instance) is decoded once for
// both shells into one decision, which the shell answers with one COMMAND_ACK. Servo
// instance 1/2/3 = aileron/elevator/rudder, 0 = all three. Non-whole values are refused
// rather than rounded.
#pragma once

#include <cstdint>

#include "surface_fault.hpp"

namespace ftppc {

enum class FailureDecision : uint8_t {
	NotOurs,      // not FAILURE_UNIT_SYSTEM_SERVO: the autopilot's other injectors (or nobody) answer
	Accepted,     // apply `type` to the surfaces in `mask`
	Denied,       // failure injection disabled (SYS_FAILURE_EN 0)
	Unsupported,  // a servo, but a type or instance not implemented
};

struct FailureRequest {
	SurfaceFault type{SurfaceFault::Ok};
	uint8_t mask{0};  // bit i: surface i (0 aileron, 1 elevator, 2 rudder)
};

constexpr int kFailureUnitSystemServo = 102;  // MAVLink FAILURE_UNIT_SYSTEM_SERVO

FailureDecision decodeServoFailure(float unit, float type, float instance, bool injection_enabled,
				   FailureRequest &out);

}  // namespace ftppc
