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

// The embedded C API (sitl_embedded.h): an exchange answers as the binary does over its
// socket, a second instance in the process is refused, an instance opened after another
// sends the same bytes for the same input (MAVLink sequence numbers start afresh).
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <cmath>
#include <netinet/in.h>
#include <string>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

#include "links.hpp"
#include "loopback_port.hpp"
#include "sitl_embedded.h"
#include "sitl_mavlink.hpp"

using namespace ftppc_sitl;

namespace
{

class Embedded
{
public:
	Embedded()
	{
		_local = std::to_string(freeUdpPort());
		_remote = std::to_string(freeUdpPort());
		const char *argv[] = {"--gcs-local-port", _local.c_str(), "--gcs-remote-port", _remote.c_str()};
		char why[256] = {};
		sitl = ftppc_sitl_embedded_open(4, argv, why, sizeof(why));
		error = why;
	}
	~Embedded() { ftppc_sitl_embedded_close(sitl); }

	ftppc_sitl_embedded *sitl{nullptr};
	std::string error;

private:
	std::string _local, _remote;
};

void append(std::vector<uint8_t> &out, const mavlink_message_t &msg)
{
	uint8_t buf[MAVLINK_MAX_PACKET_LEN];
	const uint16_t n = mavlink_msg_to_send_buffer(buf, &msg);
	out.insert(out.end(), buf, buf + n);
}

// One step's frames as the harness sends them: state, reference, sensor.
std::vector<uint8_t> stepFrames(uint64_t time_usec, bool with_state = true)
{
	std::vector<uint8_t> out;
	mavlink_message_t msg;
	const float theta = 0.0935f;
	const float q[4] = {std::cos(theta / 2), 0.f, std::sin(theta / 2), 0.f};

	if (with_state) {
		mavlink_msg_hil_state_quaternion_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, q, 0.02f, -0.01f, 0.f, 0, 0,
				0, 2500, 0, 0, 2500, 2500, 0, 0, -1000);
		append(out, msg);
	}

	mavlink_msg_ftppc_reference_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, 0.f, 0.0935f, 0.f, 25.f);
	append(out, msg);
	mavlink_msg_hil_sensor_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, 0.916f, 0.f, -9.76f, 0.02f, -0.01f, 0.f,
					 0.2f, 0.f, 0.4f, 1001.3f, 3.7f, 100.f, 14.35f, 0x1FFF, 0);
	append(out, msg);
	return out;
}

std::vector<uint8_t> answer(ftppc_sitl_embedded *sitl, const std::vector<uint8_t> &in)
{
	std::vector<uint8_t> out(64 * 1024);
	const long n = ftppc_sitl_embedded_exchange(sitl, in.data(), in.size(), out.data(), out.size());
	EXPECT_GE(n, 0) << ftppc_sitl_embedded_error(sitl);
	out.resize(n < 0 ? 0 : static_cast<size_t>(n));
	return out;
}

std::vector<mavlink_message_t> decodeAll(const std::vector<uint8_t> &bytes)
{
	std::vector<mavlink_message_t> out;
	MavlinkFramer framer;

	for (uint8_t b : bytes) {
		if (framer.feed(b)) {
			out.push_back(framer.message());
		}
	}

	return out;
}

}  // namespace

TEST(EmbeddedSitl, AnswersEachStepWithStatusThenActuators)
{
	Embedded e;
	ASSERT_NE(e.sitl, nullptr) << e.error;

	for (uint64_t k = 0; k < 5; ++k) {
		const uint64_t t = 4000u * (k + 1);
		const std::vector<mavlink_message_t> out = decodeAll(answer(e.sitl, stepFrames(t)));
		ASSERT_EQ(out.size(), 2u);
		ASSERT_EQ(out[0].msgid, static_cast<uint32_t>(MAVLINK_MSG_ID_FTPPC_STATUS));
		ASSERT_EQ(out[1].msgid, static_cast<uint32_t>(MAVLINK_MSG_ID_HIL_ACTUATOR_CONTROLS));
		EXPECT_EQ(mavlink_msg_hil_actuator_controls_get_time_usec(&out[1]), t);
		EXPECT_EQ(out[1].seq, static_cast<uint8_t>(2 * k + 1));  // the link's own sequence
	}

	EXPECT_EQ(ftppc_sitl_embedded_steps(e.sitl), 5u);
}

TEST(EmbeddedSitl, OneInstanceAtATimeAndEachStartsAfresh)
{
	std::vector<uint8_t> first;
	{
		Embedded a;
		ASSERT_NE(a.sitl, nullptr) << a.error;
		Embedded b;
		EXPECT_EQ(b.sitl, nullptr);
		EXPECT_NE(b.error.find("already open"), std::string::npos) << b.error;
		answer(a.sitl, stepFrames(4000));
		first = answer(a.sitl, stepFrames(8000));
	}
	Embedded c;
	ASSERT_NE(c.sitl, nullptr) << c.error;
	answer(c.sitl, stepFrames(4000));
	EXPECT_EQ(answer(c.sitl, stepFrames(8000)), first);
}

TEST(EmbeddedSitl, RefusesSimulatorSocketOptions)
{
	const char *argv[] = {"--sim-port", "4560"};
	char error[256] = {};
	EXPECT_EQ(ftppc_sitl_embedded_open(2, argv, error, sizeof(error)), nullptr);
	EXPECT_NE(std::string(error).find("--sim-port"), std::string::npos) << error;
}

TEST(EmbeddedSitl, ProtocolErrorNamesTheReason)
{
	Embedded e;
	ASSERT_NE(e.sitl, nullptr) << e.error;
	std::vector<uint8_t> out(1024);
	const std::vector<uint8_t> in = stepFrames(4000, false);  // a sensor before any state
	EXPECT_EQ(ftppc_sitl_embedded_exchange(e.sitl, in.data(), in.size(), out.data(), out.size()), -1);
	EXPECT_STRNE(ftppc_sitl_embedded_error(e.sitl), "");
}
