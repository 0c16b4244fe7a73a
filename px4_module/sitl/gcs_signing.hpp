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

// MAVLink 2 signing of the GCS link (--gcs-signing-key FILE): outgoing messages are signed
// with the key, and a message that changes something (PARAM_SET, COMMAND_LONG, COMMAND_INT)
// is taken only with a valid signature; reads (heartbeat, parameter requests, ping) may come
// unsigned, so a ground station without the key still sees the autopilot.
#pragma once

#include <cstddef>
#include <cstdint>

#include "links.hpp"
#include "sitl_mavlink.hpp"

namespace ftppc_sitl
{

constexpr size_t kSigningKeyBytes = 32;

// The key file: 64 hex digits, surrounding whitespace allowed. False: `error` holds one line.
bool loadSigningKey(const char *path, uint8_t (&key)[kSigningKeyBytes], char *error, size_t error_size);

// The unsigned messages a signing link still accepts (the accept_unsigned_callback).
bool acceptUnsigned(const mavlink_status_t *status, uint32_t msgid);

class GcsSigning
{
public:
	// Makes `framer` check signatures with the key. The timestamp starts at the wall clock
	// (signing's 10 us units since 2015-01-01), as the protocol asks, so a restarted autopilot
	// is not taken for a replay. GcsServer::signOutgoing signs what the GCS link sends.
	void enable(const uint8_t (&key)[kSigningKeyBytes], MavlinkFramer &framer);
	mavlink_signing_t *signing() { return &_signing; }
	mavlink_signing_streams_t *streams() { return &_streams; }

private:
	mavlink_signing_t _signing{};
	mavlink_signing_streams_t _streams{};
};

}  // namespace ftppc_sitl
