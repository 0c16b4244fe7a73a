// The stack's parameter table: one row (ParamInfo) per StackParams field, in the units
// of its row (degrees for angles the user types; the core converts to radians). Shared
// by the MAVLink parameter protocol of ftppc_sitl and the PX4 shell, and checked against
// the PX4 module's module.yaml.
#pragma once

#include <cstddef>

#include "param_info.hpp"
#include "stack_params.hpp"

namespace ftppc {

size_t paramCount();
const ParamInfo &paramInfo(size_t index);
int paramIndex(const char *name);                         // -1 if unknown
float getParam(const StackParams &p, size_t index);
bool setParam(StackParams &p, size_t index, float value); // false if out of range

}  // namespace ftppc
