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

// The applying half of fault injection, as an apply-site of PX4's failure_injection:
// between the controller's surface commands and the actuators. The control law never
// reads it; it sees a fault only through the aircraft's response.
#pragma once

#include "../core/math3.hpp"
#include "fault_params.hpp"
#include "servo_failure_command.hpp"
#include "surface_fault.hpp"

namespace ftppc
{

struct SurfaceFaultState {
	SurfaceFault type;
	float effectiveness;
	float bias_rad;
	float stuck_rad;
};

class SurfaceFaultStage
{
public:
	// surface: 0 aileron, 1 elevator, 2 rudder; others are ignored.
	void set(int surface, SurfaceFault type, float effectiveness, float bias_rad);
	// Wrong takes its sizes from FaultParams (FTC_FLT_*); Stuck, Off and Ok take none.
	void setFromParams(int surface, SurfaceFault type, const FaultParams &p);
	// An accepted request: its type on every surface of its mask.
	void inject(const FailureRequest &request, const FaultParams &p);
	// u = rho u0 + b (Wrong), held value (Stuck), 0 (Off); then clipped to +-limit_rad
	void apply(const Vec3f &commanded_rad, float limit_rad, Vec3f &applied_rad);
	const SurfaceFaultState &state(int surface) const;

private:
	SurfaceFaultState _state[kSurfaceCount] {{SurfaceFault::Ok, 1.f, 0.f, 0.f}, {SurfaceFault::Ok, 1.f, 0.f, 0.f},
		{SurfaceFault::Ok, 1.f, 0.f, 0.f}
	};
	Vec3f _last_applied;
};

}  // namespace ftppc
