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

#include "surface_fault_stage.hpp"

using namespace ftppc;

TEST(SurfaceFaultStage, WrongStuckOffOkThenClip)
{
	SurfaceFaultStage st;
	const float lim = 25.f * kDegToRad;
	Vec3f applied;
	st.apply(Vec3f{0.1f, -0.2f, 0.05f}, lim, applied);
	EXPECT_FLOAT_EQ(applied.y, -0.2f);
	st.setFromParams(1, SurfaceFault::Wrong, FaultParams{});  // 0.5, 2 deg
	st.set(2, SurfaceFault::Stuck, 1.f, 0.f);
	st.set(0, SurfaceFault::Off, 1.f, 0.f);
	st.apply(Vec3f{0.3f, -0.2f, -0.3f}, lim, applied);
	EXPECT_FLOAT_EQ(applied.x, 0.f);
	EXPECT_NEAR(applied.y, 0.5f * -0.2f + 2.f * kDegToRad, 1e-6f);
	EXPECT_FLOAT_EQ(applied.z, 0.05f);  // held where it was when the fault arrived
	EXPECT_EQ(st.state(1).type, SurfaceFault::Wrong);
	EXPECT_FLOAT_EQ(st.state(1).effectiveness, 0.5f);
	st.set(1, SurfaceFault::Wrong, 1.f, 30.f * kDegToRad);
	st.apply(Vec3f{0.3f, 0.2f, NAN}, lim, applied);
	EXPECT_FLOAT_EQ(applied.y, lim);  // clipped after the fault
	EXPECT_TRUE(applied.isFinite());
	st.set(1, SurfaceFault::Ok, 1.f, 0.f);
	st.set(7, SurfaceFault::Off, 1.f, 0.f);  // no such surface: ignored
	st.apply(Vec3f{0.3f, 0.2f, 0.f}, lim, applied);
	EXPECT_FLOAT_EQ(applied.y, 0.2f);
}

TEST(SurfaceFaultStage, InjectAppliesTheRequestToItsMask)
{
	SurfaceFaultStage st;
	FaultParams sizes;
	sizes.effectiveness = {0.7f, 0.3f, 0.6f};
	sizes.bias_deg = {1.f, -2.f, 3.f};
	st.inject(FailureRequest{SurfaceFault::Wrong, 0x2u}, sizes);
	EXPECT_EQ(st.state(0).type, SurfaceFault::Ok);
	EXPECT_EQ(st.state(1).type, SurfaceFault::Wrong);
	EXPECT_EQ(st.state(2).type, SurfaceFault::Ok);
	EXPECT_FLOAT_EQ(st.state(1).effectiveness, 0.3f);
	EXPECT_NEAR(st.state(1).bias_rad, -2.f * kDegToRad, 1e-7f);
	st.inject(FailureRequest{SurfaceFault::Off, 0x7u}, sizes);

	for (int s = 0; s < kSurfaceCount; s++) {
		EXPECT_EQ(st.state(s).type, SurfaceFault::Off);
		EXPECT_FLOAT_EQ(st.state(s).effectiveness, 1.f);  // sizes belong to Wrong only
	}

	EXPECT_STREQ(surfaceFaultName(st.state(0).type), "off");
	EXPECT_STREQ(surfaceFaultName(SurfaceFault::Wrong), "wrong");
}

TEST(SurfaceFault, FromFailureTypeTakesTheFourSurfaceTypesOnly)
{
	SurfaceFault f = SurfaceFault::Ok;
	const SurfaceFault types[] = {SurfaceFault::Ok, SurfaceFault::Off, SurfaceFault::Stuck, SurfaceFault::Wrong};

	for (SurfaceFault t : types) {
		EXPECT_TRUE(surfaceFaultFromFailureType(static_cast<uint8_t>(t), f));
		EXPECT_EQ(f, t);
	}

	f = SurfaceFault::Stuck;

	for (uint8_t other : {3, 5, 6, 7, 255}) {  // GARBAGE, SLOW, DELAYED, INTERMITTENT, unknown
		EXPECT_FALSE(surfaceFaultFromFailureType(other, f));
		EXPECT_EQ(f, SurfaceFault::Stuck);  // untouched
	}
}
