/****************************************************************************
 *
 *   Copyright (c) 2026 The PIDFTPPC project authors. All rights reserved.
 *
 * Redistribution and use in source and binary forms, with or without
 * modification, are permitted provided that the following conditions
 * are met:
 *
 * 1. Redistributions of source code must retain the above copyright
 *    notice, this list of conditions and the following disclaimer.
 * 2. Redistributions in binary form must reproduce the above copyright
 *    notice, this list of conditions and the following disclaimer in
 *    the documentation and/or other materials provided with the
 *    distribution.
 * 3. Neither the name of the copyright holder nor the names of its
 *    contributors may be used to endorse or promote products derived
 *    from this software without specific prior written permission.
 *
 * THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 * "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 * LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 * FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 * COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 * INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 * BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS
 * OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED
 * AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 * LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 * ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 * POSSIBILITY OF SUCH DAMAGE.
 *
 ****************************************************************************/

// The sizes of an injected FAILURE_TYPE_WRONG per surface (FTC_FLT_*), and their
// parameter rows (module.yaml's group "FTPPC Fault Injection", generated into
// kFaultParamInfo). The shells serve these rows after the core's; the control law never
// reads them.
#pragma once

#include <cstddef>

#include "../core/math3.hpp"
#include "../core/param_info.hpp"
#include "ftppc_params.hpp"

namespace ftppc
{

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
