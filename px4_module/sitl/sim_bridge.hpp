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

// Simulator side of ftppc_sitl: lockstep on HIL_SENSOR.time_usec, as PX4 SITL.
// HIL_STATE_QUATERNION, WIND_COV, HIL_GPS and FTPPC_REFERENCE are stored as they come;
// each HIL_SENSOR then runs exactly one control step with the latest of them (the
// simulator sends them before that step's HIL_SENSOR) and queues FTPPC_STATUS followed
// by HIL_ACTUATOR_CONTROLS.
#pragma once

#include <cstdint>

#include "control_stack.hpp"
#include "links.hpp"
#include "surface_fault_stage.hpp"
#include "sitl_mavlink.hpp"

namespace ftppc_sitl
{

// Pure conversions from simulator messages to the core's Measurement (unit-tested).
ftppc::Vec3f nedAcceleration(const ftppc::Quatf &q_body_to_ned, const ftppc::Vec3f &specific_force_body_mps2);
float airDensity(float abs_pressure_hpa, float temperature_degc);  // ideal gas, dry air

// HIL_ACTUATOR_CONTROLS channel map (documented in README.md):
// controls[0] aileron, [1] elevator, [2] rudder: applied deflection / surface limit, [-1, 1];
// controls[3] throttle, [0, 1]; the other channels 0.
constexpr int kAileronChannel = 0;
constexpr int kElevatorChannel = 1;
constexpr int kRudderChannel = 2;
constexpr int kThrottleChannel = 3;

enum class StepResult { NoStep, Stepped, ProtocolError };

class SimBridge
{
public:
	SimBridge(ftppc::ControlStack &stack, ftppc::SurfaceFaultStage &faults);

	// One received message; after a step tx holds the two replies.
	StepResult onMessage(const mavlink_message_t &msg, TxBuffer &tx);
	const char *lastError() const { return _error; }

	uint64_t steps() const { return _steps; }
	// Latest attitude for GCS telemetry.
	const mavlink_hil_state_quaternion_t &state() const { return _state; }
	uint64_t lastSensorTimeUsec() const { return _last_sensor_usec; }

private:
	StepResult step(const mavlink_hil_sensor_t &sensor, TxBuffer &tx);
	ftppc::Setpoint holdSetpoint(const ftppc::Measurement &m) const;

	ftppc::ControlStack &_stack;
	ftppc::SurfaceFaultStage &_faults;

	mavlink_hil_state_quaternion_t _state{};
	bool _have_state{false};
	ftppc::Vec3f _wind_ned_mps{};
	ftppc::Setpoint _setpoint{};
	bool _have_setpoint{false};

	uint64_t _last_sensor_usec{0};
	uint64_t _steps{0};
	char _error[160] {};
};

}  // namespace ftppc_sitl
