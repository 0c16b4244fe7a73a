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

// Closed loop on the core's own reduced model at a fixed flight condition
// (x1' = f1 + g1 x2, x2' = f2 + g2 u; V = 25 m/s, level, chi' = gamma' = 0), flown by
// test_support/closed_loop_run (the stack as a shell drives it, the fault stage between the
// stack and the plant, RK4 at 1 kHz, control at 250 Hz).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "closed_loop_run.hpp"
#include "controller_type.hpp"
#include "stack_params.hpp"

using namespace ftppc;
using namespace ftppc::test;

namespace
{

// Largest |e' + k8 e + W^T phi + D^| / |k8 e| over 0.3 s after a body-rate kick at 2 s,
// e' by the forward difference of the logged e. With the model exact and no fault,
// eq. 34 says e' = -k8 e + W~^T phi + D~ and the true F is the nominal F, so
// W~^T phi + D~ = -(W^T phi + D^): the residual is only the sampling's.
float eq34Residual(bool feedforward, int plant_steps_per_control, float &apparent_rate_mu)
{
	RunOptions o;
	o.feedforward = feedforward;
	o.duration_s = 2.5f;
	o.rate_kick_time_s = 2.f;
	o.rate_kick_radps = {0.02f, 0.02f, -0.02f};
	o.plant_steps_per_control = plant_steps_per_control;
	const RunResult r = run(o);
	EXPECT_TRUE(r.finite);
	const Vec3f k8 = StackParams{}.pid.k8;
	float worst = 0.f;
	size_t k0 = 0;

	while (k0 < r.t.size() && r.t[k0] < 2.f - 1e-4f) { k0++; }

	for (size_t k = k0; k + 1 < r.t.size() && r.t[k] < 2.3f; k++) {
		const float h = r.t[k + 1] - r.t[k];

		for (int i = 0; i < 3; i++) {
			const float e_dot = (r.e[k + 1](i) - r.e[k](i)) / h;
			const float scale = std::fabs(k8(i) * r.e[k](i));

			if (scale < 0.2f * std::fabs(k8(i) * r.e[k0](i))) { continue; }  // only while e is large

			const float res = std::fabs(e_dot + k8(i) * r.e[k](i) + r.learned[k](i)) / scale;

			if (std::getenv("FTPPC_TRACE") != nullptr) {
				std::printf("k %zu axis %d e %.4g edot %.4g k8e %.4g learned %.4g res %.3f\n", k, i,
					    static_cast<double>(r.e[k](i)), static_cast<double>(e_dot),
					    static_cast<double>(k8(i) * r.e[k](i)), static_cast<double>(r.learned[k](i)),
					    static_cast<double>(res));
			}

			worst = std::fmax(worst, res);
		}
	}

	const size_t k1 = k0 + static_cast<size_t>(0.02f / (r.t[k0 + 1] - r.t[k0]) + 0.5f);
	apparent_rate_mu = -std::log(r.e[k1].x / r.e[k0].x) / (r.t[k1] - r.t[k0]);
	return worst;
}

}  // namespace

TEST(ClosedLoop, FilteredErrorDecaysAtK8WithFeedForward)
{
	float rate250, rate1k, rate_noff;
	const float res250 = eq34Residual(true, 4, rate250);
	const float res1k = eq34Residual(true, 1, rate1k);
	const float res_noff = eq34Residual(false, 4, rate_noff);
	std::printf("[closed loop] eq. 34 residual |e' + k8 e + W^T phi + D^| / |k8 e|: ff on 250 Hz %.3f, "
		    "ff on 1 kHz %.3f, ff off 250 Hz %.3f\n", static_cast<double>(res250), static_cast<double>(res1k),
		    static_cast<double>(res_noff));
	std::printf("[closed loop] apparent decay rate of e_mu over the first 20 ms: %.1f 1/s (250 Hz), "
		    "%.1f 1/s (1 kHz); k8 = 20\n", static_cast<double>(rate250), static_cast<double>(rate1k));
	// The residual is the zero-order hold's: e' drifts within a sample at about (2 k1 + k8),
	// so it is first order in dt (4x smaller at 4x the rate) and its Richardson extrapolation,
	// the continuous-time residual, is zero: eq. 34 holds exactly.
	const float continuous = (4.f * res1k - res250) / 3.f;
	std::printf("[closed loop] eq. 34 residual extrapolated to continuous time: %.4f\n", static_cast<double>(continuous));
	EXPECT_LT(res250, 0.3f);
	EXPECT_LT(res1k, 0.08f);
	EXPECT_GT(res250 / res1k, 3.f);
	EXPECT_LT(res250 / res1k, 5.f);
	EXPECT_LT(std::fabs(continuous), 0.02f);
	// Without the feed-forward the nominal F (trim moment, xi/eps terms) is not cancelled.
	EXPECT_GT(res_noff, 10.f);
}

namespace
{

struct DecayFit {
	Vec3f rate_per_s;      // -slope of the least-squares line through ln|e_i| over the window
	Vec3f max_misfit;      // largest |ln|e_i| - line| in the window (0: a pure exponential)
	int samples{0};
};

// e after a body-rate kick at 2 s, fault-free, model exact, feed-forward on: the decay rate
// of each axis by a log-linear least-squares fit over the first 0.1 s (two time constants
// of k8 = 20 /s, e falls to 14 %; the kick sample itself is the window's first point).
DecayFit fitDecay(int plant_steps_per_control, float k6, bool observer)
{
	RunOptions o;
	o.feedforward = true;
	o.k6 = k6;
	o.observer = observer;
	o.duration_s = 2.2f;
	o.rate_kick_time_s = 2.f;
	o.rate_kick_radps = {0.02f, 0.02f, -0.02f};
	o.plant_steps_per_control = plant_steps_per_control;
	const RunResult r = run(o);
	EXPECT_TRUE(r.finite);
	size_t k0 = 0;

	while (k0 < r.t.size() && r.t[k0] < 2.f - 1e-4f) { k0++; }

	DecayFit f;

	for (int i = 0; i < 3; i++) {
		double n = 0., st = 0., sy = 0., stt = 0., sty = 0.;

		for (size_t k = k0; k < r.t.size() && r.t[k] <= 2.1f + 1e-4f; k++) {
			const double t = static_cast<double>(r.t[k] - r.t[k0]);
			const double y = std::log(std::fabs(static_cast<double>(r.e[k](i))));
			n += 1.;
			st += t;
			sy += y;
			stt += t * t;
			sty += t * y;
		}

		const double slope = (n * sty - st * sy) / (n * stt - st * st);
		const double icpt = (sy - slope * st) / n;
		double misfit = 0.;

		for (size_t k = k0; k < r.t.size() && r.t[k] <= 2.1f + 1e-4f; k++) {
			const double t = static_cast<double>(r.t[k] - r.t[k0]);
			const double y = std::log(std::fabs(static_cast<double>(r.e[k](i))));
			misfit = std::fmax(misfit, std::fabs(y - (icpt + slope * t)));
		}

		f.rate_per_s(i) = static_cast<float>(-slope);
		f.max_misfit(i) = static_cast<float>(misfit);
		f.samples = static_cast<int>(n);
	}

	return f;
}

void printFit(const char *label, int hz, const DecayFit &f)
{
	std::printf("[closed loop] decay of e, %-36s %4d Hz: rate mu %.2f alpha %.2f beta %.2f 1/s"
		    "  (max |ln e - fit| %.4f %.4f %.4f, %d samples)\n", label, hz, static_cast<double>(f.rate_per_s(0)),
		    static_cast<double>(f.rate_per_s(1)), static_cast<double>(f.rate_per_s(2)),
		    static_cast<double>(f.max_misfit(0)), static_cast<double>(f.max_misfit(1)),
		    static_cast<double>(f.max_misfit(2)), f.samples);
}

}  // namespace

// The claim checked: with no fault and the feed-forward on, e decays at rate k8 as eq. 34 predicts.
// Eq. 34 is e' = -k8 e + W~^T phi + D~; with the model exact and fed forward the true F is
// the nominal one, so with nothing learned acting (k6 = 0 keeps W^ = 0, FTC_DOB_EN = 0 keeps
// D^ = 0) it is e' = -k8 e: a pure exponential at k8. Measured directly, by a log-linear fit.
TEST(ClosedLoop, FilteredErrorDecayRateIsK8WithoutLearning)
{
	const Vec3f k8 = StackParams{}.pid.k8;
	const int steps[4] = {1, 2, 4, 8};  // control at 1000, 500, 250, 125 Hz (plant 1 kHz RK4)
	DecayFit fit[4];

	for (int r = 0; r < 4; r++) {
		fit[r] = fitDecay(steps[r], 0.f, false);
		printFit("k6 = 0, observer off (eq. 34: k8)", 1000 / steps[r], fit[r]);
	}

	// The zero-order hold: u0 is computed from e_k and held for dt while the rest of e'
	// (2 k1 k2 s' + k1^2 k2 s and F, which the command cancels only at the sample) moves on,
	// so the sampled loop's rate differs from k8 by a term first order in dt (about
	// k8 k1 dt: e' drifts within the sample at about 2 k1 times the held command, and the
	// hold adds half of it). First order means the deviation doubles with dt: Richardson's
	// 2 rate(1 kHz) - rate(500 Hz) is the continuous-time rate, and the 250 Hz deviation is
	// 4 times the 1 kHz one. That is the 250 Hz tolerance: 4 x (2 % at 1 kHz) = 8 %, +-2 %.
	for (int i = 0; i < 3; i++) {
		const double k8i = static_cast<double>(k8(i));
		const double r1k = static_cast<double>(fit[0].rate_per_s(i));
		const double r500 = static_cast<double>(fit[1].rate_per_s(i));
		const double r250 = static_cast<double>(fit[2].rate_per_s(i));
		const double r125 = static_cast<double>(fit[3].rate_per_s(i));
		const double rate0 = 2. * r1k - r500;
		const double doubling = (r250 - rate0) / (r500 - rate0);
		std::printf("[closed loop] decay of e, axis %d: continuous-time rate (2 r1k - r500) %.3f 1/s = k8 %+.2f %%; "
			    "k8 %+.2f %% at 1 kHz, %+.2f %% at 500 Hz, %+.2f %% at 250 Hz, %+.2f %% at 125 Hz; "
			    "(r250 - r0) / (r500 - r0) = %.2f (2 if first order in dt)\n",
			    i, rate0, 100. * (rate0 - k8i) / k8i, 100. * (r1k - k8i) / k8i, 100. * (r500 - k8i) / k8i,
			    100. * (r250 - k8i) / k8i, 100. * (r125 - k8i) / k8i, doubling);
		// A pure exponential (the log is a line within 2 %) ...
		EXPECT_LT(fit[0].max_misfit(i), 0.02f) << "axis " << i;
		// ... at k8 within 3 % at 1 kHz, and at k8 within 0.5 % in continuous time.
		EXPECT_NEAR(r1k, k8i, 0.03 * k8i) << "axis " << i;
		EXPECT_NEAR(rate0, k8i, 0.005 * k8i) << "axis " << i;
		// 250 Hz: the hold's first-order term (doubling per halving of the rate), within 10 %.
		EXPECT_NEAR(doubling, 2., 0.2) << "axis " << i;
		EXPECT_NEAR(r250, k8i, 0.10 * k8i) << "axis " << i;
		EXPECT_GT(r250, r500);  // the hold speeds the sampled decay, it does not slow it
	}

	// With the learning on (the paper's k6 = 10 and/or the observer) e does not decay at k8:
	// the learned terms answer e within the decay (H2's apparent 27 /s); eq. 34 still holds
	// as an identity (FilteredErrorDecaysAtK8WithFeedForward).
	printFit("k6 = 0, observer on", 1000, fitDecay(1, 0.f, true));
	printFit("k6 = 0, observer on", 250, fitDecay(4, 0.f, true));
	const DecayFit paper1k = fitDecay(1, 10.f, true);
	printFit("paper gains (k6 = 10, observer on)", 1000, paper1k);
	printFit("paper gains (k6 = 10, observer on)", 250, fitDecay(4, 10.f, true));
}

namespace
{
// Settling time of axis i: the end of the last control step at which |x~_i| was above
// tol times its initial value (the paper's initial errors), -1 if it never settles.
float settlingTime(const RunResult &r, int i, float tol)
{
	const float band = tol * std::fabs(r.error.front()(i));

	for (size_t k = r.error.size(); k-- > 0;) {
		if (std::fabs(r.error[k](i)) > band) {
			return k + 1 < r.error.size() ? r.t[k + 1] : -1.f;
		}
	}

	return 0.f;
}
}  // namespace

// docs/control-law.md 4.6: the feed-forward speeds fault-free settling into a tight band.
// From the paper's initial errors, no fault, the default gains.
TEST(ClosedLoop, SettlingWithAndWithoutFeedForward)
{
	const char *axis[3] = {"mu", "alpha", "beta"};
	float settle[2][2][3];  // [ff][tolerance 5 %, 2 %][axis], 250 Hz
	float overshoot[2][3];  // [ff][axis], 250 Hz, fraction of the initial error

	for (int ff = 0; ff < 2; ff++) {
		for (int steps : {4, 1}) {
			RunOptions o;
			o.feedforward = ff != 0;
			o.duration_s = 5.f;
			o.plant_steps_per_control = steps;
			const RunResult r = run(o);
			ASSERT_TRUE(r.finite);

			for (int i = 0; i < 3; i++) {
				const float s5 = settlingTime(r, i, 0.05f);
				const float s2 = settlingTime(r, i, 0.02f);
				float os = 0.f;

				for (const Vec3f &e : r.error) { os = std::fmax(os, -e(i) / r.error.front()(i)); }

				std::printf("[closed loop] settling %-16s %4d Hz, %-5s from %+.2f deg: 5 %% band %.3f s, 2 %% band %.3f s"
					    ", max overshoot %.1f %%\n", ff ? "with feed-forward" : "without", 1000 / steps, axis[i],
					    static_cast<double>(r.error.front()(i) / kDegToRad), static_cast<double>(s5),
					    static_cast<double>(s2), static_cast<double>(100.f * os));

				if (steps == 4) {
					settle[ff][0][i] = s5;
					settle[ff][1][i] = s2;
					overshoot[ff][i] = os;
				}
			}
		}
	}

	// What the measurement shows (DESIGN.md 4): with the feed-forward every axis is inside
	// 2 % by 0.32 s with no overshoot worth the name; without it the learning leaves a 4-5 %
	// overshoot on mu and alpha whose tail reaches 2 % only after about 0.6 s. Into the 5 %
	// band the feed-forward is not faster (it removes the overshoot, not the rise time).
	float worst2[2] = {0.f, 0.f};

	for (int i = 0; i < 3; i++) {
		for (int ff = 0; ff < 2; ff++) {
			EXPECT_GT(settle[ff][0][i], 0.f) << axis[i];
			EXPECT_GT(settle[ff][1][i], 0.f) << axis[i];
			worst2[ff] = std::fmax(worst2[ff], settle[ff][1][i]);
		}

		EXPECT_LT(settle[1][1][i], 0.32f) << axis[i];
		EXPECT_LT(overshoot[1][i], 0.02f) << axis[i];
	}

	EXPECT_GT(overshoot[0][0], 0.03f);
	EXPECT_GT(overshoot[0][1], 0.03f);
	EXPECT_GT(worst2[0], 1.5f * worst2[1]);
	std::printf("[closed loop] settling into 2 %% (250 Hz), worst axis: %.3f s with feed-forward, %.3f s without\n",
		    static_cast<double>(worst2[1]), static_cast<double>(worst2[0]));
}

TEST(ClosedLoop, PidftppcKeepsEveryErrorInsideItsBoundsThroughThePapersFaults)
{
	RunOptions o;
	o.faults = true;
	const RunResult r = run(o);
	print("pidftppc, three faults", r);
	ASSERT_TRUE(r.finite);

	for (int i = 0; i < 3; i++) {
		EXPECT_LT(r.max_ratio[i], 1.f) << "axis " << i;
		EXPECT_EQ(r.clamp_steps[i], 0) << "axis " << i;
	}
}

TEST(ClosedLoop, PidftppcWithFeedForwardThroughThePapersFaults)
{
	RunOptions o;
	o.faults = true;
	o.feedforward = true;
	const RunResult r = run(o);
	print("pidftppc + ff, three faults", r);
	ASSERT_TRUE(r.finite);

	for (int i = 0; i < 3; i++) { EXPECT_LT(r.max_ratio[i], 1.f) << "axis " << i; }
}

TEST(ClosedLoop, LiteralFormThroughThePapersFaults)
{
	RunOptions o;
	o.controller = ControllerType::PidftppcLiteral;
	o.faults = true;
	const RunResult r = run(o);
	print("pidftppc_literal, three faults", r);
	ASSERT_TRUE(r.finite);
	// What this reduced model shows (as the full-plant simulation did): the literal form
	// leaves the bank bound at the rudder fault (45 s) and does not come back, while
	// alpha and beta stay inside.
	EXPECT_GT(r.max_ratio[0], 10.f);
	EXPECT_GE(r.first_exit_s[0], 45.f);
	EXPECT_LT(r.first_exit_s[0], 47.f);
	EXPECT_LT(r.max_ratio[1], 1.f);
	EXPECT_LT(r.max_ratio[2], 1.f);
}

TEST(ClosedLoop, ComparisonControllers)
{
	RunResult faulty[3];
	const ControllerType types[3] = {ControllerType::Bsc, ControllerType::BscSoft, ControllerType::Cascade};

	for (int c = 0; c < 3; c++) {
		RunOptions o;
		o.controller = types[c];
		o.duration_s = 15.f;
		const RunResult clean = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "%s, no fault", controllerName(types[c]));
		print(label, clean);
		ASSERT_TRUE(clean.finite);

		for (int i = 0; i < 3; i++) { EXPECT_LT(clean.max_ratio[i], 1.f) << label << " axis " << i; }

		o.faults = true;
		o.duration_s = 60.f;
		faulty[c] = run(o);
		std::snprintf(label, sizeof label, "%s, three faults", controllerName(types[c]));
		print(label, faulty[c]);
		ASSERT_TRUE(faulty[c].finite);
		EXPECT_LE(faulty[c].max_abs_u_rad, 25.f * kDegToRad + 1e-6f);
	}

	// Fair BSC (K = 20) leaves the bank bound first, at the aileron fault; alpha stays inside.
	EXPECT_GT(faulty[0].max_ratio[0], 1.f);
	EXPECT_GE(faulty[0].first_exit_s[0], 15.f);
	EXPECT_LT(faulty[0].first_exit_s[0], 16.f);
	EXPECT_LT(faulty[0].max_ratio[1], 1.f);
	// The paper's picture (alpha leaves its lower bound) appears with the soft BSC, at the elevator fault.
	EXPECT_GT(faulty[1].max_ratio[1], 1.f);
	EXPECT_TRUE(faulty[1].exit_lower[1]);
	EXPECT_GE(faulty[1].first_exit_s[1], 30.f);
	EXPECT_LT(faulty[1].first_exit_s[1], 31.f);
}

// A 20 deg bank command at 5 s (through the shaper at its default omega), no fault:
// pidftppc (with and without the feed-forward) and bsc stay inside the prescribed bounds.
TEST(ClosedLoop, BankStepTracking)
{
	for (int c = 0; c < static_cast<int>(ControllerType::Count); c++) {
		for (bool ff : {false, true}) {
			RunOptions o;
			o.controller = static_cast<ControllerType>(c);
			o.feedforward = ff;
			o.duration_s = 10.f;
			o.bank_step_time_s = 5.f;
			o.bank_step_deg = 20.f;

			if (ff && (o.controller != ControllerType::Pidftppc && o.controller != ControllerType::PidftppcLiteral)) {
				continue;  // the option belongs to the pidftppc forms
			}

			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "%s%s, 20 deg bank step", controllerName(o.controller), ff ? " + ff" : "");
			print(label, r);
			ASSERT_TRUE(r.finite);

			if (o.controller == ControllerType::Pidftppc || o.controller == ControllerType::Bsc) {
				for (int i = 0; i < 3; i++) { EXPECT_LT(r.max_ratio[i], 1.f) << label << " axis " << i; }
			}
		}
	}
}
// Reference shaper speed: a 20 deg bank step at 5 s, worst ratio from the step on.
