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

// The deciding half of fault injection, as PX4's failure_injection_manager: a
// MAV_CMD_INJECT_FAILURE (param1 unit, param2 type, param3 instance) is decoded once for
// both shells into one decision, which the shell answers with one COMMAND_ACK. Servo
// instance 1/2/3 = aileron/elevator/rudder, 0 = all three. Non-whole values are refused
// rather than rounded.
#pragma once

#include <cstdint>

#include "surface_fault.hpp"

namespace ftppc
{

enum class FailureDecision : uint8_t {
	NotOurs,      // not FAILURE_UNIT_SYSTEM_SERVO: the autopilot's other injectors (or nobody) answer
	Accepted,     // apply `type` to the surfaces in `mask`
	Denied,       // failure injection disabled (SYS_FAILURE_EN 0)
	Unsupported,  // a servo, but a type or instance not implemented
};

struct FailureRequest {
	SurfaceFault type{SurfaceFault::Ok};
	uint8_t mask{0};  // bit i: surface i (0 aileron, 1 elevator, 2 rudder)
};

constexpr int kFailureUnitSystemServo = 102;  // MAVLink FAILURE_UNIT_SYSTEM_SERVO

FailureDecision decodeServoFailure(float unit, float type, float instance, bool injection_enabled,
				   FailureRequest &out);

}  // namespace ftppc
