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

#include "closed_loop_run.hpp"

#include <cmath>
#include <cstdio>

#include "control_stack.hpp"
#include "surface_fault_stage.hpp"

namespace ftppc
{
namespace test
{

RunResult run(const RunOptions &o)
{
	StackParams p;
	p.controller = static_cast<int32_t>(o.controller);
	p.pid.feedforward = o.feedforward ? 1 : 0;
	p.pid.nn_nodes = o.nn_nodes;
	p.pid.nn_width = o.nn_width;
	p.pid.lpf_cutoff_hz = o.lpf_hz;

	if (o.ref_omega_radps > 0.f) { p.ref_omega_radps = o.ref_omega_radps; }

	p.pid.k6 = o.k6;
	p.pid.observer = o.observer ? 1 : 0;
	p.pid.k4 = o.k4;
	p.pid.nn_sdot_scale = o.nn_sdot_scale;
	p.pid.nn_rate_scale_radps = o.nn_rate_scale_radps;
	p.pid.recovery_rate_per_s = o.recovery_rate_per_s;
	FaultParams fault;
	fault.effectiveness = Vec3f{1.f, 1.f, 1.f} * o.fault_effectiveness;
	fault.bias_deg = Vec3f{1.f, 1.f, 1.f} * o.fault_bias_deg;
	ControlStack stack;
	stack.setParams(p);
	stack.reset();
	SurfaceFaultStage faults;

	ReducedPlant plant;
	plant.turn = o.turn_bank_deg != 0.f;
	plant.path_forces = o.path_forces;
	plant.trimThrust(kAlphaTrimRad);
	uint32_t seed = 2463534242u;
	double chi_sq = 0., gamma_sq = 0.;
	const Vec3f x1d{0.f, kAlphaTrimRad, 0.f};
	plant.x1 = x1d + Vec3f{0.57f, -1.43f, 0.57f} * kDegToRad;  // paper's initial errors
	plant.x2 = Vec3f{};
	Setpoint sp{x1d.x, x1d.y, x1d.z, kAirspeed};
	const float fault_time[3] = {15.f, plant.turn ? 25.f : 30.f, plant.turn ? 35.f : 45.f};
	bool fault_on[3] = {false, false, false};
	bool kicked = false;

	RunResult r;
	const float dt = static_cast<float>(kPlantDt) * static_cast<float>(o.plant_steps_per_control);
	const int steps = static_cast<int>(o.duration_s / dt + 0.5f);

	for (int k = 0; k < steps; k++) {
		const float t = static_cast<float>(k) * dt;

		if (o.faults) {
			for (int i = 0; i < 3; i++) {
				if (!fault_on[i] && t >= fault_time[i]) {
					faults.setFromParams(i, SurfaceFault::Wrong, fault);
					fault_on[i] = true;
				}
			}
		}

		if (o.rate_kick_time_s >= 0.f && !kicked && t >= o.rate_kick_time_s) {
			plant.x2 += o.rate_kick_radps;
			kicked = true;
		}

		if (o.bank_step_time_s >= 0.f && t >= o.bank_step_time_s) { sp.mu_rad = o.bank_step_deg * kDegToRad; }

		if (plant.turn) {
			const float ramp = clampf((t - 2.f) / 4.f, 0.f, 1.f);
			sp.mu_rad = o.turn_bank_deg * kDegToRad * ramp;
			sp.alpha_rad = x1d.y + 1.6f * kDegToRad * ramp;
		}

		StackOutput out;
		float chi_dot_true, gamma_dot_true;
		const Measurement m = plant.measure(o.path_estimate, o.accel_noise_mps2, seed);
		plant.truePathRates(plant.x1, plant.gamma, chi_dot_true, gamma_dot_true);
		stack.update(m, sp, dt, out);
		const ControllerStatus &st = stack.status();
		const float chi_err = st.chi_dot_radps - chi_dot_true, gamma_err = st.gamma_dot_radps - gamma_dot_true;
		chi_sq += static_cast<double>(chi_err * chi_err);
		gamma_sq += static_cast<double>(gamma_err * gamma_err);
		r.chi_dot_err_max = std::fmax(r.chi_dot_err_max, std::fabs(chi_err));
		r.gamma_dot_err_max = std::fmax(r.gamma_dot_err_max, std::fabs(gamma_err));

		for (int i = 0; i < 3; i++) {
			const float err = st.error_rad(i);
			const float bound = err >= 0.f ? st.bound_upper_rad(i) : -st.bound_lower_rad(i);
			const float ratio = std::fabs(err) / bound;
			r.max_ratio[i] = std::fmax(r.max_ratio[i], ratio);
			const float after_s = o.bank_step_time_s >= 0.f ? o.bank_step_time_s : fault_time[0];

			if ((o.faults || o.bank_step_time_s >= 0.f) && t >= after_s) {
				r.max_ratio_after[i] = std::fmax(r.max_ratio_after[i], ratio);
			}

			if (st.bound_reached[i]) { r.clamp_steps[i]++; }

			if (ratio > 1.f && r.first_exit_s[i] < 0.f) {
				r.first_exit_s[i] = t;
				r.exit_lower[i] = err < 0.f;
			}

			r.max_abs_u_rad = std::fmax(r.max_abs_u_rad, std::fabs(out.surfaces_rad(i)));
		}

		if (!out.surfaces_rad.isFinite() || !plant.x1.isFinite() || !plant.x2.isFinite()) {
			r.finite = false;
			break;
		}

		r.t.push_back(t);
		r.e.push_back(st.e);
		r.learned.push_back(st.nn_out + st.d_hat);
		r.error.push_back(st.error_rad);
		Vec3f applied;
		faults.apply(out.surfaces_rad, stack.surfaceLimitRad(), applied);

		for (int j = 0; j < o.plant_steps_per_control; j++) { plant.step(applied, static_cast<float>(kPlantDt)); }
	}

	const double n = std::fmax(1., static_cast<double>(r.t.size()));
	r.chi_dot_err_rms = static_cast<float>(std::sqrt(chi_sq / n));
	r.gamma_dot_err_rms = static_cast<float>(std::sqrt(gamma_sq / n));
	r.gamma_end_deg = plant.gamma / kDegToRad;
	return r;
}

void print(const char *label, const RunResult &r)
{
	std::printf("[closed loop] %-34s max |err|/bound mu %.3f alpha %.3f beta %.3f  (clamped steps %d %d %d)\n",
		    label, static_cast<double>(r.max_ratio[0]), static_cast<double>(r.max_ratio[1]),
		    static_cast<double>(r.max_ratio[2]), r.clamp_steps[0], r.clamp_steps[1], r.clamp_steps[2]);
	const char *axis[3] = {"mu", "alpha", "beta"};

	for (int i = 0; i < 3; i++) {
		if (r.first_exit_s[i] >= 0.f) {
			std::printf("[closed loop] %-34s   %s leaves its %s bound first at %.2f s\n", label, axis[i],
				    r.exit_lower[i] ? "lower" : "upper", static_cast<double>(r.first_exit_s[i]));
		}
	}
}

float worst(const RunResult &r) { return std::fmax(r.max_ratio_after[0], std::fmax(r.max_ratio_after[1], r.max_ratio_after[2])); }

}  // namespace test
}  // namespace ftppc
