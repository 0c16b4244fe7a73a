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

// PIDFTPPC (docs/control-law.md section 4, paper eqs. 26-35): PID-type filter of the
// transformed error, composite learning (RBF network + disturbance observer + predictor),
// and u0 = (k2 xi g1 g2)^-1 (-k8 e - 2 k1 k2 s' - k1^2 k2 s + k2 xi x1d'' - W^T phi - D^).
// The corrected form (default) and the literal form differ only in the flags of
// PidftppcConfig.
#pragma once

#include "attitude_controller.hpp"
#include "butterworth_lpf.hpp"
#include "composite_learning.hpp"
#include "rbf_network.hpp"
#include "stack_params.hpp"

namespace ftppc
{

struct PidftppcConfig {
	PidftppcParams gains{};
	bool physical_units{true};      // 4.1: D^ and W^ columns follow xi_i(k)/xi_i(k-1)
	bool initial_values{true};      // 4.2: e(0) = 0, D^(0) = 0, e^(0) = e(0)
	bool clipped_to_learning{true}; // 4.3: learning sees the saturated u0
	float u_scale_rad{0.436f};      // network input scale of u0 (the surface limit)

	static PidftppcConfig corrected(const PidftppcParams &g);
	static PidftppcConfig literal(const PidftppcParams &g);
};

class PidftppcController final : public AttitudeController
{
public:
	// ppf: kl, ku and the clamp margin of the transform, which the controller runs itself
	// (on its own envelope while recovering).
	explicit PidftppcController(const PrescribedPerformance &ppf) : _ppf(ppf) {}

	void setConfig(const PidftppcConfig &c);
	void reset() override { _started = false; }
	void update(const ControlInput &in, ControlOutput &out) override;

	// The nominal part of F (the xi/eps terms of k2 s'' and k2 xi (f1' + g1' x2 + g1 f2)),
	// public for the tests.
	static Vec3f nominalF(const ControlInput &in, const PpfEnvelope &env, const PpfTransform &tr, float k2,
			      const Vec3f &w);

private:
	// The law's terms of one step, from command() to learn() and updateIntegral().
	struct Law {
		Mat3f b;                    // k2 diag(xi) g1 g2
		Mat3f b_inv;
		bool inverse_ok{false};     // false: b singular this step, the last command is kept
		float phi[kRbfMaxNodes];
		Vec3f nn;                   // W^T phi
		Vec3f d_hat;
		Vec3f known_free;           // known part of e' without the control
		Vec3f u_unclipped;
		Vec3f u;
		bool sat[3];
		Vec3f u_learn;              // what the learning sees (4.3)
	};

	// eps(t), or with recovery on the controller's own envelope in `own`.
	const PpfEnvelope &envelope(const ControlInput &in, const Vec3f &error, PpfEnvelope &own);
	void widenEnvelope(const ControlInput &in, const Vec3f &need, bool running, PpfEnvelope &own);
	void initialise(float dt_s, const Vec3f &s, const Vec3f &s_dot, const Vec3f &xi);
	void learnedTerms(const ControlInput &in, const PpfTransform &tr, const Vec3f &s_dot, const Vec3f &e, Law &law);
	void command(const ControlInput &in, const PpfEnvelope &env, const PpfTransform &tr, const Vec3f &w,
		     const Vec3f &s_dot, const Vec3f &e, Law &law);
	float learn(float dt_s, const Law &law, const Vec3f &e);
	void updateIntegral(const Vec3f &s, float dt_s, const Law &law);

	const PrescribedPerformance &_ppf;
	PidftppcConfig _c{};
	RbfNetwork _net;
	PidErrorFilter _filter;
	Predictor _predictor;
	DisturbanceObserver _observer;
	AdaptiveLaw _w;
	ButterworthLpf3 _lpf;
	Vec3f _u0_filtered;
	Vec3f _xi_prev;
	Vec3f _u_last;
	Vec3f _scale{1.f, 1.f, 1.f};  // recovery: the controller's eps is eps(t) times this (1 = the paper's)
	float _decay_dt{-1.f};
	float _decay{1.f};
	bool _started{false};
};

}  // namespace ftppc
