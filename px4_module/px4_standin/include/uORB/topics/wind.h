// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/Wind.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct wind_s {
	uint64_t timestamp;
	uint64_t timestamp_sample;
	float windspeed_north;
	float windspeed_east;
	float variance_north;
	float variance_east;
};
ORB_DECLARE(wind);
