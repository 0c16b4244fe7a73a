// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/VehicleCommand.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_command_s {
	uint64_t timestamp;
	float param1;
	float param2;
	float param3;
	float param4;
	double param5;
	double param6;
	float param7;
	uint32_t command;
	uint8_t target_system;
	uint8_t target_component;
	uint8_t source_system;
	uint16_t source_component;
	uint8_t confirmation;
	bool from_external;
	static constexpr uint16_t VEHICLE_CMD_INJECT_FAILURE = 420;
	static constexpr uint8_t FAILURE_UNIT_SYSTEM_SERVO = 102;
};
ORB_DECLARE(vehicle_command);
