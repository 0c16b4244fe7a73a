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

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "control_stack.hpp"
#include "param_table.hpp"

using namespace ftppc;

namespace
{
Measurement cruise()
{
	Measurement m{};
	stateFromWindAxes(0.3f, 0.f, 0.f, 0.0935f, 0.f, 25.f, Vec3f{2.f, -1.f, 0.f}, m.q_body_to_ned, m.vel_ned_mps);
	m.wind_ned_mps = {2.f, -1.f, 0.f};
	m.airspeed_mps = 25.f;
	m.air_density_kgpm3 = 1.2682f;
	return m;
}
bool finiteOut(const StackOutput &o)
{
	return o.surfaces_rad.isFinite() && o.surfaces_norm.isFinite() && std::isfinite(o.throttle);
}
}  // namespace

TEST(ControlStack, EveryControllerReconstructsTheStateAndStaysFiniteOnBadInput)
{
	std::mt19937 rng(11);
	std::uniform_real_distribution<float> u(-1.f, 1.f);

	for (int c = 0; c < static_cast<int>(ControllerType::Count); c++) {
		StackParams p;
#if FTPPC_BASELINES
		p.controller = c;
#endif
		ControlStack stack;
		stack.setParams(p);
		EXPECT_EQ(static_cast<int>(stack.controller()), c);
		StackOutput out;
		const Setpoint sp{0.f, 0.0935f, 0.f, 25.f};
		stack.update(cruise(), sp, 0.004f, out);
		EXPECT_TRUE(finiteOut(out));
		EXPECT_NEAR(stack.status().x1_rad.y, 0.0935f, 1e-5f);
		EXPECT_NEAR(stack.status().x1_rad.x, 0.f, 1e-5f);

		for (int k = 0; k < 2000; k++) {
			Measurement m = cruise();

			switch (k % 7) {
			case 0: m.q_body_to_ned = Quatf{NAN, 0.f, 0.f, 0.f}; break;
			case 1: m.vel_ned_mps = Vec3f{}; m.wind_ned_mps = Vec3f{}; break;        // not flying
			case 2: m.rates_body_radps = Vec3f{INFINITY, NAN, 1e30f}; break;
			case 3: m.airspeed_mps = NAN; m.air_density_kgpm3 = -1.f; break;

			case 4: m.accel_ned_mps2 = Vec3f{1e20f, NAN, 0.f}; break;
			case 5: m.q_body_to_ned = Quatf::fromEuler(3.f * u(rng), 1.5f * u(rng), 3.f * u(rng)); break;

			default: m.vel_ned_mps = Vec3f{0.f, 0.f, 30.f}; break;                    // straight down
			}

			const Setpoint bad{k % 3 == 0 ? NAN : 2.f * u(rng), 0.5f * u(rng), 0.3f * u(rng), k % 5 == 0 ? NAN : 25.f};
			stack.update(m, bad, k % 11 == 0 ? 0.f : 0.004f, out);
			ASSERT_TRUE(finiteOut(out)) << controllerName(static_cast<ControllerType>(c)) << " step " << k;

			for (int i = 0; i < 3; i++) {
				EXPECT_LE(std::fabs(out.surfaces_rad(i)), stack.surfaceLimitRad() + 1e-6f);
				EXPECT_LE(std::fabs(out.surfaces_norm(i)), 1.f + 1e-6f);
			}

			EXPECT_GE(out.throttle, 0.f);
			EXPECT_LE(out.throttle, 1.f);
		}
	}
}

TEST(ControlStack, ResetRestartsTheBoundsClockAndSelectionChangeResets)
{
	ControlStack stack;
	StackOutput out;
	const Setpoint sp{0.f, 0.0935f, 0.f, 25.f};

	for (int k = 0; k < 250; k++) { stack.update(cruise(), sp, 0.004f, out); }

	EXPECT_NEAR(stack.status().time_s, 249 * 0.004f, 1e-4f);
	const float late_bound = stack.status().bound_upper_rad.x;
	stack.reset();
	stack.update(cruise(), sp, 0.004f, out);
	EXPECT_EQ(stack.status().time_s, 0.f);
	EXPECT_NEAR(stack.status().bound_upper_rad.x, 0.6f * 1.72f * kDegToRad, 1e-6f);
	EXPECT_GT(stack.status().bound_upper_rad.x, late_bound);

	for (int k = 0; k < 10; k++) { stack.update(cruise(), sp, 0.004f, out); }

	StackParams p = stack.params();
#if FTPPC_BASELINES
	p.controller = static_cast<int32_t>(ControllerType::Cascade);
	stack.setParams(p);
	stack.update(cruise(), sp, 0.004f, out);
	EXPECT_EQ(stack.status().time_s, 0.f);
	EXPECT_EQ(stack.controller(), ControllerType::Cascade);
	// A gain change keeps the clock.
	p.cascade.rate_p.x = 10.f;
	stack.setParams(p);
	stack.update(cruise(), sp, 0.004f, out);
	EXPECT_NEAR(stack.status().time_s, 0.004f, 1e-6f);
	p.controller = static_cast<int32_t>(ControllerType::Pidftppc);
#endif
	// Identical tables leave the running controller alone.
	stack.setParams(p);

	for (int k = 0; k < 100; k++) { stack.update(cruise(), Setpoint{0.05f, 0.0935f, 0.f, 25.f}, 0.004f, out); }

	const Vec3f e_before = stack.status().e;
	ASSERT_GT(e_before.norm(), 0.f);
	StackParams same_p = stack.params();
	stack.setParams(same_p);
	stack.update(cruise(), Setpoint{0.05f, 0.0935f, 0.f, 25.f}, 0.004f, out);
	EXPECT_GT(stack.status().e.norm(), 1.f);  // not restarted (a restart gives e = 0)
	EXPECT_GT(stack.status().time_s, 0.3f);
	// A pidftppc gain change restarts pidftppc: e(0) = 0 again.
	same_p.pid.k3 = 3.f;
	stack.setParams(same_p);
	stack.update(cruise(), Setpoint{0.05f, 0.0935f, 0.f, 25.f}, 0.004f, out);
	EXPECT_NEAR(stack.status().e.norm(), 0.f, 1e-3f);
	p = same_p;
	// Surface limit parameter: normalisation follows it.
	p.surface_limit_deg = 20.f;
	stack.setParams(p);
	EXPECT_NEAR(stack.surfaceLimitRad(), 20.f * kDegToRad, 1e-6f);
}

// Below the minimum airspeed (or with a broken quaternion) the angles are undefined: the
// stack flies on the last valid ones instead of zeros.
TEST(ControlStack, HoldsTheLastValidAnglesWhenTheyAreUndefined)
{
	ControlStack stack;
	StackOutput out;
	const Setpoint sp{0.f, 0.0935f, 0.f, 25.f};
	Measurement m = cruise();
	stateFromWindAxes(0.3f, 0.f, 0.2f, 0.08f, 0.01f, 25.f, m.wind_ned_mps, m.q_body_to_ned, m.vel_ned_mps);
	stack.update(m, sp, 0.004f, out);
	const Vec3f valid = stack.status().x1_rad;
	EXPECT_NEAR(valid.x, 0.2f, 1e-5f);
	Measurement still = m;
	still.vel_ned_mps = still.wind_ned_mps;  // no air-relative speed
	stack.update(still, sp, 0.004f, out);
	Measurement broken = m;
	broken.q_body_to_ned = Quatf{NAN, 0.f, 0.f, 0.f};
	stack.update(broken, sp, 0.004f, out);

	for (int i = 0; i < 3; i++) { EXPECT_EQ(stack.status().x1_rad(i), valid(i)); }
}

TEST(ControlStack, ChiAndGammaRatesFromMeasuredAcceleration)
{
	ControlStack stack;
	Measurement m = cruise();
	// A coordinated-turn-like acceleration: perpendicular to the air velocity, horizontal.
	const Vec3f v_air = m.vel_ned_mps - m.wind_ned_mps;
	const Vec3f a = Vec3f{-v_air.y, v_air.x, 0.f} * 0.1f;  // chi' = 0.1 rad/s
	m.accel_ned_mps2 = a + Vec3f{0.f, 0.f, -0.5f};          // climbing: gamma' = 0.5 / 25
	StackOutput out;
	stack.update(m, Setpoint{0.f, 0.0935f, 0.f, 25.f}, 0.004f, out);
	EXPECT_NEAR(stack.status().chi_dot_radps, 0.1f, 1e-5f);
	EXPECT_NEAR(stack.status().gamma_dot_radps, 0.5f / 25.f, 1e-5f);
}

// The heap is checked on the library itself (ctest core.no_heap_no_exceptions_no_rtti).
TEST(ControlStack, SizeFitsInFourKilobytes)
{
	std::printf("[control stack] sizeof(ControlStack) %zu bytes, sizeof(StackParams) %zu bytes, %zu parameters\n",
		    sizeof(ControlStack), sizeof(StackParams), paramCount());
	EXPECT_LT(sizeof(ControlStack), 4096u);  // fits any autopilot task stack or static
}

// Finite but absurd rates (clamped to 20 rad/s by the stack) must not leave the state
// wound up: the controller flies on sanely when the inputs are sane again.
TEST(ControlStack, SurvivesARateGlitch)
{
	for (int c = 0; c < static_cast<int>(ControllerType::Count); c++) {
		StackParams p;
#if FTPPC_BASELINES
		p.controller = c;
#endif
		ControlStack stack;
		stack.setParams(p);
		const Setpoint sp{0.05f, 0.0935f, 0.f, 25.f};
		StackOutput out;

		for (int k = 0; k < 50; k++) { stack.update(cruise(), sp, 0.004f, out); }

		Measurement bad = cruise();
		bad.rates_body_radps = Vec3f{1e20f, -1e20f, 1e20f};
		stack.update(bad, sp, 0.004f, out);
		EXPECT_TRUE(finiteOut(out)) << controllerName(static_cast<ControllerType>(c));

		for (int k = 0; k < 50; k++) { stack.update(cruise(), sp, 0.004f, out); }

		EXPECT_TRUE(finiteOut(out));
		EXPECT_TRUE(stack.status().e.isFinite());
		EXPECT_TRUE(stack.status().u_unclipped_rad.isFinite());
		// Banked 0.05 rad short of the command: a live controller asks for some aileron/rudder,
		// and not the saturated nonsense a wound-up state would give.
		EXPECT_GT(std::fabs(out.surfaces_rad.x) + std::fabs(out.surfaces_rad.z), 1e-4f)
				<< controllerName(static_cast<ControllerType>(c)) << " restarts " << stack.controllerRestarts();
		std::printf("[control stack] %s after a 1e20 rad/s glitch: |u unclipped| %.3g rad, |e| %.3g\n",
			    controllerName(static_cast<ControllerType>(c)), static_cast<double>(stack.status().u_unclipped_rad.norm()),
			    static_cast<double>(stack.status().e.norm()));
		EXPECT_LT(stack.status().u_unclipped_rad.norm(), 2.f);
	}
}
