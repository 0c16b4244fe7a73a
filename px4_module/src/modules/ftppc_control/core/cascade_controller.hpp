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

// A PX4-style cascade, written fresh: attitude P on (mu, alpha, beta) -> body-rate
// set-point through the kinematics g1^-1, rate loop PI + feed-forward producing an
// angular-acceleration set-point, allocation through the model's effectiveness g2 at
// the trim airspeed (as PX4's control allocation does with its effectiveness matrix),
// airspeed scaling (V_trim/V)^2 on PI and V_trim/V on the feed-forward, surface trims.
#pragma once

#include "attitude_controller.hpp"
#include "stack_params.hpp"

namespace ftppc
{

class CascadeController final : public AttitudeController
{
public:
	void setConfig(const CascadeParams &c) { _c = c; _started = false; }
	void reset() override { _started = false; }
	void update(const ControlInput &in, ControlOutput &out) override;

private:
	CascadeParams _c{};
	Vec3f _integrator;
	Vec3f _rate_sp_last;  // kept when g1 cannot be inverted
	Vec3f _u_last;
	bool _sat_last[3] {false, false, false};
	bool _started{false};
};

}  // namespace ftppc
