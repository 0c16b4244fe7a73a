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

// Lockstep round-trip cost of a real ftppc_sitl: this program plays the simulator (TCP
// server on a free port), starts ftppc_sitl as a child, and for every step sends
// HIL_STATE_QUATERNION, WIND_COV, FTPPC_REFERENCE and HIL_SENSOR, then waits for the
// step's HIL_ACTUATOR_CONTROLS. Messages are packed with the same generated C headers,
// so the figure is the autopilot's share (plus loopback TCP), not a Python client's.
//
//   ftppc_sitl_bench [--sitl PATH] [--steps N] [--controller NAME]
// prints NAME VALUE UNIT lines (benchmark convention of the project).
#include <algorithm>
#include <arpa/inet.h>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <string>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "links.hpp"
#include "loopback_port.hpp"
#include "sitl_mavlink.hpp"

namespace
{

using Clock = std::chrono::steady_clock;
using ftppc_sitl::boundPort;
using ftppc_sitl::freeUdpPort;

int fail(const char *what)
{
	std::fprintf(stderr, "ftppc_sitl_bench: %s\n", what);
	return 1;
}

void appendStep(ftppc_sitl::TxBuffer &tx, uint64_t time_usec, int k)
{
	// A gently oscillating flight so that the controller does real work every step.
	const float t = static_cast<float>(k) * 0.004f;
	const float theta = 0.0935f + 0.01f * std::sin(1.3f * t);
	const float phi = 0.02f * std::sin(0.7f * t);
	const float q[4] = {std::cos(phi / 2) *std::cos(theta / 2), std::sin(phi / 2) *std::cos(theta / 2),
			    std::cos(phi / 2) *std::sin(theta / 2), -std::sin(phi / 2) *std::sin(theta / 2)
			   };
	const float p = 0.014f * std::cos(0.7f * t), qr = 0.013f * std::cos(1.3f * t);
	mavlink_message_t msg;
	mavlink_msg_hil_state_quaternion_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, q, p, qr, 0.f, 0, 0, 100000, 2500,
			0, 0, 2500, 2500, 0, 0, -1000);
	tx.append(msg);
	mavlink_msg_wind_cov_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, 0.f, 0.f, 0.f, 0.f, 0.f, 100.f, 0.f, 0.f);
	tx.append(msg);
	mavlink_msg_ftppc_reference_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, 0.f, 0.0935f, 0.f, 25.f);
	tx.append(msg);
	mavlink_msg_hil_sensor_pack_chan(1, 51, MAVLINK_COMM_2, &msg, time_usec, 9.80665f * std::sin(theta), 0.f,
					 -9.80665f * std::cos(theta), p, qr, 0.f, 0.2f, 0.f, 0.4f, 1001.3f, 3.7f, 100.f, 14.35f,
					 0x1FFF, 0);
	tx.append(msg);
}

}  // namespace

int main(int argc, char **argv)
{
	std::string sitl = std::string(argv[0]);
	sitl = sitl.substr(0, sitl.find_last_of('/') + 1) + "ftppc_sitl";
	int steps = 15000;  // the paper run: 60 s at 250 Hz
	const char *controller = "pidftppc";

	for (int i = 1; i + 1 < argc; i += 2) {
		if (std::strcmp(argv[i], "--sitl") == 0) {
			sitl = argv[i + 1];

		} else if (std::strcmp(argv[i], "--steps") == 0) {
			steps = std::atoi(argv[i + 1]);

		} else if (std::strcmp(argv[i], "--controller") == 0) {
			controller = argv[i + 1];

		} else {
			return fail("usage: ftppc_sitl_bench [--sitl PATH] [--steps N] [--controller NAME]");
		}
	}

	if (steps < 100) {
		return fail("--steps: at least 100");
	}

	const int listener = socket(AF_INET, SOCK_STREAM, 0);
	sockaddr_in addr{};
	addr.sin_family = AF_INET;
	addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);

	if (bind(listener, reinterpret_cast<sockaddr *>(&addr), sizeof(addr)) != 0 || listen(listener, 1) != 0) {
		return fail("cannot listen on loopback");
	}

	const std::string sim_port = std::to_string(boundPort(listener));
	const std::string gcs_local = std::to_string(freeUdpPort());
	const std::string gcs_remote = std::to_string(freeUdpPort());

	const pid_t child = fork();

	if (child == 0) {
		execl(sitl.c_str(), sitl.c_str(), "--sim-port", sim_port.c_str(), "--gcs-local-port", gcs_local.c_str(),
		      "--gcs-remote-port", gcs_remote.c_str(), "--controller", controller, "--connect-timeout-s", "10",
		      static_cast<char *>(nullptr));
		std::perror("exec ftppc_sitl");
		_exit(127);
	}

	pollfd pl{listener, POLLIN, 0};

	if (poll(&pl, 1, 10000) != 1) {
		kill(child, SIGKILL);
		return fail("ftppc_sitl did not connect within 10 s");
	}

	const int conn = accept(listener, nullptr, nullptr);
	const int one = 1;
	setsockopt(conn, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));

	static ftppc_sitl::TxBuffer tx;
	static ftppc_sitl::RxChunk rx;
	ftppc_sitl::MavlinkFramer framer;
	std::vector<double> round_trip_us;
	round_trip_us.reserve(static_cast<size_t>(steps));
	const Clock::time_point run_start = Clock::now();

	for (int k = 0; k < steps; ++k) {
		tx.clear();
		appendStep(tx, 1000000u + 4000u * static_cast<uint64_t>(k), k);
		const Clock::time_point t0 = Clock::now();

		if (send(conn, tx.data(), tx.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(tx.size())) {
			return fail("send failed");
		}

		bool got_actuators = false;

		while (!got_actuators) {
			pollfd pr{conn, POLLIN, 0};

			if (poll(&pr, 1, 5000) != 1) {
				return fail("no HIL_ACTUATOR_CONTROLS within 5 s");
			}

			const ssize_t n = recv(conn, rx.bytes, ftppc_sitl::RxChunk::kCapacity, 0);

			if (n <= 0) {
				return fail("ftppc_sitl closed the link");
			}

			for (ssize_t i = 0; i < n; ++i) {
				if (framer.feed(rx.bytes[i]) && framer.message().msgid == MAVLINK_MSG_ID_HIL_ACTUATOR_CONTROLS) {
					got_actuators = true;
				}
			}
		}

		round_trip_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
	}

	const double wall_s = std::chrono::duration<double>(Clock::now() - run_start).count();
	close(conn);
	close(listener);
	// The closed link ends it (exit 3); bounded like every other wait here.
	int status = 0;
	pid_t done = 0;

	for (int tries = 0; tries < 500 && (done = waitpid(child, &status, WNOHANG)) == 0; ++tries) {
		usleep(10000);
	}

	if (done != child) {
		kill(child, SIGKILL);
		waitpid(child, &status, 0);
		return fail("ftppc_sitl did not exit within 5 s of the link closing");
	}

	rusage usage{};
	getrusage(RUSAGE_CHILDREN, &usage);
	const double child_cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
				   1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);

	std::sort(round_trip_us.begin(), round_trip_us.end());
	const double median = round_trip_us[round_trip_us.size() / 2];
	const double p99 = round_trip_us[round_trip_us.size() * 99 / 100];
	std::printf("sitl_%s_round_trip_median %.1f us\n", controller, median);
	std::printf("sitl_%s_round_trip_p99 %.1f us\n", controller, p99);
	std::printf("sitl_%s_cpu_per_step %.1f us\n", controller, child_cpu_s / steps * 1e6);
	std::printf("sitl_%s_lockstep_steps_per_s %.0f 1/s\n", controller, steps / wall_s);
	return WIFEXITED(status) && WEXITSTATUS(status) == 3 ? 0 : fail("ftppc_sitl did not end with exit 3 on close");
}
