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

#include "sitl_embedded.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>
#include <pthread.h>
#include <thread>
#include <unistd.h>

#include "sitl_loop.hpp"
#include "sitl_options.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"

namespace
{

using namespace ftppc_sitl;

std::atomic<bool> g_open{false};
constexpr char kGcsThreadName[] =
	"ftppc_sitl_gcs";  // at most 15 characters (pthread_setname_np)  // one instance per process: the MAVLink channels are global

// The command line's words, kept for the instance's life (SitlOptions points into them).
struct Arguments {
	static constexpr int kMaxWords = 2 * SitlOptions::kMaxParams + 32;
	static constexpr size_t kTextBytes = 16 * 1024;
	char text[kTextBytes] {};
	char *words[kMaxWords + 1] {};
	int count{0};

	bool copy(int argc, const char *const *argv, char *error, size_t error_size)
	{
		size_t used = 0;
		words[count++] = text;  // the program name parseOptions skips
		text[used++] = '\0';

		for (int i = 0; i < argc; ++i) {
			const size_t len = std::strlen(argv[i]) + 1;

			if (count == kMaxWords || used + len > kTextBytes) {
				std::snprintf(error, error_size, "command line too long (%d words)", argc);
				return false;
			}

			std::memcpy(text + used, argv[i], len);
			words[count++] = text + used;
			used += len;
		}

		return true;
	}
};

bool refusesSimOption(int argc, const char *const *argv, char *error, size_t error_size)
{
	for (int i = 0; i < argc; ++i) {
		if (std::strncmp(argv[i], "--sim-", 6) == 0) {
			std::snprintf(error, error_size, "%s: embedded, the simulator link is ftppc_sitl_embedded_exchange()",
				      argv[i]);
			return true;
		}
	}

	return false;
}

}  // namespace

struct ftppc_sitl_embedded {
	Arguments args;
	SitlOptions options;
	ftppc::StackParams params;  // defaults: the paper's values
	ftppc::FaultParams fault_params;
	ParamTable table{params, fault_params};
	SitlLoop *loop{nullptr};
	std::atomic<bool> stop{false};
	int wake[2] {-1, -1};
	std::thread gcs;

	~ftppc_sitl_embedded()
	{
		stop.store(true);

		if (wake[1] >= 0) {
			const char byte = 1;
			(void)!write(wake[1], &byte, 1);
		}

		if (gcs.joinable()) {
			gcs.join();
		}

		delete loop;

		for (int fd : wake) {
			if (fd >= 0) {
				::close(fd);
			}
		}
	}
};

extern "C" ftppc_sitl_embedded *ftppc_sitl_embedded_open(int argc, const char *const *argv, char *error,
		size_t error_size)
{
	bool expected = false;

	if (!g_open.compare_exchange_strong(expected, true)) {
		std::snprintf(error, error_size, "an embedded ftppc_sitl is already open in this process");
		return nullptr;
	}

	ftppc_sitl_embedded *sitl = new (std::nothrow) ftppc_sitl_embedded;
	char why[256] = "out of memory";
	bool ok = sitl != nullptr && !refusesSimOption(argc, argv, why, sizeof(why))
		  && sitl->args.copy(argc, argv, why, sizeof(why))
		  && parseOptions(sitl->args.count, sitl->args.words, sitl->options, why, sizeof(why));

	if (ok && !applyArguments(sitl->options, sitl->table, sitl->params)) {
		std::snprintf(why, sizeof(why), "bad --param or --controller (see stderr)");
		ok = false;
	}

	if (ok && pipe(sitl->wake) != 0) {
		std::snprintf(why, sizeof(why), "pipe: errno %d", errno);
		ok = false;
	}

	if (ok) {
		sitl->loop = new (std::nothrow) SitlLoop(sitl->options, sitl->table, sitl->params);
		ok = sitl->loop != nullptr && sitl->loop->openEmbedded() == kExitOk;

		if (!ok) {
			std::snprintf(why, sizeof(why), "GCS link not opened (see stderr)");
		}
	}

	if (!ok) {
		std::snprintf(error, error_size, "%s", why);
		delete sitl;
		g_open.store(false);
		return nullptr;
	}

	// The GCS thread takes no signal: the simulator's process handles them on its own threads.
	sigset_t all, previous;
	sigfillset(&all);
	pthread_sigmask(SIG_BLOCK, &all, &previous);
	sitl->gcs = std::thread([sitl] {
		// Named, so that `top -H` and /proc/PID/task/*/comm show an open instance (one per run).
		pthread_setname_np(pthread_self(), kGcsThreadName);
		sitl->loop->runGcs(sitl->stop, sitl->wake[0]);
	});
	pthread_sigmask(SIG_SETMASK, &previous, nullptr);
	return sitl;
}

extern "C" long ftppc_sitl_embedded_exchange(ftppc_sitl_embedded *sitl, const uint8_t *in, size_t size, uint8_t *out,
		size_t capacity)
{
	return sitl->loop->exchange(in, size, out, capacity);
}

extern "C" const char *ftppc_sitl_embedded_error(const ftppc_sitl_embedded *sitl)
{
	return sitl->loop->lastError();
}

extern "C" uint64_t ftppc_sitl_embedded_steps(const ftppc_sitl_embedded *sitl)
{
	return sitl->loop->steps();
}

extern "C" void ftppc_sitl_embedded_close(ftppc_sitl_embedded *sitl)
{
	if (sitl != nullptr) {
		delete sitl;
		g_open.store(false);
	}
}
