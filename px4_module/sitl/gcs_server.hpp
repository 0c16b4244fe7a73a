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

// GCS/API side of ftppc_sitl (UDP, as PX4 SITL): HEARTBEAT as a fixed-wing PX4 (ground
// stations then use PX4's bytewise encoding of integer parameters, which this link speaks),
// the parameter protocol over ParamTable (a list streamed a few values per loop iteration), COMMAND_LONG -> COMMAND_ACK with
// MAV_CMD_INJECT_FAILURE for the control surfaces, AUTOPILOT_VERSION on request, and
// ATTITUDE telemetry.
#pragma once

#include <cstdint>

#include "control_stack.hpp"
#include "fault_params.hpp"
#include "links.hpp"
#include "sitl_mavlink.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"
#include "surface_fault_stage.hpp"

namespace ftppc_sitl
{

// PARAM_VALUEs of a requested parameter list sent per loop iteration, so that streaming a list
// never holds up a lockstep step for long; the rest follow in later iterations.
constexpr size_t kParamValuesPerPoll = 8;

class GcsServer
{
public:
	GcsServer(UdpLink &link, ParamTable &params, ftppc::StackParams &working_params, ftppc::ControlStack &stack,
		  ftppc::SurfaceFaultStage &faults);

	void onMessage(const mavlink_message_t &msg);
	// Sends up to `max` values of a requested parameter list; true while some remain.
	bool streamParams(size_t max);
	bool streaming() const { return _list_remaining > 0; }
	// Signs every message this link sends from now on (the channel state lives in the
	// translation unit that packs: the generated helpers are static inline).
	void signOutgoing(mavlink_signing_t *signing, mavlink_signing_streams_t *streams);
	void sendHeartbeat();
	void sendAttitude(const mavlink_hil_state_quaternion_t &state, uint32_t time_boot_ms);

	// Pure: the COMMAND_ACK result of MAV_CMD_INJECT_FAILURE (params 1..3) given
	// SYS_FAILURE_EN; applies the fault, with the FTC_FLT_* sizes, to `faults` when the
	// result is ACCEPTED.
	static uint8_t injectFailure(float unit, float type, float instance, bool enabled,
				     const ftppc::FaultParams &sizes, ftppc::SurfaceFaultStage &faults);

private:
	bool addressedToUs(uint8_t target_system, uint8_t target_component) const;
	void sendParamValue(size_t index);
	void onParamRequestRead(const mavlink_message_t &msg);
	void onParamSet(const mavlink_message_t &msg);
	void onCommandLong(const mavlink_message_t &msg);
	void sendAck(uint16_t command, uint8_t result, const mavlink_message_t &request);
	void sendAutopilotVersion();
	void send(const mavlink_message_t &msg) { _link.send(msg); }

	UdpLink &_link;
	ParamTable &_params;
	ftppc::StackParams &_working;
	ftppc::ControlStack &_stack;
	ftppc::SurfaceFaultStage &_faults;
	// PARAM_REQUEST_LIST: the next index to send and how many are still owed. A request while
	// a list is under way owes the whole table again from where the stream is, so a flood of
	// requests costs no more than one list.
	size_t _list_next{0};
	size_t _list_remaining{0};
};

}  // namespace ftppc_sitl
