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

#include "links.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace ftppc_sitl
{

namespace
{

bool setNonBlocking(int fd)
{
	const int flags = fcntl(fd, F_GETFL, 0);
	return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

bool resolveIpv4(const char *host, uint16_t port, sockaddr_in &out)
{
	std::memset(&out, 0, sizeof(out));
	out.sin_family = AF_INET;
	out.sin_port = htons(port);

	if (inet_pton(AF_INET, host, &out.sin_addr) == 1) {
		return true;
	}

	addrinfo hints{};
	hints.ai_family = AF_INET;
	addrinfo *res = nullptr;

	if (getaddrinfo(host, nullptr, &hints, &res) != 0 || res == nullptr) {
		return false;
	}

	out.sin_addr = reinterpret_cast<sockaddr_in *>(res->ai_addr)->sin_addr;
	freeaddrinfo(res);
	return true;
}

}  // namespace

// ---- TxBuffer

bool TxBuffer::append(const mavlink_message_t &msg)
{
	if (_size + MAVLINK_MAX_PACKET_LEN > kCapacity) {
		return false;
	}

	_size += mavlink_msg_to_send_buffer(_bytes + _size, &msg);
	return true;
}

void TxBuffer::consume(size_t n)
{
	if (n >= _size) {
		_size = 0;
		return;
	}

	std::memmove(_bytes, _bytes + n, _size - n);
	_size -= n;
}

// ---- SimClientLink

SimClientLink::~SimClientLink() { close(); }

bool SimClientLink::resolve(const char *host, uint16_t port)
{
	sockaddr_in in{};

	if (!resolveIpv4(host, port, in)) {
		return false;
	}

	std::memset(&_addr, 0, sizeof(_addr));
	std::memcpy(&_addr, &in, sizeof(in));
	_addr_len = sizeof(in);
	return true;
}

bool SimClientLink::useUnixPath(const char *path)
{
	sockaddr_un un{};

	if (std::strlen(path) >= sizeof(un.sun_path)) {
		return false;
	}

	un.sun_family = AF_UNIX;
	std::strncpy(un.sun_path, path, sizeof(un.sun_path) - 1);
	std::memset(&_addr, 0, sizeof(_addr));
	std::memcpy(&_addr, &un, sizeof(un));
	_addr_len = sizeof(un);
	return true;
}

ConnectStart SimClientLink::startConnect()
{
	close();
	_fd = socket(_addr.ss_family, SOCK_STREAM, 0);

	if (_fd < 0 || !setNonBlocking(_fd)) {
		std::snprintf(_error, sizeof(_error), "socket: %s", std::strerror(errno));
		close();
		return ConnectStart::Failed;
	}

	if (_addr.ss_family == AF_INET) {
		const int one = 1;
		setsockopt(_fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
	}

	if (connect(_fd, reinterpret_cast<const sockaddr *>(&_addr), _addr_len) == 0) {
		_connected = true;
		return ConnectStart::Connected;
	}

	if (errno == EINPROGRESS) {
		return ConnectStart::Pending;
	}

	std::snprintf(_error, sizeof(_error), "connect: %s", std::strerror(errno));
	close();
	return ConnectStart::Failed;
}

short SimClientLink::pollEvents() const
{
	return _connected ? POLLIN : POLLOUT;
}

LinkEvent SimClientLink::finishConnect()
{
	int err = 0;
	socklen_t len = sizeof(err);

	if (getsockopt(_fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0) {
		err = errno;
	}

	if (err != 0) {
		std::snprintf(_error, sizeof(_error), "connect: %s", std::strerror(err));
		close();
		return LinkEvent::Error;
	}

	_connected = true;
	return LinkEvent::Connected;
}

LinkEvent SimClientLink::service(short revents, RxChunk &rx)
{
	rx.size = 0;

	if (_fd < 0) {
		return LinkEvent::None;
	}

	if (!_connected) {
		return (revents & (POLLOUT | POLLERR | POLLHUP)) ? finishConnect() : LinkEvent::None;
	}

	if ((revents & (POLLIN | POLLERR | POLLHUP)) == 0) {
		return LinkEvent::None;
	}

	const ssize_t n = recv(_fd, rx.bytes, RxChunk::kCapacity, 0);

	if (n > 0) {
		rx.size = static_cast<size_t>(n);
		return LinkEvent::Data;
	}

	if (n == 0) {
		std::snprintf(_error, sizeof(_error), "closed by the simulator");
		return LinkEvent::Closed;
	}

	if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
		return LinkEvent::None;
	}

	std::snprintf(_error, sizeof(_error), "recv: %s", std::strerror(errno));
	return LinkEvent::Error;
}

bool SimClientLink::sendAll(TxBuffer &tx, int timeout_ms)
{
	while (tx.size() > 0) {
		const ssize_t n = send(_fd, tx.data(), tx.size(), MSG_NOSIGNAL);

		if (n > 0) {
			tx.consume(static_cast<size_t>(n));
			continue;
		}

		if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
			// The simulator is not reading: wait for room, but never forever.
			pollfd p{_fd, POLLOUT, 0};
			const int r = poll(&p, 1, timeout_ms);

			if (r == 0) {
				std::snprintf(_error, sizeof(_error), "send stalled for %d ms", timeout_ms);
				return false;
			}

			continue;
		}

		std::snprintf(_error, sizeof(_error), "send: %s", std::strerror(errno));
		return false;
	}

	return true;
}

void SimClientLink::close()
{
	if (_fd >= 0) {
		::close(_fd);
	}

	_fd = -1;
	_connected = false;
}

// ---- UdpLink

UdpLink::~UdpLink()
{
	if (_fd >= 0) {
		::close(_fd);
	}
}

bool UdpLink::open(const char *local_host, uint16_t local_port, const char *remote_host, uint16_t remote_port)
{
	sockaddr_in local{};

	if (!resolveIpv4(local_host, local_port, local)) {
		std::snprintf(_error, sizeof(_error), "cannot resolve %s", local_host);
		return false;
	}

	if (!resolveIpv4(remote_host, remote_port, _remote)) {
		std::snprintf(_error, sizeof(_error), "cannot resolve %s", remote_host);
		return false;
	}

	_fd = socket(AF_INET, SOCK_DGRAM, 0);

	if (_fd < 0 || !setNonBlocking(_fd)) {
		std::snprintf(_error, sizeof(_error), "socket: %s", std::strerror(errno));
		return false;
	}

	if (bind(_fd, reinterpret_cast<const sockaddr *>(&local), sizeof(local)) != 0) {
		std::snprintf(_error, sizeof(_error), "bind UDP %s:%u: %s", local_host, local_port, std::strerror(errno));
		return false;
	}

	return true;
}

bool UdpLink::receive(RxChunk &rx)
{
	rx.size = 0;
	const ssize_t n = recv(_fd, rx.bytes, RxChunk::kCapacity, 0);

	if (n <= 0) {
		return false;
	}

	rx.size = static_cast<size_t>(n);
	return true;
}

void UdpLink::send(const mavlink_message_t &msg)
{
	uint8_t buf[MAVLINK_MAX_PACKET_LEN];
	const uint16_t len = mavlink_msg_to_send_buffer(buf, &msg);
	// Best effort, as PX4: a GCS that is not listening yet costs nothing (ECONNREFUSED ignored).
	(void)sendto(_fd, buf, len, MSG_NOSIGNAL, reinterpret_cast<const sockaddr *>(&_remote), sizeof(_remote));
}

}  // namespace ftppc_sitl
