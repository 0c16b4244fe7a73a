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

#include "airspeed_hold.hpp"
#include "butterworth_lpf.hpp"
#include "control_stack.hpp"
#include "reference_shaper.hpp"

using namespace ftppc;

namespace
{
// Steady-state amplitude gain of the filter for a sine at f_hz, sampled at 1/dt.
float gainAt(float cutoff_hz, float dt, float f_hz)
{
	ButterworthLpf3 lpf;
	lpf.configure(cutoff_hz, dt);
	lpf.reset(Vec3f{});
	const int n = static_cast<int>(20.f / f_hz / dt);
	float peak = 0.f;

	for (int k = 0; k < n; k++) {
		const float x = std::sin(2.f * kPi * f_hz * static_cast<float>(k) * dt);
		const Vec3f y = lpf.update(Vec3f{x, x, x});

		if (k > n / 2) { peak = std::fmax(peak, std::fabs(y.x)); }
	}

	return peak;
}
}  // namespace

TEST(ButterworthLpf, UnitDcGainHalfPowerAtCutoffSecondOrderRollOff)
{
	EXPECT_NEAR(gainAt(10.f, 0.004f, 0.1f), 1.f, 0.01f);
	EXPECT_NEAR(gainAt(10.f, 0.004f, 10.f), 1.f / std::sqrt(2.f), 0.01f);   // pre-warped bilinear
	EXPECT_NEAR(gainAt(10.f, 0.001f, 10.f), 1.f / std::sqrt(2.f), 0.01f);
	// Two octaves above: about -24 dB for a 2nd-order (analogue 1/sqrt(1 + 4^4) = 0.062).
	EXPECT_NEAR(gainAt(10.f, 0.001f, 40.f), 0.062f, 0.01f);
	ButterworthLpf3 lpf;
	lpf.configure(10.f, 0.004f);
	lpf.reset(Vec3f{0.1f, -0.2f, 0.3f});
	const Vec3f y = lpf.update(Vec3f{0.1f, -0.2f, 0.3f});
	EXPECT_NEAR(y.x, 0.1f, 1e-6f);
	EXPECT_NEAR(y.z, 0.3f, 1e-6f);
	// Cutoff beyond Nyquist is kept below it: still a stable, finite filter.
	EXPECT_TRUE(std::isfinite(gainAt(1000.f, 0.004f, 50.f)));
	EXPECT_LE(gainAt(1000.f, 0.004f, 50.f), 1.01f);
}

TEST(ReferenceShaper, ConstantCommandGivesZeroRatesAndStepsAreSmooth)
{
	ReferenceShaper sh;
	sh.setOmega(8.f);
	ReferenceOutput out;
	const Vec3f c{0.2f, 0.09f, -0.01f};

	for (int k = 0; k < 100; k++) {
		sh.update(c, 0.004f, out);

		for (int i = 0; i < 3; i++) {
			EXPECT_EQ(out.x1d_rad(i), c(i));
			EXPECT_EQ(out.x1d_dot_radps(i), 0.f);
			EXPECT_EQ(out.x1d_ddot_radps2(i), 0.f);
		}
	}

	// Step: no overshoot (critically damped); x1d' is the slope of x1d into the sample
	// (semi-implicit Euler: x(k+1) = x(k) + x'(k+1) dt).
	const Vec3f c2{0.5f, 0.09f, -0.01f};
	float prev_x = out.x1d_rad.x, max_x = 0.f;
	ReferenceOutput prev = out;

	for (int k = 0; k < 1000; k++) {
		sh.update(c2, 0.004f, out);
		max_x = std::fmax(max_x, out.x1d_rad.x);

		if (k > 0) {
			EXPECT_NEAR((out.x1d_rad.x - prev_x) / 0.004f, out.x1d_dot_radps.x, 1e-3f);
			EXPECT_NEAR((out.x1d_dot_radps.x - prev.x1d_dot_radps.x) / 0.004f, prev.x1d_ddot_radps2.x, 1e-2f);
		}

		prev_x = out.x1d_rad.x;
		prev = out;
	}

	EXPECT_NEAR(out.x1d_rad.x, 0.5f, 1e-4f);
	EXPECT_LE(max_x, 0.5f + 1e-5f);
	sh.reset();
	sh.update(c, 0.004f, out);
	EXPECT_EQ(out.x1d_rad.x, c.x);
	EXPECT_EQ(out.x1d_dot_radps.x, 0.f);
}

TEST(AirspeedHold, TrimAtZeroErrorAndAntiWindup)
{
	AirspeedHold h;
	h.setParams(AirspeedHoldParams{});
	EXPECT_NEAR(h.update(25.f, 25.f, 0.004f), 0.334f, 1e-6f);
	EXPECT_NEAR(h.update(NAN, 20.f, 0.004f), 0.334f, 1e-6f);

	// Far too slow: throttle saturates at 1 and the integrator stops growing.
	for (int k = 0; k < 10000; k++) { EXPECT_LE(h.update(40.f, 10.f, 0.004f), 1.f); }

	EXPECT_EQ(h.update(40.f, 10.f, 0.004f), 1.f);
	EXPECT_LT(h.integral(), 0.01f);
	// Slightly slow: integrator builds up.
	h.reset();

	for (int k = 0; k < 2500; k++) { h.update(25.f, 24.f, 0.004f); }

	EXPECT_NEAR(h.integral(), 0.02f * 1.f * 10.f, 1e-3f);
}
