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

#include "servo_failure_command.hpp"

#include <cmath>

namespace ftppc
{

namespace
{

// A whole number in [lo, hi] (MAVLink carries these integers in float params).
bool wholeIn(float v, int lo, int hi, int &out)
{
	if (!std::isfinite(v) || v < static_cast<float>(lo) || v > static_cast<float>(hi)) { return false; }

	out = static_cast<int>(std::lround(v));
	return !(std::fabs(v - static_cast<float>(out)) > 0.f);
}

}  // namespace

FailureDecision decodeServoFailure(float unit, float type, float instance, bool injection_enabled,
				   FailureRequest &out)
{
	int unit_i = 0, type_i = 0, instance_i = 0;

	if (!wholeIn(unit, kFailureUnitSystemServo, kFailureUnitSystemServo, unit_i)) {
		return FailureDecision::NotOurs;
	}

	if (!injection_enabled) {
		return FailureDecision::Denied;
	}

	if (!wholeIn(type, 0, 255, type_i) || !wholeIn(instance, 0, kSurfaceCount, instance_i)) {
		return FailureDecision::Unsupported;
	}

	const auto t = static_cast<SurfaceFault>(type_i);

	if (t != SurfaceFault::Ok && t != SurfaceFault::Off && t != SurfaceFault::Stuck && t != SurfaceFault::Wrong) {
		return FailureDecision::Unsupported;
	}

	out.type = t;
	out.mask = instance_i == 0 ? 0x7u : static_cast<uint8_t>(1u << (instance_i - 1));
	return FailureDecision::Accepted;
}

}  // namespace ftppc
