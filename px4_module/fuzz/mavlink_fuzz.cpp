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

// libFuzzer target: ftppc_sitl's MAVLink dispatch on both links, fed raw bytes.
//
// The input is a sequence of chunks, each as one read of a link would deliver it:
//   tag (bit 0: 0 simulator TCP link, 1 GCS UDP link), length (one byte), that many bytes.
// Bit 7 of the first tag runs the GCS link signed (a fixed key): then no PARAM_SET,
// COMMAND_LONG or COMMAND_INT may reach the handlers (mutation cannot forge a signature).
// Each chunk goes through the link's own MavlinkFramer into SimBridge::onMessage or
// GcsServer::onMessage, wired as SitlLoop wires them (one ControlStack, one fault stage,
// one parameter table shared by both links). A ProtocolError ends the input, as it ends
// the process. After every simulator chunk the replies the bridge queued are parsed back:
// HIL_ACTUATOR_CONTROLS must carry finite surfaces in [-1, 1] and a throttle in [0, 1],
// FTPPC_STATUS finite commanded and applied deflections within the surface limit.
//
// Random bytes almost never carry a valid CRC, so the custom mutator below rewrites the CRC
// of every whole frame it finds after libFuzzer's own mutation (seven times in eight, so
// frames with a bad CRC keep reaching the parser too). The bytes the parser sees are the
// wire bytes; nothing in the shell is compiled differently for fuzzing.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "control_stack.hpp"
#include "fuzz_checks.hpp"
#include "gcs_server.hpp"
#include "gcs_signing.hpp"
#include "links.hpp"
#include "sim_bridge.hpp"
#include "sitl_mavlink.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"
#include "surface_fault_stage.hpp"

extern "C" size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size);

namespace
{

using namespace ftppc_sitl;

constexpr size_t kChunkHeader = 2;
constexpr uint8_t kGcsLinkBit = 1;
// Set in the first tag: the GCS link runs signed (--gcs-signing-key) with kKey.
constexpr uint8_t kSigningBit = 0x80;
constexpr uint8_t kKey[kSigningKeyBytes] = {0x46, 0x55, 0x5a, 0x5a, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
					    13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28
					   };

[[noreturn]] void violation(const char *what, double value) { ftppc_fuzz::violation("mavlink_fuzz", what, value); }

void checkUnit(const char *what, float v, float lo, float hi) { ftppc_fuzz::checkRange("mavlink_fuzz", what, v, lo, hi); }

// The replies of one simulator chunk, as the simulator would parse them.
void checkReplies(const TxBuffer &tx, float limit_rad)
{
	MavlinkFramer framer;
	// The surfaces are clipped in float to +-limit; the ratio may round one ulp past 1.
	const float tol = 1e-6f;

	for (size_t i = 0; i < tx.size(); ++i) {
		if (!framer.feed(tx.data()[i])) {
			continue;
		}

		const mavlink_message_t &msg = framer.message();

		if (msg.msgid == MAVLINK_MSG_ID_HIL_ACTUATOR_CONTROLS) {
			mavlink_hil_actuator_controls_t ac;
			mavlink_msg_hil_actuator_controls_decode(&msg, &ac);

			for (int c = 0; c < 3; ++c) {
				checkUnit("HIL_ACTUATOR_CONTROLS surface outside [-1, 1]", ac.controls[c], -1.f - tol, 1.f + tol);
			}

			checkUnit("HIL_ACTUATOR_CONTROLS throttle outside [0, 1]", ac.controls[kThrottleChannel], 0.f, 1.f);

		} else if (msg.msgid == MAVLINK_MSG_ID_FTPPC_STATUS) {
			mavlink_ftppc_status_t st;
			mavlink_msg_ftppc_status_decode(&msg, &st);

			for (int c = 0; c < 3; ++c) {
				checkUnit("FTPPC_STATUS u_cmd_rad outside the surface limit", st.u_cmd_rad[c], -limit_rad, limit_rad);
				checkUnit("FTPPC_STATUS u_applied_rad outside the surface limit", st.u_applied_rad[c], -limit_rad,
					  limit_rad);
			}

			checkUnit("FTPPC_STATUS throttle outside [0, 1]", st.throttle, 0.f, 1.f);
		}
	}
}

// One ftppc_sitl without its sockets: the GCS replies go to a UdpLink that was never
// opened (sendto on no socket fails and is ignored, as a GCS that is not listening).
struct Autopilot {
	ftppc::StackParams params{};
	ftppc::FaultParams fault_params{};
	ParamTable table{params, fault_params};
	ftppc::ControlStack stack;
	ftppc::SurfaceFaultStage faults;
	SimBridge bridge{stack, faults};
	UdpLink gcs_link;
	GcsServer gcs{gcs_link, table, params, stack, faults};
	MavlinkFramer sim_framer;
	MavlinkFramer gcs_framer;
	GcsSigning signing;
	bool signed_link{false};
	TxBuffer sim_tx;

	Autopilot() { stack.setParams(params); }
	// The outgoing signing state is the packing translation unit's (a global channel): it may
	// not point into this input's Autopilot once the next input runs.
	~Autopilot() { gcs.signOutgoing(nullptr, nullptr); }

	void enableSigning()
	{
		signing.enable(kKey, gcs_framer);
		gcs.signOutgoing(signing.signing(), signing.streams());
		signed_link = true;
	}

	// false: the process would exit here (lockstep protocol error).
	bool simChunk(const uint8_t *bytes, size_t n)
	{
		for (size_t i = 0; i < n; ++i) {
			if (sim_framer.feed(bytes[i]) && bridge.onMessage(sim_framer.message(), sim_tx) == StepResult::ProtocolError) {
				return false;
			}
		}

		checkReplies(sim_tx, stack.surfaceLimitRad());
		sim_tx.clear();  // sent
		return true;
	}

	// One datagram, then one loop iteration's share of a requested parameter list.
	void gcsChunk(const uint8_t *bytes, size_t n)
	{
		for (size_t i = 0; i < n; ++i) {
			if (gcs_framer.feed(bytes[i])) {
				checkSigned(gcs_framer.message());
				gcs.onMessage(gcs_framer.message());
			}
		}

		(void)gcs.streamParams(ftppc_sitl::kParamValuesPerPoll);
	}

	// A signed link takes a write only with a valid signature, which no mutation forges.
	void checkSigned(const mavlink_message_t &msg) const
	{
		const bool write = msg.msgid == MAVLINK_MSG_ID_PARAM_SET || msg.msgid == MAVLINK_MSG_ID_COMMAND_LONG ||
				   msg.msgid == MAVLINK_MSG_ID_COMMAND_INT;

		if (signed_link && write) {
			violation("signed GCS link took an unsigned write", static_cast<double>(msg.msgid));
		}
	}
};

// Rewrites the CRC of the whole MAVLink 1/2 frame starting at p (if any); returns its length
// (0: no frame of a known message fits).
size_t fixFrameCrc(uint8_t *p, size_t avail)
{
	size_t header;
	uint32_t msgid;
	uint8_t payload_len;
	size_t signature = 0;

	if (p[0] == MAVLINK_STX && avail >= MAVLINK_NUM_HEADER_BYTES) {
		header = MAVLINK_NUM_HEADER_BYTES;
		payload_len = p[1];
		msgid = p[7] | (static_cast<uint32_t>(p[8]) << 8) | (static_cast<uint32_t>(p[9]) << 16);
		signature = (p[2] & MAVLINK_IFLAG_SIGNED) ? MAVLINK_SIGNATURE_BLOCK_LEN : 0;

	} else if (p[0] == MAVLINK_STX_MAVLINK1 && avail >= 6) {
		header = 6;
		payload_len = p[1];
		msgid = p[5];

	} else {
		return 0;
	}

	const size_t frame = header + payload_len + MAVLINK_NUM_CHECKSUM_BYTES + signature;
	const mavlink_msg_entry_t *entry = mavlink_get_msg_entry(msgid);

	if (frame > avail || entry == nullptr) {
		return 0;
	}

	uint16_t crc = crc_calculate(p + 1, static_cast<uint16_t>(header - 1 + payload_len));
	crc_accumulate(entry->crc_extra, &crc);
	p[header + payload_len] = static_cast<uint8_t>(crc & 0xff);
	p[header + payload_len + 1] = static_cast<uint8_t>(crc >> 8);
	return frame;
}

void fixCrcs(uint8_t *data, size_t size)
{
	size_t pos = 0;

	while (pos + kChunkHeader <= size) {
		const size_t n = data[pos + 1];
		uint8_t *chunk = data + pos + kChunkHeader;
		const size_t avail = n < size - pos - kChunkHeader ? n : size - pos - kChunkHeader;

		for (size_t i = 0; i < avail;) {
			const size_t frame = fixFrameCrc(chunk + i, avail - i);
			i += frame > 0 ? frame : 1;
		}

		pos += kChunkHeader + n;
	}
}

}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
	size = LLVMFuzzerMutate(data, size, max_size);

	if (seed % 8 != 0) {
		fixCrcs(data, size);
	}

	return size;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	Autopilot ap;  // a fresh process per input

	if (size > 0 && (data[0] & kSigningBit) != 0) {
		ap.enableSigning();
	}

	size_t pos = 0;

	while (pos + kChunkHeader <= size) {
		const bool gcs = (data[pos] & kGcsLinkBit) != 0;
		size_t n = data[pos + 1];
		pos += kChunkHeader;
		n = n < size - pos ? n : size - pos;

		if (gcs) {
			ap.gcsChunk(data + pos, n);

		} else if (!ap.simChunk(data + pos, n)) {
			break;
		}

		pos += n;
	}

	return 0;
}
