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

// The one small interface every attitude controller of the stack implements, and the
// input the stack prepares for them (all in SI units, angles in rad).
#pragma once

#include "airframe_model.hpp"
#include "math3.hpp"
#include "prescribed_performance.hpp"
#include "reference_shaper.hpp"

namespace ftppc
{

struct ControlInput {
	float dt_s{0.004f};
	bool first{true};           // first step after reset(): initialise internal states
	FlightState state;          // x1, x2, gamma, chi', gamma', V, rho
	Vec3f f1;                   // model terms at the state, computed once per step
	Mat3f g1;
	Mat3f g2;
	Vec3f x1_dot_radps;         // f1 + g1 x2
	ReferenceOutput ref;        // x1d, x1d', x1d''
	PpfEnvelope env;            // eps(t) and its derivatives
	PpfTransform tr;            // bound check of x1 - x1d (v, ratio, flags; s and xi are the
	// controller's to compute, PrescribedPerformance::transform)
	const AirframeModel *model{nullptr};
	float limit_rad{0.436f};    // surface saturation
};

struct ControlOutput {
	Vec3f u_rad;                // after saturation
	Vec3f u_unclipped_rad;
	bool saturated[3] {false, false, false};
	Vec3f s, e, d_hat, nn_out;  // zero for controllers without them
	float w_norm{0.f};
};

class AttitudeController
{
public:
	virtual void reset() = 0;
	virtual void update(const ControlInput &in, ControlOutput &out) = 0;

protected:
	~AttitudeController() = default;
};

// Clip u to +-limit, flag the saturated surfaces. Non-finite entries become 0 (saturated).
inline Vec3f saturate(const Vec3f &u, float limit, bool saturated[3])
{
	Vec3f r;

	for (int i = 0; i < 3; i++) {
		const float v = u(i);

		if (!std::isfinite(v)) { r(i) = 0.f; saturated[i] = true; continue; }

		r(i) = clampf(v, -limit, limit);
		saturated[i] = v > limit || v < -limit;
	}

	return r;
}

// A law's whole output when it has only surfaces to report: u clipped, the flags set.
inline ControlOutput clippedOutput(const Vec3f &u_unclipped, float limit)
{
	ControlOutput out;
	out.u_rad = saturate(u_unclipped, limit, out.saturated);
	out.u_unclipped_rad = u_unclipped;
	return out;
}

}  // namespace ftppc
