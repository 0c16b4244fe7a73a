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

#include "gcs_server.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace ftppc_sitl
{

namespace
{

constexpr uint64_t kCapabilities = MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT | MAV_PROTOCOL_CAPABILITY_MAVLINK2 |
				   MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE;
// flight_sw_version: major.minor.patch.type (FIRMWARE_VERSION_TYPE_DEV).
constexpr uint32_t kFlightSwVersion = (0u << 24) | (1u << 16) | (0u << 8) | FIRMWARE_VERSION_TYPE_DEV;

// Int32 parameters travel bytewise in the float field (PX4's encoding; MAVSDK decodes
// bytewise for every autopilot but ArduPilot, MAVProxy for MAV_AUTOPILOT_PX4, and
// AUTOPILOT_VERSION says so).
float encodeWire(float value, bool is_int)
{
	if (!is_int) {
		return value;
	}

	const int32_t i = static_cast<int32_t>(std::lround(value));
	float wire;
	std::memcpy(&wire, &i, sizeof(wire));
	return wire;
}

// A PARAM_SET says how its value is encoded: an integer type is bytewise (PX4, MAVSDK,
// MAVProxy once it knows the type); MAV_PARAM_TYPE_REAL32 for an integer parameter is the
// C-cast encoding (MAVProxy before it has the parameter's type), the value as a float.
float decodeWire(float wire, bool is_int, uint8_t wire_type)
{
	if (!is_int || wire_type == MAV_PARAM_TYPE_REAL32) {
		return wire;
	}

	int32_t i;
	std::memcpy(&i, &wire, sizeof(i));
	return static_cast<float>(i);
}


}  // namespace

GcsServer::GcsServer(UdpLink &link, ParamTable &params, ftppc::StackParams &working_params, ftppc::ControlStack &stack,
		     ftppc::SurfaceFaultStage &faults)
	: _link(link), _params(params), _working(working_params), _stack(stack), _faults(faults)
{
	// Packing state and signing per server, as in a fresh process (see SimBridge's constructor).
	*mavlink_get_channel_status(kGcsChannel) = mavlink_status_t{};
}

bool GcsServer::addressedToUs(uint8_t target_system, uint8_t target_component) const
{
	return (target_system == kSystemId || target_system == 0) &&
	       (target_component == kComponentId || target_component == MAV_COMP_ID_ALL);
}

void GcsServer::signOutgoing(mavlink_signing_t *signing, mavlink_signing_streams_t *streams)
{
	mavlink_status_t *status = mavlink_get_channel_status(kGcsChannel);
	status->signing = signing;
	status->signing_streams = streams;
}

void GcsServer::sendHeartbeat()
{
	mavlink_message_t msg;
	mavlink_msg_heartbeat_pack_chan(kSystemId, kComponentId, kGcsChannel, &msg, MAV_TYPE_FIXED_WING, MAV_AUTOPILOT_PX4,
					MAV_MODE_FLAG_SAFETY_ARMED | MAV_MODE_FLAG_HIL_ENABLED | MAV_MODE_FLAG_STABILIZE_ENABLED,
					0, MAV_STATE_ACTIVE);
	send(msg);
}

void GcsServer::sendAttitude(const mavlink_hil_state_quaternion_t &state, uint32_t time_boot_ms)
{
	const float *q = state.attitude_quaternion;
	const ftppc::Euler321 e = ftppc::eulerFromQuat(ftppc::Quatf{q[0], q[1], q[2], q[3]});
	mavlink_message_t msg;
	mavlink_msg_attitude_pack_chan(kSystemId, kComponentId, kGcsChannel, &msg, time_boot_ms, e.roll_rad, e.pitch_rad, e.yaw_rad,
				       state.rollspeed, state.pitchspeed, state.yawspeed);
	send(msg);
}

void GcsServer::onMessage(const mavlink_message_t &msg)
{
	switch (msg.msgid) {
	case MAVLINK_MSG_ID_PARAM_REQUEST_LIST: {
			mavlink_param_request_list_t req;
			mavlink_msg_param_request_list_decode(&msg, &req);

			if (addressedToUs(req.target_system, req.target_component)) {
				if (_list_remaining == 0) {
					_list_next = 0;
				}

				_list_remaining = _params.count();
			}

			break;
		}

	case MAVLINK_MSG_ID_PARAM_REQUEST_READ:
		onParamRequestRead(msg);
		break;

	case MAVLINK_MSG_ID_PARAM_SET:
		onParamSet(msg);
		break;

	case MAVLINK_MSG_ID_COMMAND_LONG:
		onCommandLong(msg);
		break;

	case MAVLINK_MSG_ID_COMMAND_INT: {
			mavlink_command_int_t cmd;
			mavlink_msg_command_int_decode(&msg, &cmd);

			if (addressedToUs(cmd.target_system, cmd.target_component)) {
				sendAck(cmd.command, MAV_RESULT_UNSUPPORTED, msg);
			}

			break;
		}

	case MAVLINK_MSG_ID_PING: {
			// A ping request (target 0) is answered to its sender (MAVSDK measures latency so).
			mavlink_ping_t ping;
			mavlink_msg_ping_decode(&msg, &ping);

			if (ping.target_system == 0 && ping.target_component == 0) {
				mavlink_message_t reply;
				mavlink_msg_ping_pack_chan(kSystemId, kComponentId, kGcsChannel, &reply, ping.time_usec, ping.seq,
							   msg.sysid, msg.compid);
				send(reply);
			}

			break;
		}

	default:  // HEARTBEAT of the GCS and anything else: nothing to answer
		break;
	}
}

bool GcsServer::streamParams(size_t max)
{
	for (size_t n = 0; n < max && _list_remaining > 0; ++n) {
		sendParamValue(_list_next);
		_list_next = (_list_next + 1) % _params.count();
		--_list_remaining;
	}

	return _list_remaining > 0;
}

void GcsServer::sendParamValue(size_t index)
{
	char id[16] = {};
	const char *name = _params.info(index).name;
	std::memcpy(id, name, strnlen(name, sizeof(id)));  // 16 chars need no terminator
	const bool is_int = _params.isInt(index);
	mavlink_message_t msg;
	mavlink_msg_param_value_pack_chan(kSystemId, kComponentId, kGcsChannel, &msg, id,
					  encodeWire(_params.get(index), is_int),
					  is_int ? MAV_PARAM_TYPE_INT32 : MAV_PARAM_TYPE_REAL32,
					  static_cast<uint16_t>(_params.count()), static_cast<uint16_t>(index));
	send(msg);
}

void GcsServer::onParamRequestRead(const mavlink_message_t &msg)
{
	mavlink_param_request_read_t req;
	mavlink_msg_param_request_read_decode(&msg, &req);

	if (!addressedToUs(req.target_system, req.target_component)) {
		return;
	}

	int index = req.param_index;

	if (index < 0) {
		char id[17] = {};
		std::memcpy(id, req.param_id, 16);
		index = _params.index(id);
	}

	if (index >= 0 && static_cast<size_t>(index) < _params.count()) {
		sendParamValue(static_cast<size_t>(index));
	}

	// Unknown names get no answer, as in PX4 (the client times out).
}

void GcsServer::onParamSet(const mavlink_message_t &msg)
{
	mavlink_param_set_t req;
	mavlink_msg_param_set_decode(&msg, &req);

	if (!addressedToUs(req.target_system, req.target_component)) {
		return;
	}

	char id[17] = {};
	std::memcpy(id, req.param_id, 16);
	const int index = _params.index(id);

	if (index < 0) {
		return;
	}

	const size_t i = static_cast<size_t>(index);
	const float value = decodeWire(req.param_value, _params.isInt(i), req.param_type);

	if (_params.set(i, value)) {
		// The stack restarts only what the change touches: an unchanged value, an FTC_FLT_*
		// size (read by the fault stage at injection) or SYS_FAILURE_EN disturb nothing.
		_stack.setParams(_working);

	} else {
		std::fprintf(stderr, "ftppc_sitl: PARAM_SET %s = %g rejected (outside %g..%g); value kept\n", id,
			     static_cast<double>(value), static_cast<double>(_params.info(i).min_value),
			     static_cast<double>(_params.info(i).max_value));
	}

	// Answer with the value now in force: the new one, or the old one if rejected.
	sendParamValue(i);
}

uint8_t GcsServer::injectFailure(float unit, float type, float instance, bool enabled, const ftppc::FaultParams &sizes,
				 ftppc::SurfaceFaultStage &faults)
{
	ftppc::FailureRequest req{};

	switch (ftppc::decodeServoFailure(unit, type, instance, enabled, req)) {
	case ftppc::FailureDecision::NotOurs:
		// This process is the whole autopilot, so it answers for the other units too, as PX4's
		// failure injector does: DENIED while disabled, otherwise not implemented here.
		return enabled ? MAV_RESULT_UNSUPPORTED : MAV_RESULT_DENIED;

	case ftppc::FailureDecision::Denied:
		return MAV_RESULT_DENIED;

	case ftppc::FailureDecision::Unsupported:
		return MAV_RESULT_UNSUPPORTED;

	case ftppc::FailureDecision::Accepted:
		break;
	}

	faults.inject(req, sizes);
	return MAV_RESULT_ACCEPTED;
}

void GcsServer::onCommandLong(const mavlink_message_t &msg)
{
	mavlink_command_long_t cmd;
	mavlink_msg_command_long_decode(&msg, &cmd);

	if (!addressedToUs(cmd.target_system, cmd.target_component)) {
		return;
	}

	switch (cmd.command) {
	case MAV_CMD_INJECT_FAILURE:
		sendAck(cmd.command,
			injectFailure(cmd.param1, cmd.param2, cmd.param3, _params.failureInjectionEnabled(), _params.faultParams(),
				      _faults),
			msg);
		break;

	case MAV_CMD_REQUEST_MESSAGE:
		if (cmd.param1 == static_cast<float>(MAVLINK_MSG_ID_AUTOPILOT_VERSION)) {
			sendAck(cmd.command, MAV_RESULT_ACCEPTED, msg);
			sendAutopilotVersion();

		} else {
			sendAck(cmd.command, MAV_RESULT_UNSUPPORTED, msg);
		}

		break;

	case MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
		sendAck(cmd.command, MAV_RESULT_ACCEPTED, msg);
		sendAutopilotVersion();
		break;

	default:
		sendAck(cmd.command, MAV_RESULT_UNSUPPORTED, msg);
		break;
	}
}

void GcsServer::sendAck(uint16_t command, uint8_t result, const mavlink_message_t &request)
{
	mavlink_message_t msg;
	mavlink_msg_command_ack_pack_chan(kSystemId, kComponentId, kGcsChannel, &msg, command, result, 0, 0, request.sysid,
					  request.compid);
	send(msg);
}

void GcsServer::sendAutopilotVersion()
{
	mavlink_autopilot_version_t v{};
	v.capabilities = kCapabilities;
	v.flight_sw_version = kFlightSwVersion;
	mavlink_message_t msg;
	mavlink_msg_autopilot_version_encode_chan(kSystemId, kComponentId, kGcsChannel, &msg, &v);
	send(msg);
}

}  // namespace ftppc_sitl
