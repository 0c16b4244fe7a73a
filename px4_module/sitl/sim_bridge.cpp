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

#include "sim_bridge.hpp"

#include <cmath>
#include <cstdio>

#include "stack_params.hpp"

namespace ftppc_sitl
{

namespace
{

constexpr float kGravity_mps2 = 9.80665f;
constexpr float kGasConstantDryAir_JpkgK = 287.05f;
// dt of the very first step, which has no previous HIL_SENSOR: the 250 Hz the harness
// runs at. It only scales the first integration of the controller's internal states.
constexpr float kFirstStepDt_s = 0.004f;

float finiteOr(float v, float fallback) { return std::isfinite(v) ? v : fallback; }

uint8_t bits(const bool flags[3])
{
	return static_cast<uint8_t>((flags[0] ? 1 : 0) | (flags[1] ? 2 : 0) | (flags[2] ? 4 : 0));
}

void copy3(const ftppc::Vec3f &v, float out[3])
{
	out[0] = v.x;
	out[1] = v.y;
	out[2] = v.z;
}

}  // namespace

ftppc::Vec3f nedAcceleration(const ftppc::Quatf &q_body_to_ned, const ftppc::Vec3f &specific_force_body_mps2)
{
	// An accelerometer measures a - g; in NED g = (0, 0, +g), so a = R f + (0, 0, g).
	return q_body_to_ned.toDcm() * specific_force_body_mps2 + ftppc::Vec3f{0.f, 0.f, kGravity_mps2};
}

float airDensity(float abs_pressure_hpa, float temperature_degc)
{
	const float pressure_pa = abs_pressure_hpa * 100.f;
	const float temperature_k = temperature_degc + 273.15f;

	if (!(pressure_pa > 0.f) || !(temperature_k > 0.f) || !std::isfinite(pressure_pa) || !std::isfinite(temperature_k)) {
		return ftppc::kIsaSeaLevelDensityKgpm3;  // the baro data is unusable
	}

	return pressure_pa / (kGasConstantDryAir_JpkgK * temperature_k);
}

SimBridge::SimBridge(ftppc::ControlStack &stack, ftppc::SurfaceFaultStage &faults) : _stack(stack), _faults(faults)
{
	// Packing state (the sequence number) per bridge, as in a fresh process: a second bridge in
	// one process (ftppc_sitl embedded, run after run) sends the bytes the first one did.
	*mavlink_get_channel_status(kSimChannel) = mavlink_status_t{};
}

StepResult SimBridge::onMessage(const mavlink_message_t &msg, TxBuffer &tx)
{
	switch (msg.msgid) {
	case MAVLINK_MSG_ID_HIL_STATE_QUATERNION:
		mavlink_msg_hil_state_quaternion_decode(&msg, &_state);
		_have_state = true;
		return StepResult::NoStep;

	case MAVLINK_MSG_ID_WIND_COV: {
			// The simulator's wind stands in for an estimator's (PX4: the EKF's wind topic);
			// NaN means unknown and counts as calm air.
			mavlink_wind_cov_t wind;
			mavlink_msg_wind_cov_decode(&msg, &wind);
			_wind_ned_mps = {finiteOr(wind.wind_x, 0.f), finiteOr(wind.wind_y, 0.f), finiteOr(wind.wind_z, 0.f)};
			return StepResult::NoStep;
		}

	case MAVLINK_MSG_ID_FTPPC_REFERENCE: {
			mavlink_ftppc_reference_t ref;
			mavlink_msg_ftppc_reference_decode(&msg, &ref);
			_setpoint = {ref.mu_rad, ref.alpha_rad, ref.beta_rad, ref.airspeed_mps};
			_have_setpoint = true;
			return StepResult::NoStep;
		}

	case MAVLINK_MSG_ID_HIL_SENSOR: {
			mavlink_hil_sensor_t sensor;
			mavlink_msg_hil_sensor_decode(&msg, &sensor);
			// Only the primary IMU (id 0) clocks the loop; a simulator may add redundant ones.
			return sensor.id == 0 ? step(sensor, tx) : StepResult::NoStep;
		}

	default:  // HIL_GPS (position is not used by the attitude controller), anything else
		return StepResult::NoStep;
	}
}

ftppc::Setpoint SimBridge::holdSetpoint(const ftppc::Measurement &m) const
{
	// No FTPPC_REFERENCE yet (e.g. a simulator that does not speak the dialect): wings
	// level, no sideslip, and the angle of attack and airspeed the aircraft has now.
	ftppc::WindAxesAttitude wa;
	const bool valid = ftppc::windAxesFromState(m.q_body_to_ned, m.vel_ned_mps, m.wind_ned_mps, wa, false);
	return {0.f, valid ? wa.alpha_rad : 0.f, 0.f, m.airspeed_mps};
}

StepResult SimBridge::step(const mavlink_hil_sensor_t &sensor, TxBuffer &tx)
{
	if (!_have_state) {
		std::snprintf(_error, sizeof(_error),
			      "HIL_SENSOR (time_usec %llu) before any HIL_STATE_QUATERNION: the simulator must send the state first",
			      static_cast<unsigned long long>(sensor.time_usec));
		return StepResult::ProtocolError;
	}

	float dt_s = kFirstStepDt_s;

	if (_steps == 0) {
		_stack.reset();  // the prescribed bounds' clock starts at the first HIL_SENSOR

	} else if (sensor.time_usec <= _last_sensor_usec) {
		std::snprintf(_error, sizeof(_error), "HIL_SENSOR time_usec did not increase (%llu after %llu): lockstep broken",
			      static_cast<unsigned long long>(sensor.time_usec),
			      static_cast<unsigned long long>(_last_sensor_usec));
		return StepResult::ProtocolError;

	} else {
		dt_s = static_cast<float>(sensor.time_usec - _last_sensor_usec) * 1e-6f;
	}

	_last_sensor_usec = sensor.time_usec;

	ftppc::Measurement m;
	const float *q = _state.attitude_quaternion;
	m.q_body_to_ned = ftppc::Quatf{q[0], q[1], q[2], q[3]}.normalized();
	m.rates_body_radps = {_state.rollspeed, _state.pitchspeed, _state.yawspeed};
	m.vel_ned_mps = ftppc::Vec3f{static_cast<float>(_state.vx), static_cast<float>(_state.vy),
				     static_cast<float>(_state.vz)} * 0.01f;  // cm/s
	m.accel_ned_mps2 = nedAcceleration(m.q_body_to_ned, {sensor.xacc, sensor.yacc, sensor.zacc});
	m.wind_ned_mps = _wind_ned_mps;
	m.airspeed_mps = static_cast<float>(_state.true_airspeed) * 0.01f;  // cm/s
	m.air_density_kgpm3 = airDensity(sensor.abs_pressure, sensor.temperature);

	const ftppc::Setpoint sp = _have_setpoint ? _setpoint : holdSetpoint(m);
	ftppc::StackOutput out;
	_stack.update(m, sp, dt_s, out);

	const float limit_rad = _stack.surfaceLimitRad();
	ftppc::Vec3f applied_rad;
	_faults.apply(out.surfaces_rad, limit_rad, applied_rad);
	++_steps;

	const ftppc::ControllerStatus &st = _stack.status();
	mavlink_ftppc_status_t status{};
	status.time_usec = sensor.time_usec;
	status.bound_time_s = st.time_s;
	copy3(st.x1_rad, status.x1_rad);
	copy3(st.x1d_rad, status.x1d_rad);
	copy3(st.error_rad, status.error_rad);
	copy3(st.bound_lower_rad, status.bound_lower_rad);
	copy3(st.bound_upper_rad, status.bound_upper_rad);
	copy3(st.s, status.s);
	copy3(st.e, status.e);
	copy3(st.d_hat, status.d_hat);
	copy3(st.nn_out, status.nn_out);
	status.w_norm = st.w_norm;
	copy3(out.surfaces_rad, status.u_cmd_rad);
	copy3(applied_rad, status.u_applied_rad);
	status.throttle = out.throttle;
	status.controller = static_cast<uint8_t>(_stack.controller());
	status.bound_reached = bits(st.bound_reached);
	status.saturated = bits(out.saturated);

	for (int i = 0; i < 3; ++i) {
		if (_faults.state(i).type != ftppc::SurfaceFault::Ok) {
			status.faulted = static_cast<uint8_t>(status.faulted | (1u << i));
		}
	}

	mavlink_message_t msg;
	mavlink_msg_ftppc_status_encode_chan(kSystemId, kComponentId, kSimChannel, &msg, &status);
	tx.append(msg);

	float controls[16] = {};
	controls[kAileronChannel] = applied_rad.x / limit_rad;
	controls[kElevatorChannel] = applied_rad.y / limit_rad;
	controls[kRudderChannel] = applied_rad.z / limit_rad;
	controls[kThrottleChannel] = out.throttle;
	mavlink_msg_hil_actuator_controls_pack_chan(kSystemId, kComponentId, kSimChannel, &msg, sensor.time_usec, controls,
			MAV_MODE_FLAG_SAFETY_ARMED | MAV_MODE_FLAG_HIL_ENABLED,
			HIL_ACTUATOR_CONTROLS_FLAGS_LOCKSTEP);
	tx.append(msg);
	return StepResult::Stepped;
}

}  // namespace ftppc_sitl
