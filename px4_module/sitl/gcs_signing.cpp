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

#include "gcs_signing.hpp"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace ftppc_sitl
{

namespace
{

constexpr uint64_t kSigningEpochUnixS = 1420070400;  // 2015-01-01T00:00:00Z

int hexValue(int c)
{
	if (c >= '0' && c <= '9') { return c - '0'; }

	if (c >= 'a' && c <= 'f') { return c - 'a' + 10; }

	if (c >= 'A' && c <= 'F') { return c - 'A' + 10; }

	return -1;
}

}  // namespace

bool loadSigningKey(const char *path, uint8_t (&key)[kSigningKeyBytes], char *error, size_t error_size)
{
	std::FILE *f = std::fopen(path, "rb");

	if (f == nullptr) {
		std::snprintf(error, error_size, "--gcs-signing-key: cannot read '%s': %s", path, std::strerror(errno));
		return false;
	}

	char text[256];
	const size_t n = std::fread(text, 1, sizeof(text), f);
	std::fclose(f);
	size_t begin = 0, end = n;

	while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) { ++begin; }

	while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) { --end; }

	bool ok = n < sizeof(text) && end - begin == 2 * kSigningKeyBytes;

	for (size_t i = 0; ok && i < kSigningKeyBytes; ++i) {
		const int hi = hexValue(text[begin + 2 * i]);
		const int lo = hexValue(text[begin + 2 * i + 1]);
		ok = hi >= 0 && lo >= 0;
		key[i] = static_cast<uint8_t>(ok ? hi * 16 + lo : 0);
	}

	if (!ok) {
		std::snprintf(error, error_size, "--gcs-signing-key: '%s' does not hold a key of 64 hex digits", path);
	}

	return ok;
}

bool acceptUnsigned(const mavlink_status_t *, uint32_t msgid)
{
	switch (msgid) {
	case MAVLINK_MSG_ID_HEARTBEAT:
	case MAVLINK_MSG_ID_PARAM_REQUEST_LIST:
	case MAVLINK_MSG_ID_PARAM_REQUEST_READ:
	case MAVLINK_MSG_ID_PING:
		return true;

	default:  // PARAM_SET, COMMAND_LONG, COMMAND_INT and anything else
		return false;
	}
}

void GcsSigning::enable(const uint8_t (&key)[kSigningKeyBytes], MavlinkFramer &framer)
{
	std::memcpy(_signing.secret_key, key, kSigningKeyBytes);
	_signing.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
	_signing.link_id = 0;
	timespec ts;
	clock_gettime(CLOCK_REALTIME, &ts);
	const uint64_t unix_s = static_cast<uint64_t>(ts.tv_sec);
	_signing.timestamp = unix_s > kSigningEpochUnixS
			     ? (unix_s - kSigningEpochUnixS) * 100000u + static_cast<uint64_t>(ts.tv_nsec) / 10000u
			     : 0u;
	_signing.accept_unsigned_callback = acceptUnsigned;
	framer.requireSignature(&_signing, &_streams);
}

}  // namespace ftppc_sitl
