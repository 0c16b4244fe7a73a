// STAND-IN (compile check only) of the uORB header PX4 generates from msg/VehicleThrustSetpoint.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_thrust_setpoint_s {
	uint64_t timestamp;
	uint64_t timestamp_sample;
	float xyz[3];
};
ORB_DECLARE(vehicle_thrust_setpoint);
