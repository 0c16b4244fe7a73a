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

#include <cstdio>
#include <random>

#include "wind_axes.hpp"

using namespace ftppc;

namespace
{
Quatf axisQuat(int axis, float angle)
{
	const float c = std::cos(0.5f * angle), s = std::sin(0.5f * angle);
	return axis == 0 ? Quatf{c, s, 0.f, 0.f} : (axis == 1 ? Quatf{c, 0.f, s, 0.f} : Quatf{c, 0.f, 0.f, s});
}
}  // namespace

// Hand-built: the wind frame is NED turned by chi about z, gamma about y, mu about x; the
// body frame is the wind frame turned by -beta about z, then alpha about the new y.
TEST(WindAxes, MatchHandBuiltRotationsOverRandomStates)
{
	std::mt19937 rng(42);
	std::uniform_real_distribution<float> u(-1.f, 1.f);

	for (int k = 0; k < 2000; k++) {
		const float chi = 3.1f * u(rng), gamma = 1.2f * u(rng), mu = 3.f * u(rng);
		const float alpha = 0.5f * u(rng), beta = 0.6f * u(rng), speed = 20.f + 10.f * u(rng);
		const Vec3f wind{5.f * u(rng), 5.f * u(rng), 1.f * u(rng)};
		const Quatf q_nw = axisQuat(2, chi) * axisQuat(1, gamma) * axisQuat(0, mu);
		const Quatf q_nb = q_nw * axisQuat(2, -beta) * axisQuat(1, alpha);
		const Vec3f v_ned = q_nw.toDcm() * Vec3f{speed, 0.f, 0.f} + wind;
		WindAxesAttitude wa;
		ASSERT_TRUE(windAxesFromState(q_nb, v_ned, wind, wa));
		auto wrap = [](float d) { return std::remainder(d, 2.f * kPi); };
		EXPECT_NEAR(wrap(wa.chi_rad - chi), 0.f, 2e-4f);
		EXPECT_NEAR(wa.gamma_rad, gamma, 2e-4f);
		EXPECT_NEAR(wrap(wa.mu_rad - mu), 0.f, 2e-4f);
		EXPECT_NEAR(wa.alpha_rad, alpha, 2e-4f);
		EXPECT_NEAR(wa.beta_rad, beta, 2e-4f);
		EXPECT_NEAR(wa.airspeed_mps, speed, 1e-3f);
		// And the library's inverse agrees with the hand-built state.
		Quatf q2;
		Vec3f v2;
		stateFromWindAxes(chi, gamma, mu, alpha, beta, speed, wind, q2, v2);
		EXPECT_NEAR(std::fabs(q2.w * q_nb.w + q2.x * q_nb.x + q2.y * q_nb.y + q2.z * q_nb.z), 1.f, 1e-5f);
		EXPECT_NEAR((v2 - v_ned).norm(), 0.f, 1e-3f);
	}
}

TEST(WindAxes, BodyAirVelocityGivesAlphaBetaAndLevelBankIsRoll)
{
	// Straight and level along the body x axis (alpha = beta = 0): mu equals the roll angle.
	for (float roll : {-1.f, -0.3f, 0.f, 0.4f, 1.2f}) {
		const Quatf q = Quatf::fromEuler(roll, 0.f, 0.7f);
		const Vec3f v_ned{25.f *std::cos(0.7f), 25.f *std::sin(0.7f), 0.f};
		WindAxesAttitude wa;
		ASSERT_TRUE(windAxesFromState(q, v_ned, Vec3f{}, wa));
		EXPECT_NEAR(wa.mu_rad, roll, 1e-5f);
		EXPECT_NEAR(wa.alpha_rad, 0.f, 1e-5f);
		EXPECT_NEAR(wa.beta_rad, 0.f, 1e-5f);
		EXPECT_NEAR(wa.chi_rad, 0.7f, 1e-5f);
	}

	// Wings level, nose up by theta, horizontal velocity: alpha equals pitch, mu is zero.
	for (float pitch : {-0.1f, 0.05f, 0.2f}) {
		const Quatf q = Quatf::fromEuler(0.f, pitch, -2.f);
		const Vec3f v_ned{25.f *std::cos(-2.f), 25.f *std::sin(-2.f), 0.f};
		WindAxesAttitude wa;
		ASSERT_TRUE(windAxesFromState(q, v_ned, Vec3f{}, wa));
		EXPECT_NEAR(wa.alpha_rad, pitch, 1e-5f);
		EXPECT_NEAR(wa.mu_rad, 0.f, 1e-5f);
		EXPECT_NEAR(wa.gamma_rad, 0.f, 1e-5f);
	}
	// Direct body air velocity: alpha = atan2(w, u), beta = asin(v / V).
	const Vec3f vb{20.f, 3.f, 2.f};
	WindAxesAttitude wa;
	ASSERT_TRUE(windAxesFromState(Quatf{}, vb, Vec3f{}, wa));
	EXPECT_NEAR(wa.alpha_rad, std::atan2(2.f, 20.f), 1e-6f);
	EXPECT_NEAR(wa.beta_rad, std::asin(3.f / vb.norm()), 1e-6f);
}

TEST(WindAxes, UndefinedBelowMinimumAirspeedOrBadInput)
{
	WindAxesAttitude wa;
	wa.mu_rad = 0.123f;
	EXPECT_FALSE(windAxesFromState(Quatf{}, Vec3f{0.5f, 0.f, 0.f}, Vec3f{}, wa));
	EXPECT_FALSE(windAxesFromState(Quatf{}, Vec3f{10.f, 0.f, 0.f}, Vec3f{10.f, 0.f, 0.f}, wa));
	EXPECT_FALSE(windAxesFromState(Quatf{NAN, 0.f, 0.f, 0.f}, Vec3f{20.f, 0.f, 0.f}, Vec3f{}, wa));
	EXPECT_FALSE(windAxesFromState(Quatf{0.f, 0.f, 0.f, 0.f}, Vec3f{20.f, 0.f, 0.f}, Vec3f{}, wa));
	EXPECT_FALSE(windAxesFromState(Quatf{}, Vec3f{NAN, 0.f, 0.f}, Vec3f{}, wa));
	EXPECT_EQ(wa.mu_rad, 0.123f);
	float cd = 1.f, gd = 1.f;
	EXPECT_FALSE(flightPathRates(Vec3f{0.f, 0.f, -20.f}, Vec3f{1.f, 1.f, 1.f}, cd, gd));  // vertical: chi undefined
	EXPECT_EQ(cd, 0.f);
	EXPECT_EQ(gd, 0.f);
}

// docs/control-law.md's check "beta = 0, level: mu equals roll" is exact only at alpha = 0.
TEST(WindAxes, BankEqualsRollOnlyAtZeroAlpha)
{
	const float mu = 30.f * kDegToRad, alpha = 5.36f * kDegToRad;
	Quatf q;
	Vec3f v;
	stateFromWindAxes(0.4f, 0.f, mu, alpha, 0.f, 25.f, Vec3f{}, q, v);
	const Mat3f r = q.toDcm();  // body to NED
	const float roll = std::atan2(r(2, 1), r(2, 2));
	std::printf("[wind axes] mu 30 deg, alpha 5.36 deg, beta = gamma = 0: roll %.3f deg\n",
		    static_cast<double>(roll * kRadToDeg));
	EXPECT_NEAR(roll, std::atan2(std::sin(mu), std::cos(alpha) * std::cos(mu)), 1e-5f);
	EXPECT_GT(std::fabs(roll - mu), 0.05f * kDegToRad);
}
