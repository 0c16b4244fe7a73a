// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/VehicleAttitudeSetpoint.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_attitude_setpoint_s {
	uint64_t timestamp;
	float yaw_sp_move_rate;
	float q_d[4];
	float thrust_body[3];
};
ORB_DECLARE(vehicle_attitude_setpoint);
