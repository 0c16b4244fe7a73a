// STAND-IN (compile check only) of the uORB header PX4 generates from msg/VehicleAirData.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct vehicle_air_data_s {
	uint64_t timestamp;
	uint64_t timestamp_sample;
	float baro_alt_meter;
	float baro_pressure_pa;
	float ambient_temperature;
	float rho;
};
ORB_DECLARE(vehicle_air_data);
