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

#include "math3.hpp"

using namespace ftppc;

TEST(Math3, InverseTimesMatrixIsIdentity)
{
	const Mat3f a = Mat3f::fromRows({2.f, -1.f, 0.5f}, {0.3f, 4.f, -2.f}, {1.f, 0.2f, 3.f});
	Mat3f inv;
	ASSERT_TRUE(a.inverse(inv));
	const Mat3f id = a * inv;

	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++) { EXPECT_NEAR(id(i, j), i == j ? 1.f : 0.f, 1e-6f); }
	}

	const Mat3f singular = Mat3f::fromRows({1.f, 2.f, 3.f}, {2.f, 4.f, 6.f}, {0.f, 1.f, 1.f});
	Mat3f untouched = Mat3f::identity();
	EXPECT_FALSE(singular.inverse(untouched));
	EXPECT_EQ(untouched(0, 0), 1.f);
	EXPECT_FALSE(Mat3f{}.inverse(untouched));
}

TEST(Math3, QuaternionDcmRoundTripAndEuler)
{
	const float angles[][3] = {{0.1f, -0.2f, 0.3f}, {2.9f, 0.4f, -2.5f}, {-1.2f, 1.3f, 3.1f}, {0.f, 0.f, 0.f}};

	for (const auto &a : angles) {
		const Quatf q = Quatf::fromEuler(a[0], a[1], a[2]);
		const Mat3f r = q.toDcm();
		// Body-to-NED DCM is the transpose of the passive NED-to-body Euler matrix.
		const Mat3f c = frameFromNedEuler(a[0], a[1], a[2]).transpose();

		for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { EXPECT_NEAR(r(i, j), c(i, j), 1e-6f); } }

		const Quatf q2 = Quatf::fromDcm(r);
		const float d = std::fabs(q.w * q2.w + q.x * q2.x + q.y * q2.y + q.z * q2.z);
		EXPECT_NEAR(d, 1.f, 1e-6f);
		// Rotating a vector by q equals multiplying by its DCM.
		const Vec3f v{0.3f, -1.f, 2.f};
		const Quatf pv{0.f, v.x, v.y, v.z};
		const Quatf rot = q * pv * q.conjugate();
		const Vec3f rv = r * v;
		EXPECT_NEAR(rot.x, rv.x, 1e-5f);
		EXPECT_NEAR(rot.y, rv.y, 1e-5f);
		EXPECT_NEAR(rot.z, rv.z, 1e-5f);
	}
}

TEST(Math3, VectorBasics)
{
	const Vec3f a{1.f, 2.f, 3.f}, b{-2.f, 0.5f, 4.f};
	EXPECT_FLOAT_EQ(a.dot(b), -2.f + 1.f + 12.f);
	const Vec3f c = a.cross(b);
	EXPECT_NEAR(c.dot(a), 0.f, 1e-5f);
	EXPECT_NEAR(c.dot(b), 0.f, 1e-5f);
	EXPECT_FLOAT_EQ(Mat3f::diag(a).determinant(), 6.f);
	EXPECT_FLOAT_EQ((Mat3f::diag(a) * b).z, 12.f);
}

TEST(Math3, EulerFromQuatInvertsFromEuler)
{
	const float angles[][3] = {{0.f, 0.f, 0.f}, {0.3f, -0.2f, 2.5f}, {-1.2f, 0.7f, -3.f}, {2.9f, -1.4f, 0.1f}};

	for (const auto &a : angles) {
		const Euler321 e = eulerFromQuat(Quatf::fromEuler(a[0], a[1], a[2]));
		EXPECT_NEAR(e.roll_rad, a[0], 1e-5f);
		EXPECT_NEAR(e.pitch_rad, a[1], 1e-5f);
		EXPECT_NEAR(e.yaw_rad, a[2], 1e-5f);
	}
}
