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
 * @file FtppcControl.hpp
 * PX4 shell of the fault-tolerant prescribed-performance attitude controller.
 *
 * Thin: uORB in -> ftppc::ControlStack (the PX4-free core in core/) -> SurfaceFaultStage
 * (the fault-injection part in fault_injection/) -> vehicle_torque_setpoint / vehicle_thrust_setpoint, normalised as fw_rate_control
 * publishes them. Replaces fw_rate_control in fixed-wing flight (see README.md).
 */
#pragma once

#include <drivers/drv_hrt.h>
#include <lib/mathlib/mathlib.h>
#include <lib/parameters/param.h>
#include <lib/perf/perf_counter.h>
#include <px4_platform_common/defines.h>
#include <px4_platform_common/module.h>
#include <px4_platform_common/module_params.h>
#include <px4_platform_common/posix.h>
#include <px4_platform_common/px4_work_queue/ScheduledWorkItem.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionCallback.hpp>
#include <uORB/SubscriptionInterval.hpp>
#include <uORB/topics/airspeed_validated.h>
#include <uORB/topics/ftppc_status.h>
#include <uORB/topics/manual_control_setpoint.h>
#include <uORB/topics/parameter_update.h>
#include <uORB/topics/vehicle_air_data.h>
#include <uORB/topics/vehicle_angular_velocity.h>
#include <uORB/topics/vehicle_attitude.h>
#include <uORB/topics/vehicle_attitude_setpoint.h>
#include <uORB/topics/vehicle_command.h>
#include <uORB/topics/vehicle_command_ack.h>
#include <uORB/topics/vehicle_control_mode.h>
#include <uORB/topics/vehicle_local_position.h>
#include <uORB/topics/vehicle_status.h>
#include <uORB/topics/vehicle_thrust_setpoint.h>
#include <uORB/topics/vehicle_torque_setpoint.h>
#include <uORB/topics/wind.h>

#include "core/control_stack.hpp"
#include "core/param_table.hpp"
#include "core/stack_params.hpp"
#if FTPPC_BASELINES  // the research build: control-surface fault injection (FTC_FLT_*)
#include "fault_injection/fault_params.hpp"
#include "fault_injection/surface_fault_stage.hpp"

#if defined(CONFIG_MODULES_FAILURE_INJECTION_MANAGER)
#include <lib/failure_injection/FailureInjection.hpp>
#endif
#endif
#include "ftppc_shell_mapping.hpp"

using namespace time_literals;

class FtppcControl final : public ModuleBase, public ModuleParams, public px4::ScheduledWorkItem
{
public:
	static Descriptor desc;

	FtppcControl();
	~FtppcControl() override;

	/** @see ModuleBase */
	static int task_spawn(int argc, char *argv[]);
	/** @see ModuleBase */
	static int custom_command(int argc, char *argv[]);
	/** @see ModuleBase */
	static int print_usage(const char *reason = nullptr);
	/** @see ModuleBase::print_status() */
	int print_status() override;

	bool init();

private:
	void Run() override;

	void updateStackParams();
	float readParam(param_t handle, const ftppc::ParamInfo &info) const;
	bool buildMeasurement(ftppc::Measurement &m);
	void publishOutputs(const ftppc::Vec3f &torque, float thrust, hrt_abstime timestamp_sample);
	void publishStatus(hrt_abstime timestamp_sample);
#if FTPPC_BASELINES
	void handleVehicleCommands();
	void answerCommand(const vehicle_command_s &cmd, uint8_t result);
#if defined(CONFIG_MODULES_FAILURE_INJECTION_MANAGER)
	void applyInjectedFailures();
	failure_injection::Config _failure_config;
#endif
#endif

	// Every core parameter by its table row (core/stack_params.cpp), and every fault size
	// (fault_injection/fault_params.cpp); the names exist in PX4 because module.yaml
	// defines them (tests/test_px4_params.py checks the match).
	static constexpr size_t kMaxCoreParams = 160;
	param_t _core_param_handles[kMaxCoreParams] {};
	size_t _core_param_count{0};
#if FTPPC_BASELINES
	static constexpr size_t kMaxFaultParams = 8;
	param_t _fault_param_handles[kMaxFaultParams] {};
	size_t _fault_param_count{0};
	param_t _sys_failure_en_handle{PARAM_INVALID};
#endif

	uORB::SubscriptionCallbackWorkItem _vehicle_angular_velocity_sub{this, ORB_ID(vehicle_angular_velocity)};

	uORB::SubscriptionInterval _parameter_update_sub{ORB_ID(parameter_update), 1_s};

	uORB::Subscription _airspeed_validated_sub{ORB_ID(airspeed_validated)};
	uORB::Subscription _manual_control_setpoint_sub{ORB_ID(manual_control_setpoint)};
	uORB::Subscription _vehicle_air_data_sub{ORB_ID(vehicle_air_data)};
	uORB::Subscription _vehicle_attitude_sub{ORB_ID(vehicle_attitude)};
	uORB::Subscription _vehicle_attitude_setpoint_sub{ORB_ID(vehicle_attitude_setpoint)};
	uORB::Subscription _vehicle_command_sub{ORB_ID(vehicle_command)};
	uORB::Subscription _vehicle_control_mode_sub{ORB_ID(vehicle_control_mode)};
	uORB::Subscription _vehicle_local_position_sub{ORB_ID(vehicle_local_position)};
	uORB::Subscription _vehicle_status_sub{ORB_ID(vehicle_status)};
	uORB::Subscription _wind_sub{ORB_ID(wind)};

	uORB::Publication<vehicle_torque_setpoint_s> _vehicle_torque_setpoint_pub{ORB_ID(vehicle_torque_setpoint)};
	uORB::Publication<vehicle_thrust_setpoint_s> _vehicle_thrust_setpoint_pub{ORB_ID(vehicle_thrust_setpoint)};
	uORB::Publication<vehicle_command_ack_s> _vehicle_command_ack_pub{ORB_ID(vehicle_command_ack)};
	uORB::Publication<ftppc_status_s> _ftppc_status_pub{ORB_ID(ftppc_status)};

	airspeed_validated_s _airspeed_validated{};
	manual_control_setpoint_s _manual_control_setpoint{};
	vehicle_air_data_s _vehicle_air_data{};
	vehicle_angular_velocity_s _vehicle_angular_velocity{};
	vehicle_attitude_s _vehicle_attitude{};
	vehicle_attitude_setpoint_s _vehicle_attitude_setpoint{};
	vehicle_control_mode_s _vehicle_control_mode{};
	vehicle_local_position_s _vehicle_local_position{};
	vehicle_status_s _vehicle_status{};
	wind_s _wind{};

	ftppc::ControlStack _stack;
#if FTPPC_BASELINES
	ftppc::SurfaceFaultStage _fault_stage;
	ftppc::FaultParams _fault_params{};
#endif
	ftppc::Setpoint _setpoint {};
	ftppc::StackOutput _output{};
	ftppc::Vec3f _surfaces_applied_rad{};
	ftppc::Vec3f _axis_signs{1.f, 1.f, 1.f};

	bool _airspeed_consistent{false};
	bool _engaged{false};
	bool _param_table_ok{true};
	uint32_t _engage_count{0};
	hrt_abstime _last_run{0};

	perf_counter_t _loop_perf;
	perf_counter_t _update_perf;

	DEFINE_PARAMETERS(
		(ParamFloat<px4::params::FTC_ENG_VMIN>) _param_ftc_eng_vmin,
		(ParamFloat<px4::params::FTC_ENG_VERR>) _param_ftc_eng_verr,
		(ParamFloat<px4::params::FTC_SP_MU_MAX>) _param_ftc_sp_mu_max,
		(ParamFloat<px4::params::FTC_SP_AL_MIN>) _param_ftc_sp_al_min,
		(ParamFloat<px4::params::FTC_SP_AL_MAX>) _param_ftc_sp_al_max
	)
};
