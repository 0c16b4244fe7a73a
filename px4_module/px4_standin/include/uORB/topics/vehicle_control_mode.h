// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/VehicleControlMode.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_control_mode_s {
	uint64_t timestamp;
	bool flag_armed;
	bool flag_control_manual_enabled;
	bool flag_control_auto_enabled;
	bool flag_control_attitude_enabled;
	bool flag_control_rates_enabled;
	bool flag_control_allocation_enabled;
};
ORB_DECLARE(vehicle_control_mode);
