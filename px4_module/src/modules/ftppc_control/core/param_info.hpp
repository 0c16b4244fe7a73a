// One row of a parameter table: what a shell needs to serve a value over MAVLink or to
// find it in PX4 (names <= 16 chars, PX4's limit; descriptions <= 70 chars).
#pragma once

#include <cstdint>

namespace ftppc {

enum class ParamType : uint8_t { Float, Int32 };

struct ParamInfo {
	const char *name;
	const char *description;
	ParamType type;
	float default_value;
	float min_value;
	float max_value;
	const char *unit;   // "", "rad", "deg", "s", "1/s", ...
};

}  // namespace ftppc
