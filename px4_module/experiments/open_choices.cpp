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

// The open choices of docs/control-law.md, measured on the core's reduced model
// (test_support/closed_loop_run) through the paper's three faults: experiments, not unit
// tests (`make experiments`). DESIGN.md section 5 quotes the lines they print; each asserts
// what the choice rests on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closed_loop_run.hpp"
#include "controller_type.hpp"
#include "stack_params.hpp"

using namespace ftppc;
using namespace ftppc::test;

namespace
{
void printChoice(const char *label, const RunResult &r)
{
	std::printf("[open choice] %-44s worst |err|/bound after the event: mu %.3f alpha %.3f beta %.3f%s\n", label,
		    static_cast<double>(r.max_ratio_after[0]), static_cast<double>(r.max_ratio_after[1]),
		    static_cast<double>(r.max_ratio_after[2]), r.finite ? "" : "  (not finite)");
}
}  // namespace

TEST(OpenChoices, NetworkSizeAndWidth)
{
	float chosen = 0.f;

	for (int nodes : {9, 25, 49}) {
		for (float width : {0.5f, 1.f, 2.f}) {
			RunOptions o;
			o.faults = true;
			o.nn_nodes = nodes;
			o.nn_width = width;
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "network N %d width %.1f", nodes, static_cast<double>(width));
			printChoice(label, r);

			if (nodes == 25 && width == 1.f) { chosen = worst(r); }
		}
	}

	// Input scaling: how far s' and the rates reach across the centres.
	for (float sc : {5.f, 80.f}) {
		RunOptions o;
		o.faults = true;
		o.nn_sdot_scale = sc;
		char label[64];
		std::snprintf(label, sizeof label, "network input s'/%.0f (default /20)", static_cast<double>(sc));
		printChoice(label, run(o));
	}

	for (float sc : {0.1f, 2.f}) {
		RunOptions o;
		o.faults = true;
		o.nn_rate_scale_radps = sc;
		char label[64];
		std::snprintf(label, sizeof label, "network input x2/%.1f rad/s (default /0.5)", static_cast<double>(sc));
		printChoice(label, run(o));
	}
	RunOptions off;
	off.faults = true;
	off.k6 = 0.f;
	const RunResult r = run(off);
	printChoice("network off (k6 = 0), observer only", r);
	EXPECT_LT(chosen, 1.f);
}

TEST(OpenChoices, LoopRateAndFilterCutoff)
{
	for (int steps : {10, 4, 2, 1}) {
		RunOptions o;
		o.faults = true;
		o.plant_steps_per_control = steps;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "loop rate %d Hz (forward Euler)", 1000 / steps);
		printChoice(label, r);
		EXPECT_TRUE(r.finite);
		EXPECT_LT(worst(r), 1.f) << label;
	}

	for (float hz : {5.f, 10.f, 20.f, 40.f}) {
		RunOptions o;
		o.faults = true;
		o.lpf_hz = hz;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "Butterworth cutoff %.0f Hz", static_cast<double>(hz));
		printChoice(label, r);
		EXPECT_LT(worst(r), 1.f) << label;  // the choice rests on the cutoff not mattering
	}
}

TEST(OpenChoices, FaultSeverity)
{
	const float sizes[][2] = {{0.7f, 1.f}, {0.5f, 2.f}, {0.3f, 3.f}, {0.2f, 4.f}};

	for (ControllerType c : {
		     ControllerType::Pidftppc, ControllerType::PidftppcLiteral, ControllerType::Bsc,
		     ControllerType::Cascade
	     }) {
		for (const auto &sz : sizes) {
			RunOptions o;
			o.controller = c;
			o.faults = true;
			o.fault_effectiveness = sz[0];
			o.fault_bias_deg = sz[1];
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "%s, faults %.1f / %.0f deg", controllerName(c),
				      static_cast<double>(sz[0]), static_cast<double>(sz[1]));
			printChoice(label, r);
			EXPECT_TRUE(r.finite) << label;

			// Within authority (0.7 / 1 and 0.5 / 2 deg) pidftppc stays inside its bounds;
			// the comparison laws leave them at every size (DESIGN.md section 5 table).
			if (c == ControllerType::Pidftppc && sz[0] >= 0.5f) { EXPECT_LT(worst(r), 1.f) << label; }

			if (c == ControllerType::Bsc || c == ControllerType::Cascade) { EXPECT_GT(worst(r), 1.f) << label; }
		}
	}
}
TEST(OpenChoices, ReferenceShaperOmega)
{
	float at_default = 0.f, fast_no_ff = 0.f;

	for (float omega : {2.f, 4.f, 8.f}) {
		for (bool ff : {false, true}) {
			RunOptions o;
			o.feedforward = ff;
			o.duration_s = 10.f;
			o.bank_step_time_s = 5.f;
			o.bank_step_deg = 20.f;
			o.ref_omega_radps = omega;
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "pidftppc%s, bank step, shaper %.0f rad/s", ff ? " + ff" : "",
				      static_cast<double>(omega));
			printChoice(label, r);

			if (!ff && omega == StackParams{}.ref_omega_radps) { at_default = worst(r); }

			if (!ff && omega == 8.f) { fast_no_ff = worst(r); }
		}
	}
	EXPECT_LT(at_default, 0.5f);
	EXPECT_GT(fast_no_ff, 1.f);  // why the default is not faster: the paper's law leaves the bound
}

// The paper's three faults in a level 30 deg turn (faults at 15/25/35 s). In the turn the
// rudder trims at about -2.8 deg, so the rudder fault (0.5 u0 + 2 deg) is a 3.4 deg step of
// the surface that carries most of the bank pseudo-control: the observer at the paper's
// k4 = 1.5 /s is too slow to keep the 0.34 deg bank bound. ftc-hil's turn_faults scenario
// shows the same in the JSBSim plant (first exit 35.1 s there too).
TEST(OpenChoices, ObserverGainInATurn)
{
	float paper = 0.f, fast = 0.f;

	for (float k4 : {1.5f, 5.f, 15.f}) {
		RunOptions o;
		o.faults = true;
		o.duration_s = 45.f;
		o.turn_bank_deg = 30.f;
		o.k4 = k4;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "pidftppc, 30 deg turn, faults, k4 %.1f", static_cast<double>(k4));
		printChoice(label, r);
		EXPECT_TRUE(r.finite);

		if (k4 == 1.5f) { paper = worst(r); }

		if (k4 == 15.f) { fast = worst(r); }
	}

	for (float bank : {10.f, -30.f}) {
		RunOptions o;
		o.faults = true;
		o.duration_s = 45.f;
		o.turn_bank_deg = bank;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "pidftppc, %.0f deg turn, faults, k4 1.5", static_cast<double>(bank));
		printChoice(label, r);
	}

	for (float k4 : {1.5f, 15.f}) {
		for (float eff : {0.5f, 0.3f}) {
			RunOptions o;  // straight flight, the paper's profile
			o.faults = true;
			o.k4 = k4;
			o.fault_effectiveness = eff;
			o.fault_bias_deg = eff < 0.4f ? 3.f : 2.f;
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "pidftppc, straight, faults %.1f / %.0f deg, k4 %.1f",
				      static_cast<double>(eff), static_cast<double>(o.fault_bias_deg), static_cast<double>(k4));
			printChoice(label, r);

			if (eff == 0.5f) { EXPECT_LT(worst(r), 1.f) << label; }
		}
	}
	RunOptions b;
	b.controller = ControllerType::Bsc;
	b.faults = true;
	b.duration_s = 45.f;
	b.turn_bank_deg = 30.f;
	printChoice("bsc, 30 deg turn, faults", run(b));
	EXPECT_GT(paper, 1.f);
	EXPECT_LT(fast, 1.f);
}

// Recovery after the bound (FTC_RECOV_RATE, DESIGN.md): inside 0.9 of the bound it changes
// nothing; past it, the controller keeps a barrier and the excursion stays small.
TEST(OpenChoices, RecoveryAfterTheBound)
{
	struct Case { const char *name; float bank_deg; float eff; float bias_deg; };
	const Case cases[] = {{"straight, faults 0.5 / 2 deg", 0.f, 0.5f, 2.f},
		{"30 deg turn, faults 0.5 / 2 deg", 30.f, 0.5f, 2.f},
		{"straight, faults 0.3 / 3 deg", 0.f, 0.3f, 3.f}
	};

	for (const Case &c : cases) {
		float by_rate[4] = {};
		const float rates[4] = {0.f, 0.5f, 1.f, 2.f};

		for (int k = 0; k < 4; k++) {
			RunOptions o;
			o.faults = true;
			o.duration_s = c.bank_deg != 0.f ? 45.f : 60.f;
			o.turn_bank_deg = c.bank_deg;
			o.fault_effectiveness = c.eff;
			o.fault_bias_deg = c.bias_deg;
			o.recovery_rate_per_s = rates[k];
			const RunResult r = run(o);
			char label[80];
			std::snprintf(label, sizeof label, "pidftppc, %s, recovery %.1f /s", c.name, static_cast<double>(rates[k]));
			printChoice(label, r);
			ASSERT_TRUE(r.finite);
			by_rate[k] = worst(r);
		}

		if (by_rate[0] < 0.9f) {
			for (int k = 1; k < 4; k++) { EXPECT_EQ(by_rate[k], by_rate[0]) << c.name; }  // never engaged

		} else {
			EXPECT_LT(by_rate[2], 0.6f * by_rate[0]) << c.name;
		}
	}
}

// docs/control-law.md 1 (open): chi', gamma' from the measured acceleration (the core's way) or
// from the model-based eq. 12. The plant's flight path here follows eq. 12 (alpha and beta
// excursions bend it); the stack is handed either the true acceleration (exact or with
// noise) or the acceleration eq. 12 implies with what a controller would know: the nominal
// lift and side force, and thrust known exactly, not at all, or with the lift 10 % off.
TEST(OpenChoices, PathRatesMeasuredVsModel)
{
	struct Est { const char *name; PathEstimate est; float noise; };
	const Est ests[] = {{"measured, exact", PathEstimate::Measured, 0.f},
		{"measured, noise 0.05 m/s^2", PathEstimate::MeasuredNoisy, 0.05f},
		{"measured, noise 0.5 m/s^2", PathEstimate::MeasuredNoisy, 0.5f},
		{"eq. 12, thrust known", PathEstimate::Eq12, 0.f},
		{"eq. 12, thrust 0", PathEstimate::Eq12NoThrust, 0.f},
		{"eq. 12, lift 10 % high", PathEstimate::Eq12Lift10, 0.f},
		{"none (d1 = d2 = 0)", PathEstimate::Zero, 0.f}
	};
	struct Case { const char *name; float turn_deg; float k4; bool faults; float bank_step_deg; };
	const Case cases[] = {{"straight, paper faults", 0.f, 1.5f, true, 0.f},
		{"30 deg turn, faults, k4 15", 30.f, 15.f, true, 0.f},
		{"20 deg bank step, no fault", 0.f, 1.5f, false, 20.f}
	};
	RunResult results[3][7];

	for (const Case &c : cases) {
		for (const Est &e : ests) {
			RunOptions o;
			o.path_forces = true;
			o.path_estimate = e.est;
			o.accel_noise_mps2 = e.noise;
			o.faults = c.faults;
			o.k4 = c.k4;
			o.turn_bank_deg = c.turn_deg;
			o.duration_s = c.turn_deg != 0.f ? 45.f : (c.faults ? 60.f : 10.f);

			if (c.bank_step_deg != 0.f) {
				o.bank_step_time_s = 5.f;
				o.bank_step_deg = c.bank_step_deg;
			}

			const RunResult r = run(o);
			std::printf("[open choice] path rates, %-27s %-27s d1 err rms %.4f max %.4f, d2 err rms %.4f max %.4f rad/s;"
				    " worst |err|/bound after the event mu %.3f alpha %.3f beta %.3f; gamma at end %.2f deg\n", c.name, e.name,
				    static_cast<double>(r.chi_dot_err_rms), static_cast<double>(r.chi_dot_err_max),
				    static_cast<double>(r.gamma_dot_err_rms), static_cast<double>(r.gamma_dot_err_max),
				    static_cast<double>(r.max_ratio_after[0]), static_cast<double>(r.max_ratio_after[1]),
				    static_cast<double>(r.max_ratio_after[2]), static_cast<double>(r.gamma_end_deg));
			EXPECT_TRUE(r.finite);
			results[&c - cases][&e - ests] = r;
		}
	}

	for (int c = 0; c < 3; c++) {
		const RunResult *r = results[c];
		// Tracking of d1, d2: exact both ways when everything is known; the measured route with
		// estimator-grade noise (0.05 m/s^2) beats eq. 12 without thrust on gamma', and eq. 12
		// with a 10 % lift error is off by about 0.1 g / V = 0.04 rad/s.
		EXPECT_LT(r[0].gamma_dot_err_max, 1e-4f) << cases[c].name;
		EXPECT_LT(r[3].gamma_dot_err_max, 1e-4f) << cases[c].name;
		EXPECT_LT(r[1].gamma_dot_err_rms, 0.6f * r[4].gamma_dot_err_rms) << cases[c].name;
		EXPECT_GT(r[5].gamma_dot_err_rms, 0.03f) << cases[c].name;
		EXPECT_LT(r[2].gamma_dot_err_rms, 0.5f * r[5].gamma_dot_err_rms) << cases[c].name;

		// In the closed loop the choice hardly matters: the observer absorbs a d1/d2 error as
		// a slow disturbance of x1' (every estimate within 0.03 of the exact one).
		for (int e = 1; e < 6; e++) {
			EXPECT_NEAR(worst(r[e]), worst(r[0]), 0.03f) << cases[c].name << " " << ests[e].name;
		}
	}

	// Leaving d1, d2 out altogether does show: in a bank chi' = g tan(mu) / V is large and
	// enters beta' through f1 (the sideslip error of the bank step grows several-fold).
	EXPECT_GT(results[2][6].max_ratio_after[2], 3.f * results[2][0].max_ratio_after[2]);
	EXPECT_GT(results[1][6].max_ratio_after[2], results[1][0].max_ratio_after[2] + 0.03f);
}
