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

/**
 * @file FtppcControl.cpp
 * PX4 shell of the fault-tolerant prescribed-performance attitude controller.
 */
#include "FtppcControl.hpp"

#include <cmath>
#include <cstring>

#include "core/wind_axes.hpp"

using ftppc::Vec3f;

namespace
{
// Inputs older than this are not used (fw_rate_control uses 1 s for airspeed too).
constexpr hrt_abstime kInputTimeoutUs = 1_s;
// fw_rate_control's dt guard.
constexpr float kDtMinS = 0.002f;
constexpr float kDtMaxS = 0.04f;

bool fresh(hrt_abstime stamp, hrt_abstime now)
{
	return stamp != 0 && now >= stamp && (now - stamp) < kInputTimeoutUs;
}
}  // namespace

ModuleBase::Descriptor FtppcControl::desc{task_spawn, custom_command, print_usage};

FtppcControl::FtppcControl() :
	ModuleParams(nullptr),
	ScheduledWorkItem(MODULE_NAME, px4::wq_configurations::nav_and_controllers),
	_loop_perf(perf_alloc(PC_ELAPSED, MODULE_NAME": cycle")),
	_update_perf(perf_alloc(PC_ELAPSED, MODULE_NAME": core update"))
{
	_core_param_count = ftppc::paramCount();

	if (_core_param_count > kMaxCoreParams) {
		PX4_ERR("core has %u parameters, shell holds %u", static_cast<unsigned>(_core_param_count),
			static_cast<unsigned>(kMaxCoreParams));
		_core_param_count = kMaxCoreParams;
		_param_table_ok = false;
	}

	for (size_t i = 0; i < _core_param_count; i++) {
		_core_param_handles[i] = param_find(ftppc::paramInfo(i).name);

		if (_core_param_handles[i] == PARAM_INVALID) {
			PX4_ERR("parameter %s missing from module.yaml", ftppc::paramInfo(i).name);
			_param_table_ok = false;
		}
	}

#if FTPPC_BASELINES
	_fault_param_count = ftppc::faultParamCount();

	if (_fault_param_count > kMaxFaultParams) {
		PX4_ERR("fault injection has %u parameters, shell holds %u", static_cast<unsigned>(_fault_param_count),
			static_cast<unsigned>(kMaxFaultParams));
		_fault_param_count = kMaxFaultParams;
		_param_table_ok = false;
	}

	for (size_t i = 0; i < _fault_param_count; i++) {
		_fault_param_handles[i] = param_find(ftppc::faultParamInfo(i).name);

		if (_fault_param_handles[i] == PARAM_INVALID) {
			PX4_ERR("parameter %s missing from module.yaml", ftppc::faultParamInfo(i).name);
			_param_table_ok = false;
		}
	}

	_sys_failure_en_handle = param_find("SYS_FAILURE_EN");
#endif

	updateStackParams();
	_ftppc_status_pub.advertise();
}

FtppcControl::~FtppcControl()
{
	perf_free(_loop_perf);
	perf_free(_update_perf);
}

bool FtppcControl::init()
{
	if (!_param_table_ok) {
		return false;
	}

	if (!_vehicle_angular_velocity_sub.registerCallback()) {
		PX4_ERR("callback registration failed");
		return false;
	}

	return true;
}

float FtppcControl::readParam(param_t handle, const ftppc::ParamInfo &info) const
{
	if (info.type == ftppc::ParamType::Int32) {
		int32_t v = 0;
		param_get(handle, &v);
		return static_cast<float>(v);
	}

	float value = 0.f;
	param_get(handle, &value);
	return value;
}

void FtppcControl::updateStackParams()
{
	ftppc::StackParams p = _stack.params();

	for (size_t i = 0; i < _core_param_count; i++) {
		if (_core_param_handles[i] == PARAM_INVALID) {
			continue;
		}

		const ftppc::ParamInfo &info = ftppc::paramInfo(i);
		const float value = readParam(_core_param_handles[i], info);

		if (!ftppc::setParam(p, i, value)) {
			// module.yaml carries the same min/max, so this only happens on a stale yaml.
			PX4_WARN("%s = %.4f outside [%.4f, %.4f], kept %.4f", info.name, static_cast<double>(value),
				 static_cast<double>(info.min_value), static_cast<double>(info.max_value),
				 static_cast<double>(ftppc::getParam(p, i)));
		}
	}

#if FTPPC_BASELINES

	// The fault sizes are read at injection, so a change takes effect with the next one.
	for (size_t i = 0; i < _fault_param_count; i++) {
		if (_fault_param_handles[i] == PARAM_INVALID) {
			continue;
		}

		const ftppc::ParamInfo &info = ftppc::faultParamInfo(i);
		const float value = readParam(_fault_param_handles[i], info);

		if (!ftppc::setFaultParam(_fault_params, i, value)) {
			PX4_WARN("%s = %.4f outside [%.4f, %.4f], kept %.4f", info.name, static_cast<double>(value),
				 static_cast<double>(info.min_value), static_cast<double>(info.max_value),
				 static_cast<double>(ftppc::getFaultParam(_fault_params, i)));
		}
	}

#endif

	_stack.setParams(p);
	_axis_signs = ftppc_shell::primaryAxisSigns(p.airframe);
}

#if FTPPC_BASELINES
void FtppcControl::answerCommand(const vehicle_command_s &cmd, uint8_t result)
{
	vehicle_command_ack_s ack{};
	ack.command = cmd.command;
	ack.result = result;
	ack.target_system = cmd.source_system;
	ack.target_component = cmd.source_component;
	ack.from_external = false;
	ack.timestamp = hrt_absolute_time();
	_vehicle_command_ack_pub.publish(ack);
}

void FtppcControl::handleVehicleCommands()
{
	vehicle_command_s cmd{};

	while (_vehicle_command_sub.update(&cmd)) {
		if (cmd.command != vehicle_command_s::VEHICLE_CMD_INJECT_FAILURE) {
			continue;
		}

		// Read at each command: PX4 itself reads SYS_FAILURE_EN only at boot, but MAVSDK
		// sets it right before injecting, so a live value is what a user expects.
		int32_t failure_en = 0;

		if (_sys_failure_en_handle != PARAM_INVALID) {
			param_get(_sys_failure_en_handle, &failure_en);
		}

		ftppc::FailureRequest req{};
		const ftppc::FailureDecision decision =
			ftppc::decodeServoFailure(cmd.param1, cmd.param2, cmd.param3, failure_en == 1, req);

		switch (decision) {
		case ftppc::FailureDecision::NotOurs:
			break;  // sensors and motors belong to simulator_mavlink and commander

		case ftppc::FailureDecision::Denied:
			PX4_WARN("servo failure injection refused: SYS_FAILURE_EN is 0");
			answerCommand(cmd, vehicle_command_ack_s::VEHICLE_CMD_RESULT_DENIED);
			break;

		case ftppc::FailureDecision::Unsupported:
			PX4_WARN("servo failure type %.0f instance %.0f unsupported", static_cast<double>(cmd.param2),
				 static_cast<double>(cmd.param3));
			answerCommand(cmd, vehicle_command_ack_s::VEHICLE_CMD_RESULT_UNSUPPORTED);
			break;

		case ftppc::FailureDecision::Accepted:
			_fault_stage.inject(req, _fault_params);

			for (int s = 0; s < ftppc::kSurfaceCount; s++) {
				if (req.mask & (1u << s)) {
					PX4_INFO("CMD_INJECT_FAILURE, servo %d %s", s + 1, ftppc::surfaceFaultName(req.type));
				}
			}

			answerCommand(cmd, vehicle_command_ack_s::VEHICLE_CMD_RESULT_ACCEPTED);
			break;
		}
	}
}
#endif

#if FTPPC_BASELINES && defined(CONFIG_MODULES_FAILURE_INJECTION_MANAGER)
void FtppcControl::applyInjectedFailures()
{
	for (int i = 0; i < ftppc::kSurfaceCount; i++) {
		const failure_injection::Mode mode =
			_failure_config.mode(failure_injection_s::FAILURE_UNIT_SYSTEM_SERVO, static_cast<uint8_t>(i + 1));
		ftppc::SurfaceFault type = ftppc::SurfaceFault::Ok;

		// The manager's catalogue (px4_module/patches/) admits only the four surface types.
		(void)ftppc::surfaceFaultFromFailureType(static_cast<uint8_t>(mode), type);

		if (type != _fault_stage.state(i).type) {
			_fault_stage.setFromParams(i, type, _fault_params);
			PX4_INFO("failure_injection: servo %d %s", i + 1, ftppc::surfaceFaultName(type));
		}
	}
}
#endif

bool FtppcControl::buildMeasurement(ftppc::Measurement &m)
{
	const hrt_abstime now = hrt_absolute_time();

	_vehicle_attitude_sub.update(&_vehicle_attitude);
	_vehicle_local_position_sub.update(&_vehicle_local_position);
	_airspeed_validated_sub.update(&_airspeed_validated);
	_wind_sub.update(&_wind);
	_vehicle_air_data_sub.update(&_vehicle_air_data);

	const bool attitude_ok = fresh(_vehicle_attitude.timestamp, now);
	const bool velocity_ok = fresh(_vehicle_local_position.timestamp, now) && _vehicle_local_position.v_xy_valid
				 && _vehicle_local_position.v_z_valid;

	m.q_body_to_ned = ftppc::Quatf(_vehicle_attitude.q[0], _vehicle_attitude.q[1], _vehicle_attitude.q[2],
				       _vehicle_attitude.q[3]);
	m.rates_body_radps = Vec3f(_vehicle_angular_velocity.xyz[0], _vehicle_angular_velocity.xyz[1],
				   _vehicle_angular_velocity.xyz[2]);
	m.vel_ned_mps = Vec3f(_vehicle_local_position.vx, _vehicle_local_position.vy, _vehicle_local_position.vz);
	m.accel_ned_mps2 = Vec3f(_vehicle_local_position.ax, _vehicle_local_position.ay, _vehicle_local_position.az);

	// EKF2 estimates horizontal wind only.
	const bool wind_ok = fresh(_wind.timestamp, now) && PX4_ISFINITE(_wind.windspeed_north)
			     && PX4_ISFINITE(_wind.windspeed_east);
	m.wind_ned_mps = wind_ok ? Vec3f(_wind.windspeed_north, _wind.windspeed_east, 0.f) : Vec3f();

	const float air_rel_mps = (m.vel_ned_mps - m.wind_ned_mps).norm();
	const bool tas_ok = fresh(_airspeed_validated.timestamp, now) && PX4_ISFINITE(_airspeed_validated.true_airspeed_m_s);
	m.airspeed_mps = tas_ok ? _airspeed_validated.true_airspeed_m_s : air_rel_mps;
	_airspeed_consistent = ftppc_shell::airspeedConsistent(air_rel_mps, _airspeed_validated.true_airspeed_m_s, tas_ok,
			       _param_ftc_eng_verr.get());

	const bool rho_ok = fresh(_vehicle_air_data.timestamp, now) && PX4_ISFINITE(_vehicle_air_data.rho)
			    && _vehicle_air_data.rho > 0.f;
	m.air_density_kgpm3 = rho_ok ? _vehicle_air_data.rho : ftppc::kIsaSeaLevelDensityKgpm3;

	return attitude_ok && velocity_ok && m.q_body_to_ned.norm() > 0.5f && m.rates_body_radps.isFinite()
	       && m.vel_ned_mps.isFinite() && m.accel_ned_mps2.isFinite();
}

void FtppcControl::publishOutputs(const Vec3f &torque, float thrust, hrt_abstime timestamp_sample)
{
	vehicle_torque_setpoint_s t{};
	t.timestamp_sample = timestamp_sample;
	t.xyz[0] = torque(0);
	t.xyz[1] = torque(1);
	t.xyz[2] = torque(2);
	t.timestamp = hrt_absolute_time();
	_vehicle_torque_setpoint_pub.publish(t);

	vehicle_thrust_setpoint_s th{};
	th.timestamp_sample = timestamp_sample;
	th.xyz[0] = PX4_ISFINITE(thrust) ? math::constrain(thrust, 0.f, 1.f) : 0.f;
	th.timestamp = hrt_absolute_time();
	_vehicle_thrust_setpoint_pub.publish(th);
}

void FtppcControl::publishStatus(hrt_abstime timestamp_sample)
{
	const ftppc::ControllerStatus &st = _stack.status();
	ftppc_status_s s{};
	s.timestamp_sample = timestamp_sample;
	s.controller = static_cast<uint8_t>(_stack.controller());
	s.engaged = _engaged;
	s.time_s = st.time_s;

	for (int i = 0; i < 3; i++) {
		s.x1[i] = st.x1_rad(i);
		s.x1_ref[i] = st.x1d_rad(i);
		s.error[i] = st.error_rad(i);
		s.bound_lower[i] = st.bound_lower_rad(i);
		s.bound_upper[i] = st.bound_upper_rad(i);
		s.bound_reached[i] = st.bound_reached[i];
		s.s[i] = st.s(i);
		s.e[i] = st.e(i);
		s.d_hat[i] = st.d_hat(i);
		s.nn_out[i] = st.nn_out(i);
		s.surfaces_cmd[i] = _output.surfaces_rad(i);
		s.surfaces_applied[i] = _surfaces_applied_rad(i);
		s.saturated[i] = _output.saturated[i];
#if FTPPC_BASELINES
		s.fault_type[i] = static_cast<uint8_t>(_fault_stage.state(i).type);
#endif
	}

	s.w_norm = st.w_norm;
	s.timestamp = hrt_absolute_time();
	_ftppc_status_pub.publish(s);
}

void FtppcControl::Run()
{
	if (should_exit()) {
		_vehicle_angular_velocity_sub.unregisterCallback();
		exit_and_cleanup(desc);
		return;
	}

	perf_begin(_loop_perf);

	if (_parameter_update_sub.updated()) {
		parameter_update_s pupdate;
		_parameter_update_sub.copy(&pupdate);
		updateParams();
		updateStackParams();
	}

#if FTPPC_BASELINES
#if defined(CONFIG_MODULES_FAILURE_INJECTION_MANAGER)

	// PX4's failure_injection_manager answers every MAV_CMD_INJECT_FAILURE (one ACK): this
	// module is one of its apply-sites and answers none itself.
	if (_failure_config.update()) {
		applyInjectedFailures();
	}

#else
	handleVehicleCommands();
#endif
#endif

	if (_vehicle_angular_velocity_sub.update(&_vehicle_angular_velocity)) {
		const hrt_abstime stamp = _vehicle_angular_velocity.timestamp_sample;
		float dt_s = kDtMaxS;

		if (_last_run != 0 && stamp > _last_run) {
			dt_s = math::constrain(static_cast<float>(stamp - _last_run) * 1e-6f, kDtMinS, kDtMaxS);
		}

		_last_run = stamp;

		_vehicle_status_sub.update(&_vehicle_status);
		_vehicle_control_mode_sub.update(&_vehicle_control_mode);
		_vehicle_attitude_setpoint_sub.update(&_vehicle_attitude_setpoint);

		ftppc::Measurement m{};
		const bool state_ok = buildMeasurement(m);
		const hrt_abstime now = hrt_absolute_time();

		const ftppc_shell::ReferenceLimits limits{
			math::radians(_param_ftc_sp_mu_max.get()),
			math::radians(_param_ftc_sp_al_min.get()),
			math::radians(_param_ftc_sp_al_max.get())};
		const ftppc::Quatf q_sp(_vehicle_attitude_setpoint.q_d[0], _vehicle_attitude_setpoint.q_d[1],
					_vehicle_attitude_setpoint.q_d[2], _vehicle_attitude_setpoint.q_d[3]);
		const bool reference_ok = state_ok && q_sp.norm() > 0.5f
					  && ftppc_shell::referenceFromAttitudeSetpoint(q_sp, m.q_body_to_ned, m.vel_ned_mps,
							  m.wind_ned_mps, limits, m.airspeed_mps, _setpoint);

		ftppc_shell::EngageInputs in{};
		in.fixed_wing = _vehicle_status.vehicle_type == vehicle_status_s::VEHICLE_TYPE_FIXED_WING
				&& !_vehicle_status.in_transition_mode;
		in.armed = _vehicle_control_mode.flag_armed;
		in.attitude_enabled = _vehicle_control_mode.flag_control_attitude_enabled;
		in.setpoint_fresh = fresh(_vehicle_attitude_setpoint.timestamp, now);
		in.state_valid = reference_ok;
		in.airspeed_consistent = _airspeed_consistent;
		in.airspeed_mps = m.airspeed_mps;
		in.engage_airspeed_mps = _param_ftc_eng_vmin.get();

		const bool engage = ftppc_shell::shouldEngage(in);

		if (engage && !_engaged) {
			_stack.reset();  // the prescribed bounds' clock starts at engagement
			_engage_count++;
		}

		_engaged = engage;

		if (_engaged) {
			perf_begin(_update_perf);
			_stack.update(m, _setpoint, dt_s, _output);
			perf_end(_update_perf);

			const float limit_rad = _stack.surfaceLimitRad();
#if FTPPC_BASELINES
			_fault_stage.apply(_output.surfaces_rad, limit_rad, _surfaces_applied_rad);
#else
			_surfaces_applied_rad = _output.surfaces_rad;  // already within the limits (the core's last guard)
#endif

			// Throttle stays with PX4 (TECS or the pilot), as fw_rate_control passes it on.
			publishOutputs(ftppc_shell::torqueFromSurfaces(_surfaces_applied_rad, limit_rad, _axis_signs),
				       _vehicle_attitude_setpoint.thrust_body[0], stamp);

		} else if (_vehicle_control_mode.flag_control_manual_enabled
			   && !_vehicle_control_mode.flag_control_attitude_enabled) {
			// Manual: sticks straight to the torque set-point, as fw_rate_control does with
			// unit scales; the pilot's fallback must not depend on the core.
			_manual_control_setpoint_sub.update(&_manual_control_setpoint);
			const Vec3f sticks(_manual_control_setpoint.roll, -_manual_control_setpoint.pitch,
					   _manual_control_setpoint.yaw);
			const float throttle = (_manual_control_setpoint.throttle + 1.f) * 0.5f;
			publishOutputs(sticks.isFinite() ? Vec3f(math::constrain(sticks(0), -1.f, 1.f),
					math::constrain(sticks(1), -1.f, 1.f), math::constrain(sticks(2), -1.f, 1.f)) : Vec3f(),
				       throttle, stamp);

		} else if (_vehicle_control_mode.flag_control_attitude_enabled) {
			// Attitude mode but not engageable (on the ground, too slow, stale inputs):
			// neutral surfaces, PX4's throttle (take-off runs through here).
			publishOutputs(Vec3f(), _vehicle_attitude_setpoint.thrust_body[0], stamp);
		}

		publishStatus(stamp);
	}

	perf_end(_loop_perf);
}

int FtppcControl::task_spawn(int argc, char *argv[])
{
	FtppcControl *instance = new FtppcControl();

	if (instance) {
		desc.object.store(instance);
		desc.task_id = task_id_is_work_queue;

		if (instance->init()) {
			return PX4_OK;
		}

	} else {
		PX4_ERR("alloc failed");
	}

	delete instance;
	desc.object.store(nullptr);
	desc.task_id = -1;

	return PX4_ERROR;
}

int FtppcControl::custom_command(int argc, char *argv[])
{
	return print_usage("unknown command");
}

int FtppcControl::print_status()
{
	const ftppc::ControllerStatus &st = _stack.status();
	PX4_INFO("controller: %s (FTC_CTRL %d), %s, engaged %u times", ftppc::controllerName(_stack.controller()),
		 static_cast<int>(_stack.controller()), _engaged ? "ENGAGED" : "standby",
		 static_cast<unsigned>(_engage_count));
	PX4_INFO("time since engage: %.2f s, ground velocity - wind %s the airspeed sensor",
		 static_cast<double>(st.time_s), _airspeed_consistent ? "agrees with" : "DISAGREES with");

	const char *axis[3] = {"mu   ", "alpha", "beta "};

	for (int i = 0; i < 3; i++) {
		PX4_INFO("%s x %8.3f deg ref %8.3f err %7.3f bound [%7.3f, %7.3f]%s", axis[i],
			 static_cast<double>(st.x1_rad(i) * ftppc::kRadToDeg), static_cast<double>(st.x1d_rad(i) * ftppc::kRadToDeg),
			 static_cast<double>(st.error_rad(i) * ftppc::kRadToDeg),
			 static_cast<double>(st.bound_lower_rad(i) * ftppc::kRadToDeg),
			 static_cast<double>(st.bound_upper_rad(i) * ftppc::kRadToDeg),
			 st.bound_reached[i] ? "  BOUND REACHED" : "");
	}

	const char *surface[3] = {"aileron ", "elevator", "rudder  "};

	for (int i = 0; i < 3; i++) {
#if FTPPC_BASELINES
		const ftppc::SurfaceFaultState &f = _fault_stage.state(i);
		PX4_INFO("%s cmd %7.2f deg applied %7.2f deg%s fault %s (eff %.2f bias %.2f deg)", surface[i],
			 static_cast<double>(_output.surfaces_rad(i) * ftppc::kRadToDeg),
			 static_cast<double>(_surfaces_applied_rad(i) * ftppc::kRadToDeg), _output.saturated[i] ? " SAT" : "",
			 ftppc::surfaceFaultName(f.type), static_cast<double>(f.effectiveness), static_cast<double>(f.bias_rad * ftppc::kRadToDeg));
#else
		PX4_INFO("%s cmd %7.2f deg%s", surface[i], static_cast<double>(_output.surfaces_rad(i) * ftppc::kRadToDeg),
			 _output.saturated[i] ? " SAT" : "");
#endif
	}

	perf_print_counter(_loop_perf);
	perf_print_counter(_update_perf);
	return 0;
}

int FtppcControl::print_usage(const char *reason)
{
	if (reason) {
		PX4_WARN("%s\n", reason);
	}

	PRINT_MODULE_DESCRIPTION(
		R"DESCR_STR(
### Description
Fault-tolerant prescribed-performance attitude controller (PIDFTPPC) for fixed-wing vehicles.
It tracks bank about the velocity vector, angle of attack and sideslip (mu, alpha, beta)
derived from vehicle_attitude_setpoint, keeps the tracking errors inside prescribed
bounds, and publishes vehicle_torque_setpoint and vehicle_thrust_setpoint in place of
fw_rate_control (stop fw_rate_control before starting it). The control law is the
PX4-free core in core/.

Built with the Kconfig option FTPPC_CONTROL_BASELINES (research builds, SITL), FTC_CTRL
also selects the paper's baselines (literal PIDFTPPC, backstepping, a cascade) and the
module injects control-surface faults after the controller: MAV_CMD_INJECT_FAILURE
with FAILURE_UNIT_SYSTEM_SERVO, instance 1/2/3 = aileron/elevator/rudder (0 = all),
FAILURE_TYPE_WRONG (effectiveness and bias from FTC_FLT_*), STUCK, OFF, OK, accepted
only while SYS_FAILURE_EN is 1. Without it the module flies PIDFTPPC alone.

### Examples
Replace the stock rate controller:
$ fw_rate_control stop
$ ftppc_control start
$ ftppc_control status
)DESCR_STR");

	PRINT_MODULE_USAGE_NAME("ftppc_control", "controller");
	PRINT_MODULE_USAGE_COMMAND("start");
	PRINT_MODULE_USAGE_DEFAULT_COMMANDS();

	return 0;
}

extern "C" __EXPORT int ftppc_control_main(int argc, char *argv[])
{
	return ModuleBase::main(FtppcControl::desc, argc, argv);
}
