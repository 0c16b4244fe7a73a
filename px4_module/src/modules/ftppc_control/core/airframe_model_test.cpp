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

#include <random>

#include "airframe_model.hpp"
#include "wind_axes.hpp"

using namespace ftppc;

TEST(AirframeModel, InertiaTermsMatchAircraftModelDoc)
{
	const AirframeModel m;
	// docs/airframe.md: G = 1.435623; c1..c9
	const float expected[9] = {-0.774655f, 0.121472f, 1.225252f, 0.083866f, 0.823436f,
				   0.106079f, 0.881057f, -0.168263f, 0.574245f
				  };

	for (int i = 0; i < 9; i++) { EXPECT_NEAR(m.inertiaTerm(i), expected[i], 2e-6f) << "c" << i + 1; }
}

TEST(AirframeModel, G2IsTheInputJacobianAndF2TheRest)
{
	AirframeModel m;
	FlightState s;
	s.x1_rad = {0.1f, 0.09f, -0.03f};
	s.x2_radps = {0.2f, -0.1f, 0.05f};
	s.airspeed_mps = 22.f;
	s.air_density_kgpm3 = 1.1f;
	const Vec3f u{0.05f, -0.1f, 0.02f};
	// Independently of c1..c9: Euler's equation x2' = J^-1 (M - w x J w) with the inertia tensor
	// (Jxz = integral of xz dm, so the tensor's off-diagonal is -Jxz) and the moments
	// qbar S (b Cl, c Cm, b Cn) of docs/airframe.md, surfaces included.
	const AirframeParams &a = m.params();
	const Mat3f inertia = Mat3f::fromRows({a.jx_kgm2, 0.f, -a.jxz_kgm2}, {0.f, a.jy_kgm2, 0.f}, {-a.jxz_kgm2, 0.f, a.jz_kgm2});
	Mat3f j_inv;
	ASSERT_TRUE(inertia.inverse(j_inv));
	const float qs = 0.5f * s.air_density_kgpm3 * s.airspeed_mps * s.airspeed_mps * a.wing_area_m2;
	const float bi2v = a.span_m / (2.f * s.airspeed_mps), ci2v = a.chord_m / (2.f * s.airspeed_mps);
	const Vec3f w = s.x2_radps;
	const float beta = s.x1_rad.z, alpha = s.x1_rad.y;
	auto moments = [&](const Vec3f & d) {
		const float cl = a.cl0 + a.clb * beta + a.clp * bi2v * w.x + a.clr * bi2v * w.z + a.clda * d.x + a.cldr * d.z;
		const float cm = a.cm0 + a.cma * alpha + a.cmq * ci2v * w.y + a.cmde * d.y;
		const float cn = a.cn0 + a.cnb * beta + a.cnp * bi2v * w.x + a.cnr * bi2v * w.z + a.cnda * d.x + a.cndr * d.z;
		return Vec3f{qs *a.span_m * cl, qs *a.chord_m * cm, qs *a.span_m * cn};
	};
	const Vec3f euler_u = j_inv * (moments(u) - w.cross(inertia * w));
	const Vec3f euler_0 = j_inv * (moments(Vec3f{}) - w.cross(inertia * w));
	const Vec3f model_u = m.f2(s) + m.g2(s) * u;

	for (int i = 0; i < 3; i++) {
		EXPECT_NEAR(model_u(i), euler_u(i), 1e-4f * (1.f + std::fabs(euler_u(i)))) << "x2' axis " << i;
		EXPECT_NEAR(m.f2(s)(i), euler_0(i), 1e-4f * (1.f + std::fabs(euler_0(i)))) << "f2 axis " << i;
		EXPECT_NEAR(m.x2Dot(s, u)(i), model_u(i), 1e-6f * (1.f + std::fabs(model_u(i))));
	}

	// The structured product equals the full one.
	const Mat3f full = AirframeModel::g1(s.x1_rad) * m.g2(s);
	const Mat3f fast = AirframeModel::g1TimesG2(AirframeModel::g1(s.x1_rad), m.g2(s));

	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++) { EXPECT_NEAR(fast(i, j), full(i, j), 1e-4f * (1.f + std::fabs(full(i, j)))); }
	}

	// Elevator pitches only; trim elevator at 25 m/s, alpha 5.359 deg is about -6.75 deg.
	EXPECT_EQ(m.g2(s)(1, 0), 0.f);
	s.x1_rad = {0.f, 5.359f * kDegToRad, 0.f};
	s.x2_radps = {};
	s.airspeed_mps = 25.f;
	s.air_density_kgpm3 = 1.2682f;
	const float de_trim = -m.f2(s).y / m.g2(s)(1, 1);
	EXPECT_NEAR(de_trim * kRadToDeg, -6.752f, 0.01f);
	// Hand value of the roll row: qbar S b (c3 Clda + c4 Cnda) = 631.2 * 0.1030
	EXPECT_NEAR(m.g2(s)(0, 0), 0.5f * 1.2682f * 625.f * 0.55f * 2.8956f * (1.225252f * 0.08f + 0.083866f * 0.06f), 1e-2f);
}

// Rigid motion: constant body rates and constant NED acceleration. The wind-axes angles
// reconstructed along it must change at f1 + g1 x2 with chi', gamma' from flightPathRates.
TEST(AirframeModel, KinematicsMatchNumericalDerivativeOfWindAxes)
{
	std::mt19937 rng(7);
	std::uniform_real_distribution<float> u(-1.f, 1.f);
	AirframeModel model;
	int checked = 0;

	for (int trial = 0; trial < 200; trial++) {
		const Vec3f w{0.5f * u(rng), 0.5f * u(rng), 0.5f * u(rng)};
		const Vec3f acc{2.f * u(rng), 2.f * u(rng), 2.f * u(rng)};
		const Vec3f wind{3.f * u(rng), 3.f * u(rng), 0.5f * u(rng)};
		Quatf q0;
		Vec3f v_ground0;
		stateFromWindAxes(3.f * u(rng), 0.5f * u(rng), 1.f * u(rng), 0.3f * u(rng), 0.3f * u(rng), 20.f + 5.f * u(rng),
				  wind, q0, v_ground0);
		const Vec3f v0 = v_ground0 - wind;
		auto at = [&](float t, WindAxesAttitude & wa) {
			// q(t) = q0 * exp(w t / 2): body rates w constant.
			const float ang = w.norm() * t;
			const Vec3f ax = w / (w.norm() + 1e-12f);
			const Quatf dq{std::cos(0.5f * ang), ax.x *std::sin(0.5f * ang), ax.y *std::sin(0.5f * ang),
				       ax.z *std::sin(0.5f * ang)};
			return windAxesFromState(q0 * dq, v0 + acc * t + wind, wind, wa);
		};
		WindAxesAttitude a0, ap, am;
		const float h = 1e-3f;
		ASSERT_TRUE(at(0.f, a0) && at(h, ap) && at(-h, am));

		if (std::fabs(a0.beta_rad) > 0.5f || std::fabs(a0.gamma_rad) > 1.f) { continue; }

		FlightState s;
		s.x1_rad = {a0.mu_rad, a0.alpha_rad, a0.beta_rad};
		s.x2_radps = w;
		s.gamma_rad = a0.gamma_rad;
		ASSERT_TRUE(flightPathRates(a0.v_air_ned_mps, acc, s.chi_dot_radps, s.gamma_dot_radps));
		auto wrap = [](float d) { return std::remainder(d, 2.f * kPi); };
		EXPECT_NEAR(s.chi_dot_radps, wrap(ap.chi_rad - am.chi_rad) / (2.f * h), 2e-3f);
		EXPECT_NEAR(s.gamma_dot_radps, (ap.gamma_rad - am.gamma_rad) / (2.f * h), 2e-3f);
		const Vec3f x1dot = model.x1Dot(s);
		EXPECT_NEAR(x1dot.x, wrap(ap.mu_rad - am.mu_rad) / (2.f * h), 3e-3f) << trial;
		EXPECT_NEAR(x1dot.y, (ap.alpha_rad - am.alpha_rad) / (2.f * h), 3e-3f) << trial;
		EXPECT_NEAR(x1dot.z, (ap.beta_rad - am.beta_rad) / (2.f * h), 3e-3f) << trial;
		checked++;
	}

	EXPECT_EQ(checked, 200);
}
