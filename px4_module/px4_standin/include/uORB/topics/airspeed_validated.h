// STAND-IN (compile check only) of the uORB header PX4 generates from msg/versioned/AirspeedValidated.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct airspeed_validated_s {
	uint64_t timestamp;
	float indicated_airspeed_m_s;
	float calibrated_airspeed_m_s;
	float true_airspeed_m_s;
};
ORB_DECLARE(airspeed_validated);
