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

#include "sitl_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ftppc_sitl
{

const char kUsage[] =
	"usage: ftppc_sitl [--sim-host H] [--sim-port P | --sim-unix PATH] [--gcs-local-port P] [--gcs-remote-port P]\n"
	"                  [--gcs-remote-host H] [--gcs-host H] [--gcs-signing-key FILE]\n"
	"                  [--controller NAME] [--param NAME=VALUE ...]\n"
	"                  [--connect-timeout-s S] [--link-timeout-s S] [--list-params[=tsv|json]]\n"
	"Host autopilot: the ftppc core as a MAVLink flight controller. TCP client of the\n"
	"simulator (lockstep on HIL_SENSOR), UDP GCS/API link (heartbeat, parameters, commands).\n"
	"--sim-unix: the simulator's Unix-domain stream socket instead of TCP (same host, same bytes).\n"
	"--gcs-host: address the GCS socket binds (default 127.0.0.1; 0.0.0.0 = every interface).\n"
	"--gcs-signing-key: MAVLink 2 signing on the GCS link with the key in FILE (64 hex digits);\n"
	"  unsigned or wrongly signed PARAM_SET, COMMAND_LONG and COMMAND_INT are then refused.\n"
	"Exit status: 0 on SIGTERM/SIGINT, 2 bad arguments, 3 link not established or lost.\n";

namespace
{

bool parsePort(const char *text, uint16_t &out)
{
	errno = 0;
	char *end = nullptr;
	const long v = std::strtol(text, &end, 10);

	if (end == text || *end != '\0' || errno != 0 || v < 1 || v > 65535) {
		return false;
	}

	out = static_cast<uint16_t>(v);
	return true;
}

bool parsePositiveSeconds(const char *text, float &out)
{
	errno = 0;
	char *end = nullptr;
	const float v = std::strtof(text, &end);

	if (end == text || *end != '\0' || errno != 0 || !std::isfinite(v) || !(v > 0.f)) {
		return false;
	}

	out = v;
	return true;
}

}  // namespace

bool parseOptions(int argc, char **argv, SitlOptions &out, char *error, int error_size)
{
	out = SitlOptions{};

	for (int i = 1; i < argc; ++i) {
		const char *arg = argv[i];

		if (std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0) {
			out.help = true;
			continue;
		}

		if (std::strcmp(arg, "--list-params") == 0 || std::strcmp(arg, "--list-params=tsv") == 0) {
			out.list_params = ListFormat::Tsv;
			continue;
		}

		if (std::strcmp(arg, "--list-params=json") == 0) {
			out.list_params = ListFormat::Json;
			continue;
		}

		const bool takes_value = std::strcmp(arg, "--sim-host") == 0 || std::strcmp(arg, "--sim-port") == 0 ||
					 std::strcmp(arg, "--gcs-local-port") == 0 || std::strcmp(arg, "--gcs-remote-port") == 0 ||
					 std::strcmp(arg, "--gcs-remote-host") == 0 || std::strcmp(arg, "--controller") == 0 ||
					 std::strcmp(arg, "--param") == 0 || std::strcmp(arg, "--connect-timeout-s") == 0 ||
					 std::strcmp(arg, "--link-timeout-s") == 0 || std::strcmp(arg, "--gcs-host") == 0 ||
					 std::strcmp(arg, "--gcs-signing-key") == 0 || std::strcmp(arg, "--sim-unix") == 0;

		if (!takes_value) {
			std::snprintf(error, static_cast<size_t>(error_size), "unknown argument '%s' (see --help)", arg);
			return false;
		}

		if (i + 1 >= argc) {
			std::snprintf(error, static_cast<size_t>(error_size), "%s: missing value", arg);
			return false;
		}

		const char *value = argv[++i];
		bool ok = true;
		const char *expected = "";

		if (std::strcmp(arg, "--sim-host") == 0) {
			out.sim_host = value;

		} else if (std::strcmp(arg, "--sim-unix") == 0) {
			out.sim_unix = value;

		} else if (std::strcmp(arg, "--gcs-remote-host") == 0) {
			out.gcs_remote_host = value;

		} else if (std::strcmp(arg, "--gcs-host") == 0) {
			out.gcs_host = value;

		} else if (std::strcmp(arg, "--gcs-signing-key") == 0) {
			out.gcs_signing_key = value;

		} else if (std::strcmp(arg, "--sim-port") == 0) {
			ok = parsePort(value, out.sim_port);
			expected = "a port 1-65535";

		} else if (std::strcmp(arg, "--gcs-local-port") == 0) {
			ok = parsePort(value, out.gcs_local_port);
			expected = "a port 1-65535";

		} else if (std::strcmp(arg, "--gcs-remote-port") == 0) {
			ok = parsePort(value, out.gcs_remote_port);
			expected = "a port 1-65535";

		} else if (std::strcmp(arg, "--controller") == 0) {
			out.controller = value;

		} else if (std::strcmp(arg, "--connect-timeout-s") == 0) {
			ok = parsePositiveSeconds(value, out.connect_timeout_s);
			expected = "seconds > 0";

		} else if (std::strcmp(arg, "--link-timeout-s") == 0) {
			ok = parsePositiveSeconds(value, out.link_timeout_s);
			expected = "seconds > 0";

		} else {  // --param NAME=VALUE, then any further NAME=VALUE words
			for (;;) {
				const char *eq = std::strchr(value, '=');

				if (eq == nullptr || eq == value || eq[1] == '\0') {
					std::snprintf(error, static_cast<size_t>(error_size), "--param: '%s' is not NAME=VALUE", value);
					return false;
				}

				if (out.param_count >= SitlOptions::kMaxParams) {
					std::snprintf(error, static_cast<size_t>(error_size), "--param: more than %d values",
						      SitlOptions::kMaxParams);
					return false;
				}

				out.param_args[out.param_count++] = value;

				if (i + 1 < argc && argv[i + 1][0] != '-' && std::strchr(argv[i + 1], '=') != nullptr) {
					value = argv[++i];

				} else {
					break;
				}
			}
		}

		if (!ok) {
			std::snprintf(error, static_cast<size_t>(error_size), "%s: '%s' is not %s", arg, value, expected);
			return false;
		}
	}

	if (out.gcs_local_port == out.gcs_remote_port && std::strcmp(out.gcs_remote_host, "127.0.0.1") == 0) {
		std::snprintf(error, static_cast<size_t>(error_size),
			      "--gcs-local-port and --gcs-remote-port are both %u: the autopilot would talk to itself",
			      out.gcs_local_port);
		return false;
	}

	return true;
}

}  // namespace ftppc_sitl
