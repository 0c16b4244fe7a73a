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

// Backstepping on (x1, x2) with the nominal model (docs/control-law.md section 6), the paper's
// comparison: z1 = x~, x2c = g1^-1 (-K1 z1 - f1 + x1d'), z2 = x2 - x2c,
// u0 = g2^-1 (-K2 z2 - f2 + x2c' - g1^T z1), x2c' from a first-order filter of x2c.
// No integrator, so saturation needs no anti-windup beyond the clip.
#pragma once

#include "attitude_controller.hpp"

namespace ftppc
{

struct BscConfig {
	float k1{20.f}, k2{20.f};
	float tau_s{0.02f};
};

class BscController final : public AttitudeController
{
public:
	void setConfig(const BscConfig &c) { _c = c; _started = false; }
	void reset() override { _started = false; }
	void update(const ControlInput &in, ControlOutput &out) override;

private:
	BscConfig _c{};
	Vec3f _x2c_filtered;
	Vec3f _u_last;
	bool _started{false};
};

}  // namespace ftppc
