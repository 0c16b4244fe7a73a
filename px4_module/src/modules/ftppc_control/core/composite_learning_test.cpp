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
#include <random>

#include "composite_learning.hpp"
#include "rbf_network.hpp"

using namespace ftppc;

// A known constant disturbance D in e' = known + D, with the plant held at e = 0
// (known = -D) and no network: eq. 35 gives D^' = k4 (D - D^), so D~ decays as exp(-k4 t).
TEST(DisturbanceObserver, ConvergesOnKnownDisturbanceAtRateK4)
{
	for (float k4 : {1.5f, 5.f}) {
		DisturbanceObserver obs;
		obs.reset(Vec3f{});
		const Vec3f d_true{3.f, -1.f, 0.5f};
		const float dt = 0.004f;
		const Vec3f e{};
		const Vec3f y{};
		const int n = static_cast<int>(1.f / k4 / dt + 0.5f);  // one time constant

		for (int k = 0; k < 3 * n; k++) {
			obs.update(dt, k4, 3.2f, Vec3f{}, -d_true, e, y);

			if (k + 1 == n || k + 1 == 3 * n) {
				const float t = static_cast<float>(k + 1) * dt;
				const Vec3f err = d_true - obs.estimate(e, k4);

				for (int i = 0; i < 3; i++) {
					const float ratio = err(i) / d_true(i);
					// Forward Euler's rate exactly, the continuous rate within 5 %.
					const float discrete = std::pow(1.f - k4 * dt, static_cast<float>(k + 1));
					EXPECT_NEAR(ratio, discrete, 1e-3f * discrete + 1e-5f) << "k4 " << k4;
					EXPECT_NEAR(ratio, std::exp(-k4 * t), 0.05f * std::exp(-k4 * t)) << "k4 " << k4;
				}
			}
		}
	}
}

// Observer and predictor together on e' = -k8 e + D + (controller cancelling its own D^):
// the e term of eq. 31 couples them, the estimate still converges to D.
TEST(DisturbanceObserver, ConvergesInsideTheLoopWithPredictor)
{
	const float k3 = 2.f, k4 = 1.5f, k5 = 3.2f, k8 = 20.f, dt = 0.004f;
	DisturbanceObserver obs;
	Predictor pred;
	Vec3f e{};
	obs.reset(Vec3f{});
	pred.reset(e);
	const Vec3f d_true{40.f, -25.f, 10.f};

	for (int k = 0; k < 5000; k++) {  // 20 s
		const Vec3f d_hat = obs.estimate(e, k4);
		const Vec3f known = -e * k8 - d_hat;   // the control's share of e'
		const Vec3f y = pred.predictionError(e);
		pred.update(dt, k3, Vec3f{}, d_hat, known, y);
		obs.update(dt, k4, k5, Vec3f{}, known, e, y);
		e += (known + d_true) * dt;
	}

	const Vec3f d_hat = obs.estimate(e, k4);

	for (int i = 0; i < 3; i++) {
		EXPECT_NEAR(d_hat(i), d_true(i), 0.01f * std::fabs(d_true(i)));
		EXPECT_NEAR(e(i), 0.f, 0.01f);
	}
}

// Sigma modification: with |phi_j| <= 1 and |g_i| <= G, every weight stays within G / k7.
TEST(AdaptiveLaw, WeightsStayBounded)
{
	std::mt19937 rng(3);
	std::uniform_real_distribution<float> u01(0.f, 1.f);
	const float k6 = 10.f, k7 = 0.4f, big_g = 500.f, dt = 0.004f;
	const int n = 25;
	AdaptiveLaw w;
	w.reset();
	float phi[kRbfMaxNodes] = {};
	float max_w = 0.f;

	for (int k = 0; k < 50000; k++) {
		for (int j = 0; j < n; j++) { phi[j] = u01(rng); }

		// Adversarial: the sign of g follows the weights so they are pushed outward.
		const float sgn = w.weight(0, 0) >= 0.f ? 1.f : -1.f;
		const Vec3f g{sgn * big_g, -big_g * u01(rng), big_g *(2.f * u01(rng) - 1.f)};
		const float norm = w.update(dt, k6, k7, phi, n, g, w.output(phi, n));
		EXPECT_NEAR(norm, w.frobeniusNorm(n), 1e-3f * w.frobeniusNorm(n) + 1e-6f);  // the running norm

		for (int j = 0; j < n; j++) {
			for (int i = 0; i < 3; i++) { max_w = std::fmax(max_w, std::fabs(w.weight(j, i))); }
		}
	}

	EXPECT_LE(max_w, big_g / k7 * 1.0001f);
	EXPECT_GT(max_w, 0.5f * big_g / k7);  // the push was strong enough to test the bound
	EXPECT_LE(w.frobeniusNorm(n), std::sqrt(3.f * n) * big_g / k7);

	// With no excitation the weights decay at k6 k7.
	for (int j = 0; j < n; j++) { phi[j] = 0.f; }

	const float before = w.frobeniusNorm(n);

	for (int k = 0; k < 250; k++) { w.update(dt, k6, k7, phi, n, Vec3f{}, w.output(phi, n)); }

	EXPECT_NEAR(w.frobeniusNorm(n) / before, std::pow(1.f - k6 * k7 * dt, 250.f), 1e-4f);
	EXPECT_NEAR(w.frobeniusNorm(n) / before, std::exp(-k6 * k7 * 1.f), 0.01f);
}

TEST(PidErrorFilter, InitialisedIntegralGivesZeroErrorAndIntegrates)
{
	PidErrorFilter f;
	f.setGains(20.f, 11.6f);
	const Vec3f s{0.3f, -0.2f, 0.1f}, sd{1.f, 2.f, -3.f};
	f.initialiseForZeroError(s, sd);
	const Vec3f e = f.filtered(s, sd);

	for (int i = 0; i < 3; i++) { EXPECT_NEAR(e(i), 0.f, 1e-4f); }

	const bool hold[3] = {false, true, false};
	const Vec3f before = f.integral();
	f.integrate(s, 0.01f, hold);
	EXPECT_NEAR(f.integral().x - before.x, 0.003f, 1e-7f);
	EXPECT_EQ(f.integral().y, before.y);
	// e = 2 k1 k2 s + k1^2 k2 I + k2 s'
	f.reset();
	EXPECT_NEAR(f.filtered(s, sd).x, 2.f * 20.f * 11.6f * 0.3f + 11.6f * 1.f, 1e-3f);
}

TEST(RbfNetwork, DiagonalShortcutEqualsDirectGaussian)
{
	std::mt19937 rng(5);
	std::uniform_real_distribution<float> u(-1.5f, 1.5f);

	for (int nodes : {1, 9, 25, 49}) {
		for (float width : {0.5f, 1.f, 2.f}) {
			RbfNetwork net;
			net.configure(nodes, width);
			ASSERT_EQ(net.nodes(), nodes);
			float z[kRbfInputs], phi[kRbfMaxNodes];

			for (int k = 0; k < kRbfInputs; k++) { z[k] = 0.3f * u(rng); }

			net.evaluate(z, phi);

			for (int j = 0; j < nodes; j++) {
				float d2 = 0.f;

				for (int k = 0; k < kRbfInputs; k++) { d2 += (z[k] - net.centre(j)) * (z[k] - net.centre(j)); }

				EXPECT_NEAR(phi[j], std::exp(-d2 / (width * width)), 1e-5f * (1.f + phi[j]));
			}

			EXPECT_FLOAT_EQ(net.centre(0), nodes == 1 ? 0.f : -1.f);
			EXPECT_FLOAT_EQ(net.centre(nodes - 1), nodes == 1 ? 0.f : 1.f);
		}
	}
	RbfNetwork net;
	net.configure(500, 1.f);
	EXPECT_EQ(net.nodes(), kRbfMaxNodes);
}
