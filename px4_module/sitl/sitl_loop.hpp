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

// The event loop of ftppc_sitl: one thread, one poll() over the simulator's TCP socket and
// the GCS UDP socket, plus wall-clock timers (heartbeat, telemetry, connect retries, link
// watchdog). Every wait is bounded, so a lost simulator ends the loop with exit status 3.
//
// Embedded (sitl_embedded.hpp), the same loop serves only the GCS link, on a thread of its
// own, and the simulator's bytes come in by exchange() from the simulator's thread: one mutex
// keeps the two apart, so a step and a GCS message never interleave.
#pragma once

#include <atomic>
#include <csignal>
#include <mutex>

#include "control_stack.hpp"
#include "gcs_server.hpp"
#include "gcs_signing.hpp"
#include "links.hpp"
#include "surface_fault_stage.hpp"
#include "sim_bridge.hpp"
#include "sitl_options.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"

namespace ftppc_sitl
{

constexpr int kExitOk = 0;
constexpr int kExitBadArguments = 2;
constexpr int kExitLinkFailure = 3;

class SitlLoop
{
public:
	SitlLoop(const SitlOptions &options, ParamTable &table, ftppc::StackParams &params);

	// Runs until `stop_signal` becomes non-zero (exit 0) or the link fails (exit 3);
	// returns the process exit status.
	int run(const volatile std::sig_atomic_t &stop_signal);

	// Embedded: opens the GCS link only (kExitOk, or the exit status with the reason on stderr).
	int openEmbedded();
	// Embedded: the GCS side until `stop` is set; `wake_fd` becomes readable to end the wait early.
	void runGcs(const std::atomic<bool> &stop, int wake_fd);
	// Embedded: the simulator's bytes of one exchange in, the answer's bytes out. Returns the
	// answer's length, or -1 with the reason in lastError() (a protocol error, an answer
	// longer than `capacity`).
	long exchange(const uint8_t *in, size_t size, uint8_t *out, size_t capacity);
	const char *lastError() const { return _error; }
	uint64_t steps() const { return _bridge.steps(); }

private:
	enum class Flow { Continue, Stop };

	int open();
	int openGcs();
	Flow serviceTimers(double now_s);
	int pollTimeoutMs(double now_s) const;
	void serviceGcs();  // bounded work (kGcsMessagesPerPoll ...); sets _gcs_pending
	Flow serviceSim(short revents);
	Flow fail(const char *format, ...) __attribute__((format(printf, 2, 3)));

	const SitlOptions &_opt;
	ftppc::StackParams &_params;
	ftppc::ControlStack _stack;
	ftppc::SurfaceFaultStage _faults;
	SimBridge _bridge;
	SimClientLink _sim;
	char _sim_address[160] {};  // "tcp HOST:PORT" or "unix PATH", for messages
	UdpLink _gcs_link;
	GcsServer _gcs;
	MavlinkFramer _sim_framer;
	MavlinkFramer _gcs_framer;
	GcsSigning _signing;
	RxChunk _rx;
	RxChunk _gcs_rx;         // the GCS datagram being worked through, from _gcs_rx_pos
	size_t _gcs_rx_pos{0};
	bool _gcs_pending{false};  // GCS work left over: poll without waiting
	TxBuffer _sim_tx;

	double _connect_deadline_s{0.0};
	double _next_connect_s{0.0};
	double _next_heartbeat_s{0.0};
	double _next_attitude_s{0.0};
	double _last_sim_rx_s{0.0};
	int _exit_code{kExitOk};
	bool _embedded{false};     // no simulator socket: exchange() instead (no connect, no watchdog)
	std::mutex _mutex;         // embedded: the GCS thread against exchange()
	char _error[192] {};
};

}  // namespace ftppc_sitl
