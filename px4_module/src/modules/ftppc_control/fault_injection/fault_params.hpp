// The sizes of an injected FAILURE_TYPE_WRONG per surface (FTC_FLT_*), and their
// parameter rows. The shells serve these rows after the core's; the control law never
// reads them.
#pragma once

#include <cstddef>

#include "../core/math3.hpp"
#include "../core/param_info.hpp"

namespace ftppc {

struct FaultParams {
	Vec3f effectiveness{0.5f, 0.5f, 0.5f};   // aileron, elevator, rudder, 0..1
	Vec3f bias_deg{2.f, 2.f, 2.f};
};

size_t faultParamCount();
const ParamInfo &faultParamInfo(size_t index);
int faultParamIndex(const char *name);                          // -1 if unknown
float getFaultParam(const FaultParams &p, size_t index);
bool setFaultParam(FaultParams &p, size_t index, float value);  // false if out of range

}  // namespace ftppc
