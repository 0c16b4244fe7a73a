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

// One closed-loop flight on the reduced plant: the ControlStack driven through
// Measurements exactly as a shell drives it, the SurfaceFaultStage between the stack and
// the plant, RK4 at 1 kHz, control at 250 Hz (or 1 kHz). From the paper's initial errors
// at trim, optionally through the paper's three faults, a rate kick, a bank step or a turn.
// Shared by the core's ClosedLoop tests and the OpenChoices experiments.
#pragma once

#include <vector>

#include "controller_type.hpp"
#include "reduced_plant.hpp"
#include "stack_params.hpp"

namespace ftppc
{
namespace test
{

struct RunOptions {
	ControllerType controller{ControllerType::Pidftppc};
	bool feedforward{false};
	bool faults{false};
	float duration_s{60.f};
	float rate_kick_time_s{-1.f};   // add kick to x2 at this time (decay test)
	Vec3f rate_kick_radps;
	int plant_steps_per_control{4};  // 4: control at 250 Hz, 1: at 1 kHz
	int nn_nodes{25};
	float nn_width{1.f};
	float lpf_hz{10.f};
	float k6{10.f};
	bool observer{true};            // false: D^ = 0 in the law (FTC_DOB_EN = 0)
	float fault_effectiveness{0.5f};
	float fault_bias_deg{2.f};
	float bank_step_time_s{-1.f};   // command mu = bank_step_deg from this time on
	float bank_step_deg{0.f};
	float ref_omega_radps{-1.f};    // > 0: override FTC_REF_OMEGA
	float k4{1.5f};
	float nn_sdot_scale{20.f};
	float nn_rate_scale_radps{0.5f};
	float recovery_rate_per_s{StackParams{}.pid.recovery_rate_per_s};
	float turn_bank_deg{0.f};       // != 0: ramp into a level turn at this bank over 2-6 s
	// (alpha + 1.6 deg), faults at 15/25/35 s
	bool path_forces{false};        // chi', gamma' of the plant from eq. 12 (ReducedPlant::path_forces)
	PathEstimate path_estimate{PathEstimate::Measured};
	float accel_noise_mps2{0.f};    // MeasuredNoisy: uniform +- this on each NED axis
};

struct RunResult {
	float max_ratio[3] {0.f, 0.f, 0.f};        // max |error| / bound on its side
	float max_ratio_after[3] {0.f, 0.f, 0.f};  // same, from the first fault (or the bank step) on
	int clamp_steps[3] {0, 0, 0};
	float first_exit_s[3] {-1.f, -1.f, -1.f};  // first time |error| > bound, -1 if never
	bool exit_lower[3] {false, false, false};   // that first exit was through the lower bound
	bool finite{true};
	float max_abs_u_rad{0.f};
	float chi_dot_err_rms{0.f}, gamma_dot_err_rms{0.f};  // the stack's d1, d2 against the plant's
	float chi_dot_err_max{0.f}, gamma_dot_err_max{0.f};
	float gamma_end_deg{0.f};
	std::vector<float> t;                      // per control step (decay test)
	std::vector<Vec3f> e;
	std::vector<Vec3f> learned;                // W^T phi + D^
	std::vector<Vec3f> error;                  // x1 - x1d (settling test)
};

RunResult run(const RunOptions &o);
void print(const char *label, const RunResult &r);
// The worst |error| / bound of any axis after the event (first fault or bank step).
float worst(const RunResult &r);

}  // namespace test
}  // namespace ftppc
