// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/VehicleLocalPosition.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_local_position_s {
	uint64_t timestamp;
	uint64_t timestamp_sample;
	bool xy_valid;
	bool z_valid;
	bool v_xy_valid;
	bool v_z_valid;
	float x;
	float y;
	float z;
	float vx;
	float vy;
	float vz;
	float ax;
	float ay;
	float az;
	float heading;
};
ORB_DECLARE(vehicle_local_position);
