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

// Prescribed performance function and error transform (paper eqs. 19-24, restated in
// docs/control-law.md section 3). Per axis i: eps_i(t) decays from eps0 to epsinf at rate eta,
// the error must stay in (-kl eps, ku eps), and s = 0.5 ln((kl ku + ku v)/(kl ku - kl v))
// with v = error / eps maps that interval onto the whole real line.
#pragma once

#include "math3.hpp"

namespace ftppc
{

struct PpfConfig {
	Vec3f eta_per_s{0.2f, 0.2f, 0.2f};
	Vec3f kl{0.6f, 0.6f, 0.6f};
	Vec3f ku{0.6f, 0.6f, 0.6f};
	Vec3f eps0_rad{0.03f, 0.08f, 0.03f};
	Vec3f epsinf_rad{0.01f, 0.04f, 0.005f};
	float clamp_delta{0.01f};
};

struct PpfEnvelope {
	Vec3f eps;        // eps(t), rad
	Vec3f eps_dot;    // rad/s
	Vec3f eps_ddot;   // rad/s^2
	Vec3f lower_rad;  // -kl eps (negative)
	Vec3f upper_rad;  //  ku eps
};

struct PpfTransform {
	Vec3f s;              // transformed error (eq. 22)
	Vec3f xi;             // ds/dv / eps (derivative of eq. 22), 1/rad
	Vec3f dxi_dv;         // d xi / dv at fixed eps, 1/rad (for the feed-forward)
	bool bound_reached[3]; // the clamp acted (the error met its bound)
};

class PrescribedPerformance
{
public:
	void setConfig(const PpfConfig &c) { _c = c; _step_dt = -1.f; }
	const PpfConfig &config() const { return _c; }

	void envelope(float t_s, PpfEnvelope &out) const;
	// The same from a running decay exp(-eta t): restart() at t = 0, then advance(dt) per step
	// (one exp per axis per loop rate instead of per step).
	void restartDecay();
	void advanceDecay(float dt_s);
	void envelopeFromDecay(PpfEnvelope &out) const;
	// Transform the tracking error x1 - x1d at envelope env. Always finite.
	void transform(const Vec3f &error_rad, const PpfEnvelope &env, PpfTransform &out) const;
	// Only bound_reached, no logarithms (s, xi, dxi_dv set to 0): what the logs and the judge
	// need from every controller (they form |error| / bound themselves, from the envelope).
	void check(const Vec3f &error_rad, const PpfEnvelope &env, PpfTransform &out) const;

	// One axis, exposed for the unit tests. Returns true if the clamp was active.
	static bool transformAxis(float error, float eps, float kl, float ku, float delta,
				  float &v, float &s, float &xi, float &dxi_dv);
	// Inverse of the transform, the paper's eq. 21: v = Lambda(s).
	static float lambda(float s, float kl, float ku);

private:
	void fill(int i, float decay, PpfEnvelope &out) const;

	PpfConfig _c{};
	Vec3f _decay{1.f, 1.f, 1.f};
	Vec3f _step_factor{1.f, 1.f, 1.f};
	float _step_dt{-1.f};
};

}  // namespace ftppc
