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

// Command line of ftppc_sitl. Parsing is pure (no I/O) so that a test can drive it.
#pragma once

#include <cstdint>

namespace ftppc_sitl
{

enum class ListFormat { None, Tsv, Json };

struct SitlOptions {
	const char *sim_host{"127.0.0.1"};
	uint16_t sim_port{4560};           // PX4 SITL's simulator port
	const char *sim_unix{nullptr};     // a Unix-domain socket path instead of TCP sim_host:sim_port
	uint16_t gcs_local_port{14580};    // PX4 SITL instance 0 binds this ...
	uint16_t gcs_remote_port{14540};   // ... and sends to the API/offboard port
	const char *gcs_remote_host{"127.0.0.1"};
	// The GCS socket's own address: loopback unless a ground station on another host needs it.
	const char *gcs_host{"127.0.0.1"};
	const char *gcs_signing_key{nullptr};  // file with the MAVLink 2 signing key (64 hex digits)
	const char *controller{nullptr};   // a name controllerFromName() knows
	static constexpr int kMaxParams = 256;
	const char *param_args[kMaxParams] {}; // "NAME=VALUE", checked against the table later
	int param_count{0};
	float connect_timeout_s{30.f};
	float link_timeout_s{10.f};
	ListFormat list_params{ListFormat::None};
	bool help{false};
};

// Returns true on success; otherwise error holds one line (no trailing newline).
bool parseOptions(int argc, char **argv, SitlOptions &out, char *error, int error_size);

extern const char kUsage[];

}  // namespace ftppc_sitl
