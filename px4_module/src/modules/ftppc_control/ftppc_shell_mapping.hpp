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

// What the PX4 shell does to PX4's data before and after the core, kept PX4-free so that
// it is unit-tested on the host (ftppc_shell_mapping_test.cpp) and compiled unchanged
// inside a PX4 tree. No control law here: the law is the core's ControlStack.
#pragma once

#include <cstdint>

#include "core/math3.hpp"
#include "core/stack_io.hpp"
#include "core/stack_params.hpp"

namespace ftppc_shell
{

using ftppc::Quatf;
using ftppc::Vec3f;

using ftppc::Euler321;
using ftppc::eulerFromQuat;  // core/math3.hpp: shared with ftppc_sitl

// Limits the shell puts on the reference it derives from PX4's attitude set-point.
struct ReferenceLimits {
	float mu_max_rad;
	float alpha_min_rad;
	float alpha_max_rad;
};

// PX4's vehicle_attitude_setpoint carries a body attitude q_d (and thrust); the core
// tracks wind-axes angles (mu, alpha, beta). The mapping:
//   1. yaw of q_d is replaced by the vehicle's current yaw: PX4's fixed-wing position
//      controllers do not command yaw in flight (fw_att_control coordinates turns
//      instead), and a yaw change of the body at a fixed air velocity is sideslip;
//   2. (mu_d, alpha_d) are the wind-axes bank and angle of attack the vehicle would have
//      at that body attitude with its current air velocity (ground velocity - wind),
//      computed with the core's own windAxesFromState; level with beta = 0 this is
//      mu_d = roll_d and alpha_d = pitch_d - gamma, in a turn it is exact;
//   3. beta_d = 0: coordinated flight, what fw_att_control's yaw loop does;
//   4. mu_d and alpha_d are clamped to the limits (stall, bank).
// Returns false (out untouched) when the air velocity is too small for the angles.
bool referenceFromAttitudeSetpoint(const Quatf &q_setpoint, const Quatf &q_now, const Vec3f &vel_ned_mps,
				   const Vec3f &wind_ned_mps, const ReferenceLimits &limits, float airspeed_sp_mps,
				   ftppc::Setpoint &out);

// PX4's torque set-point convention (vehicle_torque_setpoint, as fw_rate_control publishes
// it): +x rolls right, +y pitches up, +z yaws right, each in [-1, 1]. A surface moves its
// own axis in the direction of the sign of its primary derivative (Cl_da, Cm_de, Cn_dr).
// The core has already inverted the full 3x3 surface model, so the allocation downstream
// must be diagonal (one surface per axis: see px4_module/airframes/).
Vec3f primaryAxisSigns(const ftppc::AirframeParams &airframe);
Vec3f torqueFromSurfaces(const Vec3f &surfaces_rad, float limit_rad, const Vec3f &signs);

// When the core flies the aircraft.
struct EngageInputs {
	bool fixed_wing;            // vehicle_status.vehicle_type == FIXED_WING, not in transition
	bool armed;                 // vehicle_control_mode.flag_armed
	bool attitude_enabled;      // flag_control_attitude_enabled (stabilized, position, auto)
	bool setpoint_fresh;        // vehicle_attitude_setpoint younger than the timeout
	bool state_valid;           // attitude, rates, velocity fresh and the angles defined
	bool airspeed_consistent;   // airspeedConsistent() below
	float airspeed_mps;
	float engage_airspeed_mps;  // FTC_ENG_VMIN
};
bool shouldEngage(const EngageInputs &in);

// The core's angles come from ground velocity - wind estimate. While an estimator is still
// converging (in-air start, wind estimate not yet learnt) that air velocity can be far from
// what the airspeed sensor reads, and the angles are then wrong: the core must not engage on
// them. True when |v_ground - wind| is within tolerance of the sensor, or there is no sensor.
bool airspeedConsistent(float air_relative_speed_mps, float sensor_airspeed_mps, bool sensor_valid,
			float tolerance_mps);

}  // namespace ftppc_shell
