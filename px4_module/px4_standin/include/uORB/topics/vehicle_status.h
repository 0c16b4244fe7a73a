// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/VehicleStatus.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_status_s {
	uint64_t timestamp;
	uint8_t arming_state;
	uint8_t nav_state;
	uint8_t vehicle_type;
	bool is_vtol;
	bool is_vtol_tailsitter;
	bool in_transition_mode;
	static constexpr uint8_t VEHICLE_TYPE_UNSPECIFIED = 0;
	static constexpr uint8_t VEHICLE_TYPE_ROTARY_WING = 1;
	static constexpr uint8_t VEHICLE_TYPE_FIXED_WING = 2;
	static constexpr uint8_t ARMING_STATE_ARMED = 2;
};
ORB_DECLARE(vehicle_status);
