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

// The attitude controllers the stack can fly (FTC_CTRL) and their names, as the shells,
// the logs and the harness spell them. A flight build (FTPPC_BASELINES 0) has pidftppc alone.
#pragma once

#include <cstdint>

#include "build_options.hpp"

namespace ftppc
{

enum class ControllerType : int32_t {
	Pidftppc = 0,         // the paper's law with docs/control-law.md section 4 corrections
#if FTPPC_BASELINES
	PidftppcLiteral = 1,  // the law exactly as the paper writes it (reference only)
	Bsc = 2,              // backstepping, K1 = K2 = 20 (paper's comparison, fair gains)
	BscSoft = 3,          // backstepping, K = 5
	Cascade = 4,          // PX4-style attitude P -> rate PI + FF with airspeed scaling
	Count = 5
#else
	Count = 1
#endif
};

const char *controllerName(ControllerType t);              // "pidftppc", "bsc", ...
bool controllerFromName(const char *name, ControllerType &out);

}  // namespace ftppc
