// STAND-IN (compile check only) of the uORB header PX4 generates from msg/ParameterUpdate.msg
// (subset: the fields the shell uses, PX4's names and types).
#pragma once
#include <stdint.h>
#include <uORB/uORB.h>
struct parameter_update_s {
	uint64_t timestamp;
	uint32_t instance;
};
ORB_DECLARE(parameter_update);
