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

// Property test of ControlStack::update: whatever a sender, an estimator or a parameter write
// hands the core (set points, state, dt, parameters; finite, extreme or non-finite), every
// output is finite and in range, and once the inputs are sane again control returns within
// kRecoverySteps steps: flown in closed loop on the core's own model from trim, every angle is
// within kRecoveredDeg of the command and no surface is saturated. Deterministic: one seeded
// generator, so a failure reproduces exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "control_stack.hpp"
#include "param_table.hpp"

using namespace ftppc;

namespace
{

constexpr uint32_t kSeed = 20261217u;
constexpr int kEpisodes = 150;
constexpr int kMaxGarbageSteps = 300;
// Control returns within this many sane steps (8 s at 250 Hz) and stays: every angle within
// kRecoveredDeg of the command, no surface saturated, for every controller and every garbage
// history (worst seen: cascade 1357 steps, its rate integrator unwinding; pidftppc 978).
// DESIGN.md section 1 states the same figures.
constexpr int kRecoverySteps = 2000;
constexpr int kHoldSteps = 500;
constexpr float kRecoveredDeg = 2.f;
constexpr float kSaneDt = 0.004f;
constexpr float kAlphaTrimRad = 5.359f * kDegToRad;  // the core's model at 25 m/s (closed_loop_test)
constexpr float kRho = 1.2682f;
constexpr int kPlantSubSteps = 4;

// x1' = f1 + g1 x2, x2' = f2 + g2 u at 25 m/s, level, chi' = gamma' = 0 (as closed_loop_test),
// semi-implicit Euler at 1 kHz.
struct Plant {
	AirframeModel model;
	Vec3f x1{0.f, kAlphaTrimRad, 0.f}, x2;
	void step(const Vec3f &u_rad, float dt_s)
	{
		const float h = dt_s / static_cast<float>(kPlantSubSteps);

		for (int i = 0; i < kPlantSubSteps; i++) {
			FlightState fs;
			fs.x1_rad = x1;
			fs.x2_radps = x2;
			fs.airspeed_mps = 25.f;
			fs.air_density_kgpm3 = kRho;
			x2 += model.x2Dot(fs, u_rad) * h;
			fs.x2_radps = x2;
			x1 += model.x1Dot(fs) * h;
		}
	}
};

class Garbage
{
public:
	explicit Garbage(uint32_t seed) : _rng(seed) {}

	// A value from one of: ordinary, large, extreme finite, tiny, zero, NaN, +-inf.
	float value(float typical)
	{
		const float sign = unit() < 0.5f ? -1.f : 1.f;

		switch (pick(9)) {
		case 0: return typical * (2.f * unit() - 1.f);

		case 1: return sign * std::pow(10.f, 3.f + 27.f * unit());              // 1e3 .. 1e30

		case 2: return sign * std::numeric_limits<float>::max() * (0.1f + 0.9f * unit());  // up to 3.4e38

		case 3: return sign * std::numeric_limits<float>::denorm_min();

		case 4: return 0.f;

		case 5: return std::numeric_limits<float>::quiet_NaN();

		case 6: return sign * std::numeric_limits<float>::infinity();

		case 7: return sign * std::pow(10.f, 20.f + 17.f * unit());             // the 1e20 .. 1e37

		default: return typical * (2.f * unit() - 1.f);
		}
	}
	Vec3f vec(float typical) { return Vec3f{value(typical), value(typical), value(typical)}; }
	float unit() { return std::uniform_real_distribution<float>(0.f, 1.f)(_rng); }
	int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(_rng); }

private:
	std::mt19937 _rng;
};

Measurement sane(const Vec3f &x1_rad, const Vec3f &x2_radps = Vec3f{})
{
	Measurement m{};
	stateFromWindAxes(0.3f, 0.f, x1_rad.x, x1_rad.y, x1_rad.z, 25.f, Vec3f{}, m.q_body_to_ned, m.vel_ned_mps);
	m.rates_body_radps = x2_radps;
	m.airspeed_mps = 25.f;
	m.air_density_kgpm3 = kRho;
	return m;
}

// Closed loop from trim: from step kRecoverySteps on (kHoldSteps more), every angle is within
// kRecoveredDeg of the command and no surface is saturated.
// pidftppc_literal is left out: the paper's literal form does not hold the command even from a
// fresh start (DESIGN.md section 4), so only its outputs' bounds are checked.
void flyAndExpectControl(ControlStack &stack, const Vec3f &command, const char *what, int episode)
{
	if (stack.controller() == ControllerType::PidftppcLiteral) { return; }

	Plant plant;
	StackOutput out{};
	int last_bad = -1;
	const Setpoint sp{command.x, command.y, command.z, 25.f};

	for (int k = 0; k < kRecoverySteps + kHoldSteps; k++) {
		stack.update(sane(plant.x1, plant.x2), sp, kSaneDt, out);
		plant.step(out.surfaces_rad, kSaneDt);
		bool ok = true;

		for (int i = 0; i < 3; i++) {
			ok = ok && std::fabs(plant.x1(i) - command(i)) <= kRecoveredDeg * kDegToRad && !out.saturated[i];
		}

		if (!ok) { last_bad = k; }
	}

	EXPECT_LT(last_bad, kRecoverySteps) << what << " " << controllerName(stack.controller()) << " episode " << episode
					    << ": off the command or saturated at step " << last_bad;
}

Measurement arbitrary(Garbage &g)
{
	Measurement m = sane(Vec3f{0.f, kAlphaTrimRad, 0.f});

	if (g.pick(2) == 0) { m.q_body_to_ned = Quatf{g.value(1.f), g.value(1.f), g.value(1.f), g.value(1.f)}; }

	if (g.pick(2) == 0) { m.rates_body_radps = g.vec(2.f); }

	if (g.pick(2) == 0) { m.vel_ned_mps = g.vec(40.f); }

	if (g.pick(3) == 0) { m.accel_ned_mps2 = g.vec(20.f); }

	if (g.pick(3) == 0) { m.wind_ned_mps = g.vec(10.f); }

	if (g.pick(2) == 0) { m.airspeed_mps = g.value(40.f); }

	if (g.pick(3) == 0) { m.air_density_kgpm3 = g.value(1.3f); }

	return m;
}

// One parameter write: through the table as the shells do (refused when out of range), or
// raw garbage in any 4-byte field of StackParams handed straight to setParams.
void writeParam(Garbage &g, StackParams &p)
{
	const size_t row = static_cast<size_t>(g.pick(static_cast<int>(paramCount())));
	const ParamInfo &info = paramInfo(row);

	if (g.pick(2) == 0) {
		const float in_range = info.min_value + (info.max_value - info.min_value) * g.unit();
		const float edge = g.pick(2) == 0 ? info.min_value : info.max_value;
		const float v = g.pick(3) == 0 ? g.value(info.max_value) : (g.pick(2) == 0 ? edge : in_range);
		(void)setParam(p, row, info.type == ParamType::Int32 ? std::round(v) : v);

	} else {
		static_assert(sizeof(StackParams) % 4 == 0, "StackParams is 4-byte fields");
		const size_t field = static_cast<size_t>(g.pick(static_cast<int>(sizeof(StackParams) / 4)));
		const float raw = g.value(info.max_value);
		std::memcpy(reinterpret_cast<unsigned char *>(&p) + 4 * field, &raw, 4);
	}
}

void expectBounded(const ControlStack &stack, const StackOutput &out, const char *what, int episode, int step)
{
	const float lim = stack.surfaceLimitRad();
	ASSERT_TRUE(std::isfinite(lim) && lim > 0.f) << what << " episode " << episode << " step " << step;

	for (int i = 0; i < 3; i++) {
		ASSERT_TRUE(std::isfinite(out.surfaces_rad(i)) && std::fabs(out.surfaces_rad(i)) <= lim)
				<< what << " episode " << episode << " step " << step << " surface " << i << " = " << out.surfaces_rad(i);
		ASSERT_TRUE(std::isfinite(out.surfaces_norm(i)) && std::fabs(out.surfaces_norm(i)) <= 1.f)
				<< what << " episode " << episode << " step " << step;
	}

	ASSERT_TRUE(out.throttle >= 0.f && out.throttle <= 1.f) << what << " episode " << episode << " step " << step;
	const ControllerStatus &st = stack.status();
	const Vec3f fields[] = {st.x1_rad, st.x1d_rad, st.error_rad, st.bound_lower_rad, st.bound_upper_rad, st.s,
				st.e, st.d_hat, st.nn_out, st.u_unclipped_rad
			       };

	for (const Vec3f &f : fields) {
		ASSERT_TRUE(f.isFinite()) << what << " episode " << episode << " step " << step;
	}

	ASSERT_TRUE(std::isfinite(st.w_norm) && std::isfinite(st.time_s) && std::isfinite(st.chi_dot_radps)
		    && std::isfinite(st.gamma_dot_radps))
			<< what << " episode " << episode << " step " << step;
	const Vec3f range{kSetpointMaxMuRad, kSetpointMaxAlphaRad, kSetpointMaxBetaRad};

	for (int i = 0; i < 3; i++) {
		ASSERT_LE(std::fabs(st.x1d_rad(i)), range(i)) << what << " episode " << episode << " step " << step;
	}
}

}  // namespace

TEST(ControlStackProperty, ArbitraryInputsGiveBoundedOutputsAndControlReturns)
{
	Garbage g(kSeed);
	const Vec3f command{0.05f, kAlphaTrimRad, 0.f};
	const Setpoint sp{command.x, command.y, command.z, 25.f};

	for (int episode = 0; episode < kEpisodes; episode++) {
		const int controller = episode % static_cast<int>(ControllerType::Count);
		StackParams defaults;
		defaults.controller = controller;
		ControlStack stack;
		stack.setParams(defaults);
		StackParams p = defaults;
		StackOutput out;
		const int garbage_steps = 1 + g.pick(kMaxGarbageSteps);

		for (int k = 0; k < garbage_steps; k++) {
			if (g.pick(20) == 0) {
				writeParam(g, p);
				stack.setParams(p);
			}

			const Measurement m = g.pick(4) == 0 ? sane(command) : arbitrary(g);
			const Setpoint bad{g.value(1.f), g.value(0.3f), g.value(0.2f), g.value(30.f)};
			const float dt = g.pick(3) == 0 ? g.value(0.05f) : kSaneDt;
			stack.update(m, g.pick(4) == 0 ? sp : bad, dt, out);
			expectBounded(stack, out, "garbage", episode, k);

			if (::testing::Test::HasFatalFailure()) { return; }
		}

		stack.setParams(defaults);
		flyAndExpectControl(stack, command, "after garbage", episode);

		if (::testing::Test::HasFailure()) { return; }  // the first failing episode is enough
	}
}

// One reference of 3.4e38 rad in bank (unclamped, the shaper's x1d overflows to inf, then NaN,
// for good): the shaped reference stays finite and in range, and the law flies again once the
// references are good.
TEST(ControlStackProperty, OneHugeBankReferenceDoesNotDisableControl)
{
	for (const float mu : {3.4e38f, 1e30f, 1e20f, -2e37f, std::numeric_limits<float>::infinity()}) {
		ControlStack stack;
		StackOutput out;
		const Vec3f trim{0.f, kAlphaTrimRad, 0.f};
		stack.update(sane(trim), Setpoint{mu, kAlphaTrimRad, 0.f, 25.f}, kSaneDt, out);
		EXPECT_TRUE(stack.status().x1d_rad.isFinite()) << mu;
		EXPECT_LE(std::fabs(stack.status().x1d_rad.x), kSetpointMaxMuRad) << mu;
		flyAndExpectControl(stack, Vec3f{0.05f, kAlphaTrimRad, 0.f}, "after one huge bank reference", 0);
		EXPECT_TRUE(stack.status().x1d_rad.isFinite()) << mu;
	}
}

// Every set point is clamped to its documented range before the shaper sees it.
TEST(ControlStackProperty, SetpointsAreClampedToTheirRange)
{
	ControlStack stack;
	StackOutput out;
	stack.update(sane(Vec3f{0.f, kAlphaTrimRad, 0.f}), Setpoint{1e9f, -1e9f, 1e9f, 1e9f}, kSaneDt, out);
	EXPECT_EQ(stack.status().x1d_rad.x, kSetpointMaxMuRad);
	EXPECT_EQ(stack.status().x1d_rad.y, -kSetpointMaxAlphaRad);
	EXPECT_EQ(stack.status().x1d_rad.z, kSetpointMaxBetaRad);
	EXPECT_LE(out.throttle, 1.f);
}

// The fastest shaper the table allows at the slowest loop the stack takes (dt is clamped to
// 0.1 s) stays finite and does not overshoot.
TEST(ControlStackProperty, ShaperFollowsTheHighestOmegaAtTheSlowestLoopRate)
{
	StackParams p;
	ASSERT_TRUE(setParam(p, static_cast<size_t>(paramIndex("FTC_REF_OMEGA")), 50.f));
	ControlStack stack;
	stack.setParams(p);
	StackOutput out;
	const Measurement m = sane(Vec3f{0.f, kAlphaTrimRad, 0.f});
	stack.update(m, Setpoint{0.f, kAlphaTrimRad, 0.f, 25.f}, 0.1f, out);

	for (int k = 0; k < 100; k++) {
		stack.update(m, Setpoint{0.5f, kAlphaTrimRad, 0.f, 25.f}, 0.1f, out);  // 10 Hz: omega dt = 5
		ASSERT_TRUE(stack.status().x1d_rad.isFinite()) << k;
		ASSERT_LE(stack.status().x1d_rad.x, 0.5f + 1e-4f) << k;  // critically damped: no overshoot
	}

	EXPECT_NEAR(stack.status().x1d_rad.x, 0.5f, 1e-4f);
}

// The recovery criterion holds for a fresh stack of every controller (what "control returns" means).
TEST(ControlStackProperty, FreshStackMeetsTheRecoveryCriterion)
{
	for (int c = 0; c < static_cast<int>(ControllerType::Count); c++) {
		StackParams p;
		p.controller = c;
		ControlStack stack;
		stack.setParams(p);
		flyAndExpectControl(stack, Vec3f{0.05f, kAlphaTrimRad, 0.f}, "fresh", 0);
	}
}
