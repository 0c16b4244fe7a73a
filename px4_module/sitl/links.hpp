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

// Sockets of ftppc_sitl: the simulator link (TCP client, as PX4 SITL) and the GCS/API
// link (UDP, as PX4 SITL), both non-blocking and driven by the poll() loop of SitlLoop.
// A link moves bytes and frames MAVLink; what the messages mean is decided elsewhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <netinet/in.h>
#include <sys/socket.h>

#include "sitl_mavlink.hpp"

namespace ftppc_sitl
{

// Outgoing bytes of one loop iteration, flushed with a single send() (one TCP segment
// per control step: FTPPC_STATUS and HIL_ACTUATOR_CONTROLS travel together).
class TxBuffer
{
public:
	bool append(const mavlink_message_t &msg);  // false if full (message dropped)
	const uint8_t *data() const { return _bytes; }
	size_t size() const { return _size; }
	void consume(size_t n);                      // drop the first n bytes (sent)
	void clear() { _size = 0; }

private:
	static constexpr size_t kCapacity = 64 * 1024;
	uint8_t _bytes[kCapacity];
	size_t _size{0};
};

// Frames MAVLink from a byte stream with its own parser state (no global channel).
class MavlinkFramer
{
public:
	// Feeds one byte; true when it completed a message with a good CRC (then message()).
	bool feed(uint8_t byte)
	{
		const uint8_t result = mavlink_frame_char_buffer(&_rx, &_status, byte, &_msg, &_msg_status);
		_bad_crcs += result == MAVLINK_FRAMING_BAD_CRC;
		return result == MAVLINK_FRAMING_OK;
	}
	// Frames dropped for a bad CRC so far.
	uint64_t badCrcs() const { return _bad_crcs; }
	// From now on a message is complete only if signed with `signing`'s key, or unsigned and
	// let through by its accept_unsigned_callback.
	void requireSignature(mavlink_signing_t *signing, mavlink_signing_streams_t *streams)
	{
		_status.signing = signing;
		_status.signing_streams = streams;
	}
	const mavlink_message_t &message() const { return _msg; }

private:
	mavlink_message_t _rx{};
	mavlink_status_t _status{};
	mavlink_message_t _msg{};
	mavlink_status_t _msg_status{};
	uint64_t _bad_crcs{0};
};

enum class LinkEvent { None, Connected, Data, Closed, Error };
enum class ConnectStart { Pending, Connected, Failed };

// Receive buffer of one service() call.
struct RxChunk {
	static constexpr size_t kCapacity = 16 * 1024;
	uint8_t bytes[kCapacity];
	size_t size{0};
};

// Stream client to the simulator: TCP (PX4 SITL's link) or a Unix-domain socket (a simulator
// on the same host: the same bytes, without the TCP/IP stack's work on every send). Connect
// attempts are retried (the simulator may not listen yet) until the caller's connect
// deadline; TCP_NODELAY keeps the lockstep round trip short.
class SimClientLink
{
public:
	~SimClientLink();
	bool resolve(const char *host, uint16_t port);  // false: not an IPv4 address or host name
	bool useUnixPath(const char *path);              // false: longer than a socket path can be
	ConnectStart startConnect();                      // Failed: retry later (lastError())
	int fd() const { return _fd; }
	bool connected() const { return _connected; }
	short pollEvents() const;
	// Called when poll() reports events on fd(): finishes a pending connect, or reads
	// what is there into rx (Data), or reports the peer's close / an error.
	LinkEvent service(short revents, RxChunk &rx);
	bool sendAll(TxBuffer &tx, int timeout_ms);      // false: error or stalled past timeout_ms
	void close();
	const char *lastError() const { return _error; }

private:
	LinkEvent finishConnect();
	int _fd{-1};
	bool _connected{false};
	sockaddr_storage _addr{};
	socklen_t _addr_len{0};
	char _error[128] {};
};

// UDP socket bound to a local address and port, sending to a remote port (PX4 SITL: local
// 14580, remote 14540 on localhost).
class UdpLink
{
public:
	~UdpLink();
	bool open(const char *local_host, uint16_t local_port, const char *remote_host, uint16_t remote_port);
	int fd() const { return _fd; }
	bool receive(RxChunk &rx);                  // one datagram; false if none
	void send(const mavlink_message_t &msg);    // one datagram per message
	const char *lastError() const { return _error; }

private:
	int _fd{-1};
	sockaddr_in _remote{};
	char _error[128] {};
};

}  // namespace ftppc_sitl
