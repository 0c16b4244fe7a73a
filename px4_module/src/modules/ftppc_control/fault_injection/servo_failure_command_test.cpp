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

#include "servo_failure_command.hpp"

TEST(ServoFailureCommand, Decoding)
{
	ftppc::FailureRequest r{};
	EXPECT_EQ(ftppc::decodeServoFailure(101.f, 1.f, 1.f, true, r), ftppc::FailureDecision::NotOurs);  // motor
	EXPECT_EQ(ftppc::decodeServoFailure(102.f, 2.f, 2.f, false, r), ftppc::FailureDecision::Denied);  // SYS_FAILURE_EN 0

	ASSERT_EQ(ftppc::decodeServoFailure(102.f, 2.f, 2.f, true, r), ftppc::FailureDecision::Accepted);
	EXPECT_EQ(r.type, ftppc::SurfaceFault::Stuck);
	EXPECT_EQ(r.mask, 0x2u);

	ASSERT_EQ(ftppc::decodeServoFailure(102.f, 4.f, 3.f, true, r), ftppc::FailureDecision::Accepted);
	EXPECT_EQ(r.type, ftppc::SurfaceFault::Wrong);
	EXPECT_EQ(r.mask, 0x4u);

	ASSERT_EQ(ftppc::decodeServoFailure(102.f, 0.f, 0.f, true, r), ftppc::FailureDecision::Accepted);
	EXPECT_EQ(r.type, ftppc::SurfaceFault::Ok);
	EXPECT_EQ(r.mask, 0x7u);

	EXPECT_EQ(ftppc::decodeServoFailure(102.f, 3.f, 1.f, true, r), ftppc::FailureDecision::Unsupported);  // GARBAGE
	EXPECT_EQ(ftppc::decodeServoFailure(102.f, 1.f, 4.f, true, r), ftppc::FailureDecision::Unsupported);  // no servo 4
	EXPECT_EQ(ftppc::decodeServoFailure(102.f, NAN, 1.f, true, r), ftppc::FailureDecision::Unsupported);
	EXPECT_EQ(ftppc::decodeServoFailure(102.f, 2.f, 1.5f, true, r), ftppc::FailureDecision::Unsupported);  // not whole
	EXPECT_EQ(ftppc::decodeServoFailure(102.4f, 2.f, 1.f, true, r), ftppc::FailureDecision::NotOurs);
	EXPECT_EQ(ftppc::decodeServoFailure(101.f, 1.f, 1.f, false, r), ftppc::FailureDecision::NotOurs);  // decided before enable
}
