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

// Unit tests of the ftppc_sitl shell's pure parts: options, measurement conversions,
// the parameter table, failure-injection decisions and the lockstep bridge (messages in,
// messages out, no sockets). The socket-level behaviour is tested from pytest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "gcs_server.hpp"
#include "links.hpp"
#include "sim_bridge.hpp"
#include "sitl_options.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"

using namespace ftppc_sitl;

namespace
{

bool parse(std::vector<const char *> args, SitlOptions &opt, std::string &error)
{
	args.insert(args.begin(), "ftppc_sitl");
	char buf[256] = {};
	const bool ok = parseOptions(static_cast<int>(args.size()), const_cast<char **>(args.data()), opt, buf, sizeof(buf));
	error = buf;
	return ok;
}

std::vector<mavlink_message_t> decodeAll(const TxBuffer &tx)
{
	std::vector<mavlink_message_t> out;
	MavlinkFramer framer;

	for (size_t i = 0; i < tx.size(); ++i) {
		if (framer.feed(tx.data()[i])) {
			out.push_back(framer.message());
		}
	}

	return out;
}

}  // namespace

TEST(SitlOptions, DefaultsArePx4SitlPorts)
{
	SitlOptions opt;
	std::string error;
	ASSERT_TRUE(parse({}, opt, error));
	EXPECT_EQ(opt.sim_port, 4560);
	EXPECT_EQ(opt.gcs_local_port, 14580);
	EXPECT_EQ(opt.gcs_remote_port, 14540);
	EXPECT_STREQ(opt.sim_host, "127.0.0.1");
}

TEST(SitlOptions, ParamWordsAfterOneFlag)
{
	SitlOptions opt;
	std::string error;
	ASSERT_TRUE(parse({"--param", "FTC_K1=3", "FTC_K2=4", "--param", "FTC_K3=5", "--sim-port", "5000"}, opt, error));
	ASSERT_EQ(opt.param_count, 3);
	EXPECT_STREQ(opt.param_args[1], "FTC_K2=4");
	EXPECT_EQ(opt.sim_port, 5000);
}

TEST(SitlOptions, SimUnixPath)
{
	SitlOptions opt;
	std::string error;
	ASSERT_TRUE(parse({}, opt, error));
	EXPECT_EQ(opt.sim_unix, nullptr);
	ASSERT_TRUE(parse({"--sim-unix", "/tmp/x/sim.sock"}, opt, error));
	EXPECT_STREQ(opt.sim_unix, "/tmp/x/sim.sock");
	EXPECT_FALSE(parse({"--sim-unix"}, opt, error));
	EXPECT_NE(error.find("missing value"), std::string::npos);
}

TEST(SitlOptions, BadValuesNameTheFlag)
{
	SitlOptions opt;
	std::string error;
	EXPECT_FALSE(parse({"--sim-port", "0"}, opt, error));
	EXPECT_NE(error.find("--sim-port: '0'"), std::string::npos);
	EXPECT_FALSE(parse({"--link-timeout-s", "0"}, opt, error));
	EXPECT_NE(error.find("--link-timeout-s"), std::string::npos);
	EXPECT_FALSE(parse({"--param", "=3"}, opt, error));
	EXPECT_FALSE(parse({"--controller"}, opt, error));
	EXPECT_NE(error.find("missing value"), std::string::npos);
}

TEST(SitlConversions, NedAccelerationOfSteadyFlightIsZero)
{
	// Level, pitched up 5 deg: the accelerometer reads f = -R^T g and the aircraft does not accelerate.
	const float theta = 5.f * ftppc::kDegToRad;
	const ftppc::Quatf q = ftppc::Quatf::fromEuler(0.f, theta, 0.7f);
	const ftppc::Vec3f f_body{9.80665f * std::sin(theta), 0.f, -9.80665f * std::cos(theta)};
	const ftppc::Vec3f a = nedAcceleration(q, f_body);
	EXPECT_NEAR(a.x, 0.f, 1e-5f);
	EXPECT_NEAR(a.y, 0.f, 1e-5f);
	EXPECT_NEAR(a.z, 0.f, 1e-5f);
}

TEST(SitlConversions, NedAccelerationOfACoordinatedTurn)
{
	// Banked 30 deg, level turn: specific force along body -z of size g / cos(phi), the
	// kinematic acceleration is horizontal, g tan(phi), towards the inside of the turn.
	const float phi = 30.f * ftppc::kDegToRad;
	const ftppc::Quatf q = ftppc::Quatf::fromEuler(phi, 0.f, 0.f);  // heading north, right wing down
	const ftppc::Vec3f a = nedAcceleration(q, {0.f, 0.f, -9.80665f / std::cos(phi)});
	EXPECT_NEAR(a.x, 0.f, 1e-5f);
	EXPECT_NEAR(a.y, 9.80665f * std::tan(phi), 1e-4f);  // east: a right turn
	EXPECT_NEAR(a.z, 0.f, 1e-4f);
}

TEST(SitlConversions, AirDensityIdealGas)
{
	EXPECT_NEAR(airDensity(1013.25f, 15.f), 1.2250f, 5e-4f);       // ISA sea level
	EXPECT_NEAR(airDensity(898.76f, 8.5f), 1.1116f, 5e-4f);        // ISA 1000 m
	EXPECT_FLOAT_EQ(airDensity(0.f, 15.f), 1.225f);                 // unusable baro: ISA fallback
	EXPECT_FLOAT_EQ(airDensity(NAN, 15.f), 1.225f);
}

TEST(SitlParams, CoreRowsThenSysFailureEn)
{
	ftppc::StackParams p;
	ftppc::FaultParams f;
	ParamTable t(p, f);
	ASSERT_EQ(t.count(), ftppc::paramCount() + ftppc::faultParamCount() + 1);
	EXPECT_STREQ(t.info(ftppc::paramCount()).name, ftppc::faultParamInfo(0).name);
	EXPECT_STREQ(t.info(t.count() - 1).name, "SYS_FAILURE_EN");
	EXPECT_TRUE(t.isInt(t.count() - 1));
	EXPECT_FALSE(t.failureInjectionEnabled());
	EXPECT_FALSE(t.set(t.count() - 1, 2.f));
	EXPECT_FALSE(t.set(t.count() - 1, 0.5f));
	EXPECT_TRUE(t.set(t.count() - 1, 1.f));
	EXPECT_TRUE(t.failureInjectionEnabled());
}

TEST(SitlParams, WritesReachStackParams)
{
	ftppc::StackParams p;
	ftppc::FaultParams f;
	ParamTable t(p, f);
	EXPECT_EQ(t.setFromText("FTC_CTRL", "2"), SetResult::Ok);
	EXPECT_EQ(p.controller, 2);
	EXPECT_EQ(t.setFromText("FTC_CTRL", "2.5"), SetResult::NotAnInteger);
	EXPECT_FALSE(t.set(static_cast<size_t>(t.index("FTC_CTRL")), 3.0005f));  // PARAM_SET path: the core refuses it
	EXPECT_EQ(p.controller, 2);
	EXPECT_EQ(t.setFromText("FTC_FLT_E_EFF", "0.25"), SetResult::Ok);
	EXPECT_FLOAT_EQ(f.effectiveness.y, 0.25f);
	EXPECT_FLOAT_EQ(t.faultParams().effectiveness.y, 0.25f);
	EXPECT_EQ(t.setFromText("FTC_FLT_E_EFF", "1.5"), SetResult::OutOfRange);
	EXPECT_EQ(t.setFromText("FTC_NOPE", "1"), SetResult::UnknownName);
	EXPECT_EQ(t.setFromText("FTC_K1", "1e"), SetResult::NotANumber);
	// 16-character MAVLink ids without a terminator still match.
	char id[16];
	std::memcpy(id, "FTC_FLT_A_BIAS\0\0", 16);
	EXPECT_GE(t.index(id), 0);
}

TEST(SitlFailureInjection, Decisions)
{
	ftppc::FaultParams p;
	ftppc::SurfaceFaultStage faults;
	const float servo = FAILURE_UNIT_SYSTEM_SERVO;
	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_WRONG, 1, false, p, faults), MAV_RESULT_DENIED);
	EXPECT_EQ(faults.state(0).type, ftppc::SurfaceFault::Ok);
	EXPECT_EQ(GcsServer::injectFailure(FAILURE_UNIT_SENSOR_GYRO, FAILURE_TYPE_OFF, 0, true, p, faults),
		  MAV_RESULT_UNSUPPORTED);
	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_GARBAGE, 1, true, p, faults), MAV_RESULT_UNSUPPORTED);
	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_WRONG, 4, true, p, faults), MAV_RESULT_UNSUPPORTED);
	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_WRONG, 1.5f, true, p, faults), MAV_RESULT_UNSUPPORTED);

	p.effectiveness = {0.7f, 0.5f, 0.6f};
	p.bias_deg = {1.f, -2.f, 3.f};
	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_WRONG, 2, true, p, faults), MAV_RESULT_ACCEPTED);
	EXPECT_EQ(faults.state(0).type, ftppc::SurfaceFault::Ok);
	EXPECT_EQ(faults.state(1).type, ftppc::SurfaceFault::Wrong);
	EXPECT_FLOAT_EQ(faults.state(1).effectiveness, 0.5f);
	EXPECT_NEAR(faults.state(1).bias_rad, -2.f * ftppc::kDegToRad, 1e-7f);
	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_STUCK, 0, true, p, faults), MAV_RESULT_ACCEPTED);

	for (int s = 0; s < 3; ++s) {
		EXPECT_EQ(faults.state(s).type, ftppc::SurfaceFault::Stuck);
	}

	EXPECT_EQ(GcsServer::injectFailure(servo, FAILURE_TYPE_OK, 0, true, p, faults), MAV_RESULT_ACCEPTED);
	EXPECT_EQ(faults.state(2).type, ftppc::SurfaceFault::Ok);
}

class SitlBridge : public ::testing::Test
{
protected:
	void SetUp() override { stack.setParams(params); }

	// One step as a simulator sends it: state, reference, sensor.
	std::vector<mavlink_message_t> step(uint64_t time_usec, bool with_state = true, bool with_reference = true)
	{
		mavlink_message_t msg;
		tx.clear();

		if (with_state) {
			const float theta = 0.0935f;
			const float q[4] = {std::cos(theta / 2), 0.f, std::sin(theta / 2), 0.f};
			mavlink_msg_hil_state_quaternion_pack_chan(200, 51, MAVLINK_COMM_2, &msg, time_usec, q, 0.02f, -0.01f, 0.f,
					0, 0, 0, 2500, 0, 0, 2500, 2500, 0, 0, -1000);
			EXPECT_EQ(bridge.onMessage(msg, tx), StepResult::NoStep);
		}

		if (with_reference) {
			mavlink_msg_ftppc_reference_pack_chan(200, 51, MAVLINK_COMM_2, &msg, time_usec, 0.f, 0.0935f, 0.f, 25.f);
			EXPECT_EQ(bridge.onMessage(msg, tx), StepResult::NoStep);
			EXPECT_EQ(tx.size(), 0u);
		}

		mavlink_msg_hil_sensor_pack_chan(200, 51, MAVLINK_COMM_2, &msg, time_usec, 0.916f, 0.f, -9.76f, 0.02f, -0.01f, 0.f,
						 0.2f, 0.f, 0.4f, 1001.3f, 3.7f, 100.f, 14.35f, 0x1FFF, 0);
		last_result = bridge.onMessage(msg, tx);
		return decodeAll(tx);
	}

	ftppc::StackParams params;
	ftppc::ControlStack stack;
	ftppc::SurfaceFaultStage faults;
	SimBridge bridge{stack, faults};
	TxBuffer tx;
	StepResult last_result{StepResult::NoStep};
};

TEST_F(SitlBridge, StatusThenActuatorsForEachSensor)
{
	for (int k = 0; k < 10; ++k) {
		const uint64_t t = 3000000u + 4000u * static_cast<uint64_t>(k);
		const std::vector<mavlink_message_t> out = step(t);
		ASSERT_EQ(last_result, StepResult::Stepped);
		ASSERT_EQ(out.size(), 2u);
		ASSERT_EQ(out[0].msgid, static_cast<uint32_t>(MAVLINK_MSG_ID_FTPPC_STATUS));
		ASSERT_EQ(out[1].msgid, static_cast<uint32_t>(MAVLINK_MSG_ID_HIL_ACTUATOR_CONTROLS));
		mavlink_ftppc_status_t status;
		mavlink_msg_ftppc_status_decode(&out[0], &status);
		mavlink_hil_actuator_controls_t act;
		mavlink_msg_hil_actuator_controls_decode(&out[1], &act);
		EXPECT_EQ(status.time_usec, t);
		EXPECT_EQ(act.time_usec, t);
		EXPECT_NEAR(status.bound_time_s, 0.004f * static_cast<float>(k), 1e-5f);  // clock from the first sensor

		for (int i = 0; i < 3; ++i) {
			EXPECT_NEAR(act.controls[i] * 25.f * ftppc::kDegToRad, status.u_applied_rad[i], 1e-6f);
		}

		EXPECT_FLOAT_EQ(act.controls[3], status.throttle);
	}

	EXPECT_EQ(bridge.steps(), 10u);
}

TEST_F(SitlBridge, WithoutReferenceHoldsWingsLevelAtTheCurrentAngleOfAttack)
{
	// The state is pitched 0.0935 rad at 25 m/s north, no wind: alpha = 0.0935 rad.
	const std::vector<mavlink_message_t> out = step(1000, true, false);
	ASSERT_EQ(last_result, StepResult::Stepped);
	ASSERT_EQ(out.size(), 2u);
	mavlink_ftppc_status_t status;
	mavlink_msg_ftppc_status_decode(&out[0], &status);
	EXPECT_NEAR(status.x1_rad[1], 0.0935f, 1e-4f);
	EXPECT_NEAR(status.x1d_rad[1], status.x1_rad[1], 1e-6f);  // the shaper starts at the command
	EXPECT_FLOAT_EQ(status.x1d_rad[0], 0.f);
	EXPECT_FLOAT_EQ(status.x1d_rad[2], 0.f);
}

TEST_F(SitlBridge, SensorBeforeStateIsAProtocolError)
{
	step(1000, false);
	EXPECT_EQ(last_result, StepResult::ProtocolError);
	EXPECT_NE(std::strstr(bridge.lastError(), "before any HIL_STATE_QUATERNION"), nullptr);
}

TEST_F(SitlBridge, OnlyThePrimaryImuClocksTheLoop)
{
	ASSERT_EQ(step(1000).size(), 2u);
	mavlink_message_t msg;
	mavlink_msg_hil_sensor_pack_chan(200, 51, MAVLINK_COMM_2, &msg, 1000, 0.916f, 0.f, -9.76f, 0.f, 0.f, 0.f, 0.2f, 0.f,
					 0.4f, 1001.3f, 3.7f, 100.f, 14.35f, 0x1FFF, 1);
	tx.clear();
	EXPECT_EQ(bridge.onMessage(msg, tx), StepResult::NoStep);
	EXPECT_EQ(tx.size(), 0u);
	EXPECT_EQ(bridge.steps(), 1u);
}

TEST_F(SitlBridge, RepeatedTimeIsAProtocolError)
{
	step(1000);
	ASSERT_EQ(last_result, StepResult::Stepped);
	EXPECT_TRUE(step(1000).empty());
	EXPECT_EQ(last_result, StepResult::ProtocolError);
}
