// The sizes of an injected FAILURE_TYPE_WRONG per surface (FTC_FLT_*), and their
// parameter rows (module.yaml's group "FTPPC Fault Injection", generated into
// kFaultParamInfo). The shells serve these rows after the core's; the control law never
// reads them.
#pragma once

#include <cstddef>

#include "../core/math3.hpp"
#include "../core/param_info.hpp"
#include "ftppc_params.hpp"

namespace ftppc {

struct FaultParams {
	// aileron, elevator, rudder, 0..1
	Vec3f effectiveness{param_default::FTC_FLT_A_EFF, param_default::FTC_FLT_E_EFF, param_default::FTC_FLT_R_EFF};
	Vec3f bias_deg{param_default::FTC_FLT_A_BIAS, param_default::FTC_FLT_E_BIAS, param_default::FTC_FLT_R_BIAS};
};

size_t faultParamCount();
const ParamInfo &faultParamInfo(size_t index);
int faultParamIndex(const char *name);                          // -1 if unknown
float getFaultParam(const FaultParams &p, size_t index);
bool setFaultParam(FaultParams &p, size_t index, float value);  // false if out of range

}  // namespace ftppc
