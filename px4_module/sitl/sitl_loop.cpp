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

#include "sitl_loop.hpp"

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <poll.h>

namespace ftppc_sitl
{

namespace
{

constexpr double kHeartbeatPeriod_s = 1.0;
constexpr double kAttitudePeriod_s = 0.2;
constexpr double kConnectRetry_s = 0.1;
// GCS work of one loop iteration, so that no GCS traffic holds up a lockstep step by more than
// this much: at most kGcsDatagramsPerPoll datagrams read, kGcsMessagesPerPoll messages
// handled (each answered by one or two messages), kParamValuesPerPoll (gcs_server.hpp) values
// of a parameter list streamed. The rest waits for the next iteration, after the simulator's turn.
constexpr int kGcsDatagramsPerPoll = 8;
constexpr int kGcsMessagesPerPoll = 32;

double monotonicSeconds()
{
	timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double earliest(double a, double b) { return a < b ? a : b; }

}  // namespace

SitlLoop::SitlLoop(const SitlOptions &options, ParamTable &table, ftppc::StackParams &params)
	: _opt(options), _params(params), _bridge(_stack, _faults),
	  _gcs(_gcs_link, table, params, _stack, _faults)
{
	_stack.setParams(params);
}

SitlLoop::Flow SitlLoop::fail(const char *format, ...)
{
	std::fputs("ftppc_sitl: ", stderr);
	va_list args;
	va_start(args, format);
	std::vfprintf(stderr, format, args);
	va_end(args);
	std::fputc('\n', stderr);
	_exit_code = kExitLinkFailure;
	return Flow::Stop;
}

int SitlLoop::open()
{
	if (_opt.sim_unix != nullptr) {
		if (!_sim.useUnixPath(_opt.sim_unix)) {
			std::fprintf(stderr, "ftppc_sitl: --sim-unix: '%s' is longer than a socket path can be\n", _opt.sim_unix);
			return kExitBadArguments;
		}

		std::snprintf(_sim_address, sizeof(_sim_address), "unix %s", _opt.sim_unix);

	} else if (!_sim.resolve(_opt.sim_host, _opt.sim_port)) {
		std::fprintf(stderr, "ftppc_sitl: --sim-host: cannot resolve '%s'\n", _opt.sim_host);
		return kExitBadArguments;

	} else {
		std::snprintf(_sim_address, sizeof(_sim_address), "tcp %s:%u", _opt.sim_host, _opt.sim_port);
	}

	return openGcs();
}

int SitlLoop::openGcs()
{
	if (_opt.gcs_signing_key != nullptr) {
		uint8_t key[kSigningKeyBytes];
		char error[256];

		if (!loadSigningKey(_opt.gcs_signing_key, key, error, sizeof(error))) {
			std::fprintf(stderr, "ftppc_sitl: %s\n", error);
			return kExitBadArguments;
		}

		_signing.enable(key, _gcs_framer);
		_gcs.signOutgoing(_signing.signing(), _signing.streams());
	}

	if (!_gcs_link.open(_opt.gcs_host, _opt.gcs_local_port, _opt.gcs_remote_host, _opt.gcs_remote_port)) {
		fail("GCS link: %s", _gcs_link.lastError());
		return kExitLinkFailure;
	}

	if (!_embedded) {  // embedded, the simulator's process speaks for the run (one open per run)
		std::fprintf(stderr, "ftppc_sitl: controller %s, simulator %s, GCS udp %s:%u -> %s:%u%s\n",
			     ftppc::controllerName(static_cast<ftppc::ControllerType>(_params.controller)), _sim_address,
			     _opt.gcs_host, _opt.gcs_local_port, _opt.gcs_remote_host, _opt.gcs_remote_port,
			     _opt.gcs_signing_key != nullptr ? ", signed" : "");
	}

	const double now_s = monotonicSeconds();
	_connect_deadline_s = now_s + static_cast<double>(_opt.connect_timeout_s);
	_next_connect_s = _next_heartbeat_s = _next_attitude_s = _last_sim_rx_s = now_s;
	return kExitOk;
}

int SitlLoop::openEmbedded()
{
	_embedded = true;
	std::snprintf(_sim_address, sizeof(_sim_address), "%s", "embedded");
	return openGcs();
}

SitlLoop::Flow SitlLoop::serviceTimers(double now_s)
{
	if (_embedded) {
		// No simulator socket to connect or watch: the simulator calls in.

	} else if (!_sim.connected()) {
		if (now_s >= _connect_deadline_s) {
			return fail("no simulator at %s within %g s (%s)", _sim_address,
				    static_cast<double>(_opt.connect_timeout_s),
				    _sim.lastError()[0] != '\0' ? _sim.lastError() : "no answer");
		}

		if (_sim.fd() < 0 && now_s >= _next_connect_s) {
			_next_connect_s = now_s + kConnectRetry_s;

			if (_sim.startConnect() == ConnectStart::Connected) {
				_last_sim_rx_s = now_s;
			}
		}

	} else if (now_s - _last_sim_rx_s > static_cast<double>(_opt.link_timeout_s)) {
		return fail("simulator link silent for more than %g s after %llu steps",
			    static_cast<double>(_opt.link_timeout_s), static_cast<unsigned long long>(_bridge.steps()));
	}

	if (now_s >= _next_heartbeat_s) {
		_gcs.sendHeartbeat();
		_next_heartbeat_s += kHeartbeatPeriod_s;

		if (_next_heartbeat_s < now_s) {  // the loop was held up: do not burst to catch up
			_next_heartbeat_s = now_s + kHeartbeatPeriod_s;
		}
	}

	if (now_s >= _next_attitude_s) {
		if (_bridge.steps() > 0) {
			_gcs.sendAttitude(_bridge.state(), static_cast<uint32_t>(_bridge.lastSensorTimeUsec() / 1000u));
		}

		_next_attitude_s = now_s + kAttitudePeriod_s;
	}

	return Flow::Continue;
}

int SitlLoop::pollTimeoutMs(double now_s) const
{
	double wake_s = earliest(_next_heartbeat_s, _next_attitude_s);

	if (_embedded) {
		// GCS timers only

	} else if (!_sim.connected()) {
		wake_s = earliest(wake_s, _connect_deadline_s);

		if (_sim.fd() < 0) {
			wake_s = earliest(wake_s, _next_connect_s);
		}

	} else {
		wake_s = earliest(wake_s, _last_sim_rx_s + static_cast<double>(_opt.link_timeout_s) + 1e-3);
	}

	if (_gcs_pending) {
		return 0;
	}

	const double wait_s = wake_s - now_s;
	return wait_s <= 0.0 ? 0 : static_cast<int>(wait_s * 1000.0) + 1;
}

void SitlLoop::serviceGcs()
{
	int datagrams = 0;
	int messages = 0;
	bool more = true;

	while (messages < kGcsMessagesPerPoll) {
		if (_gcs_rx_pos >= _gcs_rx.size) {
			if (datagrams == kGcsDatagramsPerPoll || !_gcs_link.receive(_gcs_rx)) {
				more = datagrams == kGcsDatagramsPerPoll;
				break;
			}

			++datagrams;
			_gcs_rx_pos = 0;
		}

		while (_gcs_rx_pos < _gcs_rx.size && messages < kGcsMessagesPerPoll) {
			if (_gcs_framer.feed(_gcs_rx.bytes[_gcs_rx_pos++])) {
				_gcs.onMessage(_gcs_framer.message());
				++messages;
			}
		}
	}

	const bool streaming = _gcs.streamParams(kParamValuesPerPoll);
	_gcs_pending = more || _gcs_rx_pos < _gcs_rx.size || streaming;
}

SitlLoop::Flow SitlLoop::serviceSim(short revents)
{
	const LinkEvent ev = _sim.service(revents, _rx);
	const double now_s = monotonicSeconds();

	switch (ev) {
	case LinkEvent::Connected:
		_last_sim_rx_s = now_s;
		std::fprintf(stderr, "ftppc_sitl: connected to the simulator\n");
		return Flow::Continue;

	case LinkEvent::Error:
		if (!_sim.connected()) {
			return Flow::Continue;  // connect refused or failed: retried until the deadline
		}

		return fail("simulator link lost after %llu steps: %s", static_cast<unsigned long long>(_bridge.steps()),
			    _sim.lastError());

	case LinkEvent::Closed:
		return fail("simulator link lost after %llu steps: %s", static_cast<unsigned long long>(_bridge.steps()),
			    _sim.lastError());

	case LinkEvent::None:
		return Flow::Continue;

	case LinkEvent::Data:
		break;
	}

	_last_sim_rx_s = now_s;

	for (size_t i = 0; i < _rx.size; ++i) {
		if (_sim_framer.feed(_rx.bytes[i]) &&
		    _bridge.onMessage(_sim_framer.message(), _sim_tx) == StepResult::ProtocolError) {
			return fail("%s", _bridge.lastError());
		}
	}

	// Every step answered in this chunk goes out in one write.
	const int send_timeout_ms = static_cast<int>(_opt.link_timeout_s * 1000.f);

	if (_sim_tx.size() > 0 && !_sim.sendAll(_sim_tx, send_timeout_ms)) {
		return fail("simulator link lost after %llu steps: %s", static_cast<unsigned long long>(_bridge.steps()),
			    _sim.lastError());
	}

	return Flow::Continue;
}

long SitlLoop::exchange(const uint8_t *in, size_t size, uint8_t *out, size_t capacity)
{
	const std::lock_guard<std::mutex> lock(_mutex);
	_sim_tx.clear();

	for (size_t i = 0; i < size; ++i) {
		if (_sim_framer.feed(in[i]) && _bridge.onMessage(_sim_framer.message(), _sim_tx) == StepResult::ProtocolError) {
			std::snprintf(_error, sizeof(_error), "%s", _bridge.lastError());
			return -1;
		}
	}

	if (_sim_tx.size() > capacity) {
		std::snprintf(_error, sizeof(_error), "answer of %zu bytes, room for %zu", _sim_tx.size(), capacity);
		return -1;
	}

	std::memcpy(out, _sim_tx.data(), _sim_tx.size());
	return static_cast<long>(_sim_tx.size());
}

void SitlLoop::runGcs(const std::atomic<bool> &stop, int wake_fd)
{
	while (!stop.load()) {
		{
			const std::lock_guard<std::mutex> lock(_mutex);
			serviceTimers(monotonicSeconds());  // GCS timers only: never Stop when embedded
		}

		pollfd fds[2] = {{_gcs_link.fd(), POLLIN, 0}, {wake_fd, POLLIN, 0}};
		const int ready = poll(fds, 2, pollTimeoutMs(monotonicSeconds()));

		if (ready < 0 && errno != EINTR) {
			std::fprintf(stderr, "ftppc_sitl: poll: errno %d; GCS link no longer served\n", errno);
			return;
		}

		if (_gcs_pending || (ready > 0 && (fds[0].revents & POLLIN))) {
			const std::lock_guard<std::mutex> lock(_mutex);
			serviceGcs();
		}
	}
}

int SitlLoop::run(const volatile std::sig_atomic_t &stop_signal)
{
	const int opened = open();

	if (opened != kExitOk) {
		return opened;
	}

	while (stop_signal == 0) {
		if (serviceTimers(monotonicSeconds()) == Flow::Stop) {
			return _exit_code;
		}

		pollfd fds[2] = {{_gcs_link.fd(), POLLIN, 0}, {_sim.fd(), _sim.pollEvents(), 0}};
		const nfds_t nfds = _sim.fd() >= 0 ? 2 : 1;
		const int ready = poll(fds, nfds, pollTimeoutMs(monotonicSeconds()));

		if (ready < 0 && errno != EINTR) {
			fail("poll: errno %d", errno);
			return _exit_code;
		}

		if (ready <= 0 && !_gcs_pending) {
			continue;  // a timer is due, or a signal arrived
		}

		// The simulator first: a step never waits for more than one iteration's GCS work.
		if (ready > 0 && nfds == 2 && fds[1].revents != 0 && serviceSim(fds[1].revents) == Flow::Stop) {
			return _exit_code;
		}

		if (_gcs_pending || (ready > 0 && (fds[0].revents & POLLIN))) {
			serviceGcs();
		}
	}

	std::fprintf(stderr, "ftppc_sitl: stopped by signal %d after %llu steps\n", static_cast<int>(stop_signal),
		     static_cast<unsigned long long>(_bridge.steps()));
	return kExitOk;
}

}  // namespace ftppc_sitl
