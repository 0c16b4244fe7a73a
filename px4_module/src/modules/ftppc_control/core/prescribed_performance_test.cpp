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

#include "prescribed_performance.hpp"

using namespace ftppc;

namespace
{
constexpr float kDelta = 0.01f;
struct AxisCase { float kl, ku, eps; };
const AxisCase kCases[] = {{0.6f, 0.6f, 0.03f}, {0.6f, 1.2f, 0.08f}, {1.5f, 0.4f, 0.005f}};
}  // namespace

TEST(PrescribedPerformance, EnvelopeFollowsEq19AndItsDerivatives)
{
	PrescribedPerformance ppf;  // paper defaults
	const PpfConfig &c = ppf.config();
	PpfEnvelope e0, e1, em, ep;
	ppf.envelope(0.f, e0);

	for (int i = 0; i < 3; i++) { EXPECT_FLOAT_EQ(e0.eps(i), c.eps0_rad(i)); }

	ppf.envelope(100.f, e1);

	for (int i = 0; i < 3; i++) { EXPECT_NEAR(e1.eps(i), c.epsinf_rad(i), 1e-6f); }

	const float t = 3.f, h = 1e-2f;
	ppf.envelope(t, e1);
	ppf.envelope(t - h, em);
	ppf.envelope(t + h, ep);

	for (int i = 0; i < 3; i++) {
		EXPECT_NEAR(e1.eps_dot(i), (ep.eps(i) - em.eps(i)) / (2.f * h), 1e-4f * std::fabs(e1.eps_dot(i)) + 1e-7f);
		EXPECT_NEAR(e1.eps_ddot(i), (ep.eps_dot(i) - em.eps_dot(i)) / (2.f * h), 1e-3f * e1.eps_ddot(i) + 1e-7f);
		EXPECT_FLOAT_EQ(e1.lower_rad(i), -c.kl(i) * e1.eps(i));
		EXPECT_FLOAT_EQ(e1.upper_rad(i), c.ku(i) * e1.eps(i));
	}
}

TEST(PrescribedPerformance, TransformIsZeroAtZero)
{
	for (const AxisCase &a : kCases) {
		float v, s, xi, dxi;
		EXPECT_FALSE(PrescribedPerformance::transformAxis(0.f, a.eps, a.kl, a.ku, kDelta, v, s, xi, dxi));
		EXPECT_NEAR(s, 0.f, 1e-6f) << "kl " << a.kl << " ku " << a.ku;
		EXPECT_GT(xi, 0.f);
	}
}

TEST(PrescribedPerformance, TransformIsStrictlyMonotone)
{
	for (const AxisCase &a : kCases) {
		float prev = -INFINITY;
		const int n = 2000;

		for (int k = 1; k < n; k++) {
			const float v_target = -a.kl + (a.kl + a.ku) * static_cast<float>(k) / n;

			if (v_target <= -a.kl * (1.f - kDelta) || v_target >= a.ku * (1.f - kDelta)) { continue; }

			float v, s, xi, dxi;
			PrescribedPerformance::transformAxis(v_target * a.eps, a.eps, a.kl, a.ku, kDelta, v, s, xi, dxi);
			EXPECT_GT(s, prev);
			prev = s;
		}
	}
}

TEST(PrescribedPerformance, TransformIsTheInverseOfEq21)
{
	for (const AxisCase &a : kCases) {
		for (float s_in = -4.f; s_in <= 4.f; s_in += 0.25f) {
			const float v_in = PrescribedPerformance::lambda(s_in, a.kl, a.ku);
			EXPECT_GT(v_in, -a.kl);
			EXPECT_LT(v_in, a.ku);
			float v, s, xi, dxi;
			PrescribedPerformance::transformAxis(v_in * a.eps, a.eps, a.kl, a.ku, 1e-6f, v, s, xi, dxi);
			EXPECT_NEAR(s, s_in, 2e-3f * (1.f + std::fabs(s_in))) << "kl " << a.kl << " ku " << a.ku;
		}

		EXPECT_NEAR(PrescribedPerformance::lambda(0.f, a.kl, a.ku), 0.f, 1e-6f);
	}
}

TEST(PrescribedPerformance, XiEqualsNumericalDerivative)
{
	for (const AxisCase &a : kCases) {
		for (float frac = -0.9f; frac <= 0.9f; frac += 0.1f) {
			const float err = (frac < 0.f ? a.kl : a.ku) * frac * a.eps;
			const float h = 1e-3f * a.eps;
			float v, s, xi, dxi, sp, sm, xip, xim, dummy;
			PrescribedPerformance::transformAxis(err, a.eps, a.kl, a.ku, kDelta, v, s, xi, dxi);
			PrescribedPerformance::transformAxis(err + h, a.eps, a.kl, a.ku, kDelta, v, sp, xip, dummy);
			PrescribedPerformance::transformAxis(err - h, a.eps, a.kl, a.ku, kDelta, v, sm, xim, dummy);
			const float num = (sp - sm) / (2.f * h);
			EXPECT_NEAR(xi, num, 2e-3f * xi) << "frac " << frac;
			// d xi / dv, used by the feed-forward, against the difference of xi (dv = h / eps).
			const float num_dxi = (xip - xim) / (2.f * h / a.eps);
			EXPECT_NEAR(dxi, num_dxi, 5e-3f * std::fabs(dxi) + 2e-2f * xi);
		}
	}
}

TEST(PrescribedPerformance, SdotMatchesTimeDerivativeAlongTrajectory)
{
	// s(t) for x~(t) = 0.3 eps(t) sin(t) against s' = xi (x~' - x~ eps'/eps)   (eq. 24)
	PrescribedPerformance ppf;
	const float h = 1e-3f;

	for (float t = 0.5f; t < 10.f; t += 0.7f) {
		PpfEnvelope e, em, ep;
		ppf.envelope(t, e);
		ppf.envelope(t - h, em);
		ppf.envelope(t + h, ep);
		auto err = [](const PpfEnvelope & env, float tt) { return Vec3f{0.3f * std::sin(tt), 0.5f * std::cos(tt), -0.4f * std::sin(2.f * tt)}.emult(env.eps); };
		const Vec3f x = err(e, t), xp = err(ep, t + h), xm = err(em, t - h);
		const Vec3f xdot = (xp - xm) / (2.f * h);
		PpfTransform tr, trp, trm;
		ppf.transform(x, e, tr);
		ppf.transform(xp, ep, trp);
		ppf.transform(xm, em, trm);

		for (int i = 0; i < 3; i++) {
			const float sdot = tr.xi(i) * (xdot(i) - x(i) * e.eps_dot(i) / e.eps(i));
			const float num = (trp.s(i) - trm.s(i)) / (2.f * h);
			EXPECT_NEAR(sdot, num, 5e-3f * (std::fabs(num) + 0.1f));
		}
	}
}

TEST(PrescribedPerformance, FiniteWithFlagAtAndBeyondBounds)
{
	for (const AxisCase &a : kCases) {
		const float errs[] = {a.ku * a.eps, -a.kl * a.eps, 2.f *a.ku * a.eps, -50.f *a.kl * a.eps, 1e30f, -1e30f,
				      INFINITY, -INFINITY, NAN, a.ku *a.eps *(1.f - 0.5f * kDelta)
				     };

		for (float err : errs) {
			float v, s, xi, dxi;
			const bool flag = PrescribedPerformance::transformAxis(err, a.eps, a.kl, a.ku, kDelta, v, s, xi, dxi);
			EXPECT_TRUE(flag) << err;
			EXPECT_TRUE(std::isfinite(s) && std::isfinite(xi) && std::isfinite(dxi)) << err;
			EXPECT_TRUE(std::isfinite(v));
		}

		// Just inside the clamp: no flag.
		float v, s, xi, dxi;
		EXPECT_FALSE(PrescribedPerformance::transformAxis(0.95f * a.ku * a.eps, a.eps, a.kl, a.ku, kDelta, v, s, xi, dxi));
		// Zero or negative envelope: still finite, flagged when the error is not zero.
		EXPECT_TRUE(PrescribedPerformance::transformAxis(0.01f, 0.f, a.kl, a.ku, kDelta, v, s, xi, dxi));
		EXPECT_TRUE(std::isfinite(s) && std::isfinite(xi));
	}

	PrescribedPerformance ppf;
	PpfEnvelope env;
	ppf.envelope(0.f, env);
	PpfTransform tr;
	ppf.transform(Vec3f{0.f, 10.f, -10.f}, env, tr);
	EXPECT_FALSE(tr.bound_reached[0]);
	EXPECT_TRUE(tr.bound_reached[1]);
	EXPECT_TRUE(tr.bound_reached[2]);
}

TEST(PrescribedPerformance, CheckAgreesWithTransform)
{
	PrescribedPerformance ppf;

	for (float t : {0.f, 2.f, 30.f}) {
		PpfEnvelope env;
		ppf.envelope(t, env);

		for (float f : {-2.f, -0.99f, -0.5f, 0.f, 0.3f, 0.989f, 0.991f, 1.f, 5.f}) {
			const Vec3f err = env.upper_rad * f;
			PpfTransform a, b;
			ppf.transform(err, env, a);
			ppf.check(err, env, b);

			for (int i = 0; i < 3; i++) {
				EXPECT_EQ(a.bound_reached[i], b.bound_reached[i]) << f;

				// kl = ku: flagged from (1 - delta) = 0.99 of the bound on (away from that edge).
				if (std::fabs(std::fabs(f) - 0.99f) > 1e-4f) { EXPECT_EQ(b.bound_reached[i], std::fabs(f) > 0.99f) << f; }
			}
		}
	}
	// The running decay equals the closed form.
	ppf.restartDecay();
	PpfEnvelope direct, running;

	for (int k = 1; k <= 15000; k++) { ppf.advanceDecay(0.004f); }

	ppf.envelopeFromDecay(running);
	ppf.envelope(60.f, direct);

	for (int i = 0; i < 3; i++) { EXPECT_NEAR(running.eps(i), direct.eps(i), 1e-5f * direct.eps(i)); }
}
