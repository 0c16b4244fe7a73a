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

// ftppc_sitl: the ftppc core as a host MAVLink autopilot, in place of PX4 SITL.
// main() parses the command line and the parameter overrides, then hands over to
// SitlLoop (sitl_loop.hpp), the single-threaded poll() loop over both links.
#include <csignal>
#include <cstdio>
#include <cstring>

#include "controller_type.hpp"
#include "sitl_loop.hpp"
#include "sitl_options.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"

namespace
{

using namespace ftppc_sitl;

volatile std::sig_atomic_t g_stop_signal = 0;  // set by SIGTERM/SIGINT only

void onStopSignal(int sig) { g_stop_signal = sig; }

void printJsonString(const char *s)
{
	std::putchar('"');

	for (; *s != '\0'; ++s) {
		if (*s == '"' || *s == '\\') {
			std::putchar('\\');
		}

		std::putchar(*s);
	}

	std::putchar('"');
}

void listParams(const ParamTable &table, ListFormat format)
{
	if (format == ListFormat::Tsv) {
		std::printf("name\ttype\tdefault\tmin\tmax\tunit\tdescription\n");

	} else {
		std::printf("[\n");
	}

	for (size_t i = 0; i < table.count(); ++i) {
		const ftppc::ParamInfo &p = table.info(i);
		const char *type = p.type == ftppc::ParamType::Int32 ? "int32" : "float";

		if (format == ListFormat::Tsv) {
			std::printf("%s\t%s\t%.7g\t%.7g\t%.7g\t%s\t%s\n", p.name, type, static_cast<double>(p.default_value),
				    static_cast<double>(p.min_value), static_cast<double>(p.max_value), p.unit, p.description);

		} else {
			std::printf("  {\"name\": ");
			printJsonString(p.name);
			std::printf(", \"type\": \"%s\", \"default\": %.7g, \"min\": %.7g, \"max\": %.7g, \"unit\": ", type,
				    static_cast<double>(p.default_value), static_cast<double>(p.min_value),
				    static_cast<double>(p.max_value));
			printJsonString(p.unit);
			std::printf(", \"description\": ");
			printJsonString(p.description);
			std::printf("}%s\n", i + 1 < table.count() ? "," : "");
		}
	}

	if (format == ListFormat::Json) {
		std::printf("]\n");
	}
}

void installSignalHandlers()
{
	struct sigaction sa {};
	sa.sa_handler = onStopSignal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;  // no SA_RESTART: poll() returns EINTR and the loop sees the flag
	sigaction(SIGTERM, &sa, nullptr);
	sigaction(SIGINT, &sa, nullptr);
	std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace

int main(int argc, char **argv)
{
	SitlOptions opt;
	char error[256];

	if (!parseOptions(argc, argv, opt, error, sizeof(error))) {
		std::fprintf(stderr, "ftppc_sitl: %s\n", error);
		return kExitBadArguments;
	}

	if (opt.help) {
		std::fputs(kUsage, stdout);
		return kExitOk;
	}

	static ftppc::StackParams params;  // defaults: the paper's values
	static ftppc::FaultParams fault_params;
	ParamTable table(params, fault_params);

	if (opt.list_params != ListFormat::None) {
		listParams(table, opt.list_params);
		return kExitOk;
	}

	if (!applyArguments(opt, table, params)) {
		return kExitBadArguments;
	}

	installSignalHandlers();
	static SitlLoop loop(opt, table, params);  // large buffers: static storage, not the stack
	return loop.run(g_stop_signal);
}
