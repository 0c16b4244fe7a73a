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

// ftppc_sitl embedded in a simulator's process: the same autopilot as the binary (core,
// SimBridge, GCS server on its UDP link), with the simulator link a function call instead of
// a socket. The simulator hands over the bytes it would send on the link and gets back the
// bytes the binary would answer (FTPPC_STATUS, HIL_ACTUATOR_CONTROLS): the same MAVLink
// frames, parsed and built by the same code. No context switch per step, which on a small VM
// costs more than the step itself. The GCS link (parameters, MAVSDK's fault injection,
// heartbeat, telemetry) runs on a thread of its own, as in the binary on wall time.
// One instance per process at a time (the MAVLink C library keeps per-channel state).
#pragma once

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FTPPC_SITL_EMBEDDED_API __attribute__((visibility("default")))

typedef struct ftppc_sitl_embedded ftppc_sitl_embedded;

// argv as ftppc_sitl's command line without the program name (--gcs-local-port,
// --gcs-remote-port, --controller, --param ...; the --sim-* options are refused). Returns NULL
// with one line in error on bad arguments, a GCS port that cannot be bound, or a second
// instance in the process.
FTPPC_SITL_EMBEDDED_API ftppc_sitl_embedded *ftppc_sitl_embedded_open(int argc, const char *const *argv, char *error, size_t error_size);

// One exchange: returns the answer's length in out, or -1 (ftppc_sitl_embedded_error says why).
FTPPC_SITL_EMBEDDED_API long ftppc_sitl_embedded_exchange(ftppc_sitl_embedded *sitl, const uint8_t *in, size_t size, uint8_t *out,
		size_t capacity);

FTPPC_SITL_EMBEDDED_API const char *ftppc_sitl_embedded_error(const ftppc_sitl_embedded *sitl);

// Steps answered so far.
FTPPC_SITL_EMBEDDED_API uint64_t ftppc_sitl_embedded_steps(const ftppc_sitl_embedded *sitl);

// Stops the GCS thread and frees everything; NULL is ignored.
FTPPC_SITL_EMBEDDED_API void ftppc_sitl_embedded_close(ftppc_sitl_embedded *sitl);

#ifdef __cplusplus
}
#endif
