// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/ManualControlSetpoint.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct manual_control_setpoint_s {
	uint64_t timestamp;
	uint64_t timestamp_sample;
	bool valid;
	float roll;
	float pitch;
	float yaw;
	float throttle;
};
ORB_DECLARE(manual_control_setpoint);
