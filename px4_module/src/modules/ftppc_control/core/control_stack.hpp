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

// ControlStack: what the shells (the PX4 module and ftppc_sitl) run each step. With
// stack_io.hpp (its inputs and outputs), controller_type.hpp (FTC_CTRL) and
// param_table.hpp (its parameters) it is the contract between the core and the shells.
#pragma once

#include <cstdint>

#include "airframe_model.hpp"
#include "airspeed_hold.hpp"
#include "build_options.hpp"
#include "controller_type.hpp"
#include "pidftppc_controller.hpp"
#include "prescribed_performance.hpp"
#include "reference_shaper.hpp"
#include "stack_io.hpp"
#include "stack_params.hpp"
#include "wind_axes.hpp"
#if FTPPC_BASELINES
#include "bsc_controller.hpp"
#include "cascade_controller.hpp"
#endif

namespace ftppc
{

class ControlStack
{
public:
	ControlStack();
	// Takes effect next update. A new FTC_CTRL re-engages (reset()); a changed gain restarts
	// only the controller it belongs to (the bounds' clock runs on); an identical table
	// changes nothing.
	void setParams(const StackParams &p);
	const StackParams &params() const;
	void reset();                           // re-engage: prescribed-bound clock to zero
	// One control step. dt_s > 0. Never returns non-finite output.
	void update(const Measurement &m, const Setpoint &sp, float dt_s, StackOutput &out);
	const ControllerStatus &status() const;

	// Extras for logs and tests (not needed by the shells).
	ControllerType controller() const { return _type; }
	float surfaceLimitRad() const { return _limit_rad; }
	uint32_t controllerRestarts() const { return _restarts; }  // after a non-finite internal state

private:
	void applyParams(bool pid = true, bool bsc = true, bool cascade = true);
	// The steps of update(): sanitised state, the controllers' input, the logged status.
	FlightState flightState(const Measurement &m);
	void controlInput(const FlightState &fs, const Setpoint &sp, float dt, bool first, ControlInput &in);
	void updateStatus(const ControlInput &in, const ControlOutput &co, const Vec3f &u);
	AttitudeController &active();

	StackParams _params{};
	ControllerType _type{ControllerType::Pidftppc};
	float _limit_rad{0.436f};
	AirframeModel _model;
	PrescribedPerformance _ppf;
	ReferenceShaper _shaper;
	PidftppcController _pid{_ppf};
#if FTPPC_BASELINES
	BscController _bsc;
	CascadeController _cascade;
#endif
	AirspeedHold _speed;
	ControllerStatus _status{};
	WindAxesAttitude _wind_axes{};
	bool _engaged{false};
	float _time_s{0.f};
	uint32_t _restarts{0};
};

}  // namespace ftppc
