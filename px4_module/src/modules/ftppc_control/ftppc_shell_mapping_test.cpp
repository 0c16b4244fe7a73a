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

// Host tests of what the PX4 shell does around the core (ftppc_shell_mapping.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/wind_axes.hpp"
#include "ftppc_shell_mapping.hpp"

using ftppc::kDegToRad;
using ftppc::Quatf;
using ftppc::Vec3f;
using namespace ftppc_shell;

namespace
{
const ReferenceLimits kWide{80.f * kDegToRad, -30.f * kDegToRad, 30.f * kDegToRad};
}

// Level flight, no sideslip: mu_d = roll_d = 0 and alpha_d = pitch_d - gamma.
TEST(ShellMapping, LevelClimbGivesPitchMinusGamma)
{
	const float gamma = 3.f * kDegToRad, theta_d = 9.f * kDegToRad, yaw = 0.7f;
	const float v = 25.f;
	const Vec3f vel(v * std::cos(gamma) * std::cos(yaw), v * std::cos(gamma) * std::sin(yaw), -v * std::sin(gamma));
	const Quatf q_now = Quatf::fromEuler(0.f, 5.f * kDegToRad, yaw);
	ftppc::Setpoint sp{};
	ASSERT_TRUE(referenceFromAttitudeSetpoint(Quatf::fromEuler(0.f, theta_d, yaw + 1.f), q_now, vel, Vec3f(), kWide,
			25.f, sp));
	EXPECT_NEAR(sp.mu_rad, 0.f, 1e-5f);
	EXPECT_NEAR(sp.alpha_rad, theta_d - gamma, 1e-5f);
	EXPECT_FLOAT_EQ(sp.beta_rad, 0.f);
	EXPECT_FLOAT_EQ(sp.airspeed_mps, 25.f);
}

// In a banked, climbing, coordinated state built by the core's own inverse, the body
// attitude of that state as a set-point maps back to the state's (mu, alpha), with wind.
TEST(ShellMapping, BankedStateRoundTripsThroughCoreInverse)
{
	std::mt19937 rng(5);
	std::uniform_real_distribution<float> u(-1.f, 1.f);

	for (int k = 0; k < 200; k++) {
		const float chi = 3.f * u(rng), gamma = 0.15f * u(rng), mu = 0.7f * u(rng);
		const float alpha = 0.05f + 0.08f * u(rng);
		const Vec3f wind(5.f * u(rng), 5.f * u(rng), 0.f);
		Quatf q;
		Vec3f vel;
		ftppc::stateFromWindAxes(chi, gamma, mu, alpha, 0.f, 25.f, wind, q, vel);
		ftppc::Setpoint sp{};
		ASSERT_TRUE(referenceFromAttitudeSetpoint(q, q, vel, wind, kWide, 25.f, sp));
		EXPECT_NEAR(sp.mu_rad, mu, 1e-4f) << k;
		EXPECT_NEAR(sp.alpha_rad, alpha, 1e-4f) << k;
	}
}

TEST(ShellMapping, ReferenceIsClampedAndUndefinedAtRest)
{
	const ReferenceLimits tight{30.f * kDegToRad, -2.f * kDegToRad, 10.f * kDegToRad};
	const Vec3f vel(25.f, 0.f, 0.f);
	ftppc::Setpoint sp{};
	ASSERT_TRUE(referenceFromAttitudeSetpoint(Quatf::fromEuler(1.2f, 0.5f, 0.f), Quatf(), vel, Vec3f(), tight, 25.f, sp));
	EXPECT_NEAR(sp.mu_rad, 30.f * kDegToRad, 1e-6f);
	EXPECT_NEAR(sp.alpha_rad, 10.f * kDegToRad, 1e-6f);

	ftppc::Setpoint untouched{1.f, 2.f, 3.f, 4.f};
	EXPECT_FALSE(referenceFromAttitudeSetpoint(Quatf(), Quatf(), Vec3f(0.1f, 0.f, 0.f), Vec3f(), tight, 25.f, untouched));
	EXPECT_FLOAT_EQ(untouched.mu_rad, 1.f);
}

// PX4 convention: +x rolls right, +y pitches up, +z yaws right. On this airframe
// Cl_da > 0, Cm_de < 0, Cn_dr < 0, so trailing-edge-down elevator (de > 0) is nose-down
// torque and must come out negative.
TEST(ShellMapping, TorqueSignsFollowPrimaryDerivatives)
{
	const ftppc::AirframeParams af{};
	const Vec3f signs = primaryAxisSigns(af);
	EXPECT_FLOAT_EQ(signs(0), 1.f);
	EXPECT_FLOAT_EQ(signs(1), -1.f);
	EXPECT_FLOAT_EQ(signs(2), -1.f);

	const float lim = 25.f * kDegToRad;
	const Vec3f t = torqueFromSurfaces(Vec3f(12.5f * kDegToRad, 5.f * kDegToRad, -25.f * kDegToRad), lim, signs);
	EXPECT_NEAR(t(0), 0.5f, 1e-6f);
	EXPECT_NEAR(t(1), -0.2f, 1e-6f);
	EXPECT_NEAR(t(2), 1.f, 1e-6f);

	const Vec3f sat = torqueFromSurfaces(Vec3f(40.f * kDegToRad, NAN, 0.f), lim, signs);
	EXPECT_FLOAT_EQ(sat(0), 1.f);
	EXPECT_FLOAT_EQ(sat(1), 0.f);
}

TEST(ShellMapping, EngagesOnlyWhenEverythingHolds)
{
	EngageInputs in{true, true, true, true, true, true, 20.f, 10.f};
	EXPECT_TRUE(shouldEngage(in));
	EngageInputs slow = in;
	slow.airspeed_mps = 9.f;
	EXPECT_FALSE(shouldEngage(slow));
	EngageInputs manual = in;
	manual.attitude_enabled = false;
	EXPECT_FALSE(shouldEngage(manual));
	EngageInputs disarmed = in;
	disarmed.armed = false;
	EXPECT_FALSE(shouldEngage(disarmed));
	EngageInputs stale = in;
	stale.setpoint_fresh = false;
	EXPECT_FALSE(shouldEngage(stale));
	EngageInputs mc = in;
	mc.fixed_wing = false;
	EXPECT_FALSE(shouldEngage(mc));
	EngageInputs wind_unknown = in;
	wind_unknown.airspeed_consistent = false;
	EXPECT_FALSE(shouldEngage(wind_unknown));
}

// Seen in PX4 SITL started in the air: before EKF2 has learnt a 25 m/s wind, ground velocity
// minus the wind estimate is near zero while the pitot reads 25 m/s.
TEST(ShellMapping, AirspeedConsistency)
{
	EXPECT_TRUE(airspeedConsistent(24.f, 25.f, true, 4.f));
	EXPECT_FALSE(airspeedConsistent(0.5f, 25.f, true, 4.f));
	EXPECT_FALSE(airspeedConsistent(NAN, 25.f, true, 4.f));
	EXPECT_TRUE(airspeedConsistent(18.f, NAN, false, 4.f));  // no sensor: nothing to compare
	EXPECT_FALSE(airspeedConsistent(NAN, NAN, false, 4.f));
}
