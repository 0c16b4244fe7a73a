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
