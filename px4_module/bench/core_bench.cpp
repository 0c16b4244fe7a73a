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

// Bench of ControlStack::update for one controller over a recorded-like input sequence.
//
//   ftppc_core_bench CONTROLLER STEPS [--time REPEATS] [--nodes N] [--flight normal|stress]
//
// First a 60 s flight is recorded once (test_support/reduced_plant.hpp in coordinated turns,
// 250 Hz, pidftppc flying, 3 m/s wind, estimator-grade noise from a fixed seed): identical
// in every run. "normal" (default): bank commands 0 / 20 / 0 / -20 deg every 2.5 s for the
// first 10 s, then the paper's three faults at 15/30/45 s in level flight with alpha
// trim / +1 / trim / -1 deg every 7 s; pidftppc stays inside its bounds. "stress": the bank
// steps go on every 5 s through the faults, pidftppc leaves the bank bound and its
// recovery path runs for most of the flight (the dearer step). Then a fresh stack of
// CONTROLLER runs update() over the first STEPS samples. Under callgrind, the
// difference between two STEPS values divided by their difference is the cost of one
// update (ftc_hil.bench.core does that). With --time it also prints the best of
// REPEATS wall-clock passes over the whole recording, in ns per update. --nodes sets the
// RBF network size of the benched stack (FTC_NN_NODES; the recording is unchanged).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "control_stack.hpp"
#include "reduced_plant.hpp"
#include "surface_fault_stage.hpp"

using namespace ftppc;

namespace
{

constexpr int kRecordSteps = 15000;  // 60 s at 250 Hz
constexpr float kDt = 0.004f;

Measurement g_meas[kRecordSteps];
Setpoint g_sp[kRecordSteps];

// Small deterministic noise source (xorshift), uniform in [-1, 1].
struct Noise {
	uint32_t s{2463534242u};
	float next()
	{
		s ^= s << 13;
		s ^= s >> 17;
		s ^= s << 5;
		return static_cast<float>(s) / 2147483648.f - 1.f;
	}
};

enum class Flight { Normal, Stress };

// Returns the recording's worst |error| / bound (any axis, any step), for DESIGN.md section 6.
float record(Flight flight)
{
	test::ReducedPlant plant;
	plant.turn = true;  // level coordinated turns: chi' = g tan(mu) / V, gamma held
	ControlStack stack;
	SurfaceFaultStage faults;
	const FaultParams fault;
	StackParams p;
	stack.setParams(p);
	Noise noise;
	const float alpha_trim = 5.359f * kDegToRad;
	plant.x1 = Vec3f{0.01f, alpha_trim - 0.025f, 0.01f};  // the paper's initial errors
	const Vec3f &x1 = plant.x1;
	const Vec3f &x2 = plant.x2;
	const Vec3f wind{3.f, -2.f, 0.f};
	float worst_ratio = 0.f;

	for (int k = 0; k < kRecordSteps; k++) {
		const float t = static_cast<float>(k) * kDt;
		// Bank commands 0, 20, 0, -20 deg changing every 5 s; alpha trim, +1, trim, -1 deg every 7 s.
		const float bank_deg[4] = {0.f, 20.f, 0.f, -20.f};
		const float dalpha_deg[4] = {0.f, 1.f, 0.f, -1.f};
		const float mu_cmd = flight == Flight::Stress ? bank_deg[static_cast<int>(t / 5.f) % 4] * kDegToRad
				     : (t < 10.f ? bank_deg[static_cast<int>(t / 2.5f) % 4] * kDegToRad : 0.f);
		const float alpha_cmd = alpha_trim + dalpha_deg[static_cast<int>(t / 7.f) % 4] * kDegToRad;
		g_sp[k] = Setpoint{mu_cmd, alpha_cmd, 0.f, 25.f};

		for (int i = 0; i < 3; i++) {
			if (std::fabs(t - 15.f * static_cast<float>(i + 1)) < 0.5f * kDt) {
				faults.setFromParams(i, SurfaceFault::Wrong, fault);
			}
		}

		Measurement &m = g_meas[k];
		stateFromWindAxes(plant.chi, 0.f, x1.x, x1.y, x1.z, 25.f, wind, m.q_body_to_ned, m.vel_ned_mps);
		// Estimator-grade noise: attitude about 0.03 deg, gyro 0.002 rad/s, velocity-derived
		// acceleration 0.05 m/s^2 (uniform bounds); larger than the 0.17 deg sideslip bound it is not.
		const float n_att = 0.00025f;
		m.q_body_to_ned = (m.q_body_to_ned * Quatf{1.f, n_att * noise.next(), n_att * noise.next(), n_att * noise.next()}).normalized();
		m.rates_body_radps = x2 + Vec3f{noise.next(), noise.next(), noise.next()} * 0.002f;
		m.wind_ned_mps = wind;
		m.airspeed_mps = 25.f + 0.2f * noise.next();
		m.air_density_kgpm3 = 1.2682f;
		// Coordinated-turn acceleration of the level flight: chi' = g tan(mu) / V.
		const float chi_dot = plant.state().chi_dot_radps;
		const Vec3f v_air = m.vel_ned_mps - wind;
		m.accel_ned_mps2 = Vec3f{-v_air.y, v_air.x, 0.f} * chi_dot + Vec3f{noise.next(), noise.next(), noise.next()} * 0.05f;
		StackOutput out;
		stack.update(m, g_sp[k], kDt, out);
		Vec3f applied;
		faults.apply(out.surfaces_rad, stack.surfaceLimitRad(), applied);
		const ControllerStatus &st = stack.status();

		for (int i = 0; i < 3; i++) {
			const float bound = st.error_rad(i) >= 0.f ? st.bound_upper_rad(i) : -st.bound_lower_rad(i);
			worst_ratio = std::fmax(worst_ratio, std::fabs(st.error_rad(i)) / bound);
		}

		for (int j = 0; j < 4; j++) { plant.step(applied, static_cast<float>(test::kPlantDt)); }
	}

	return worst_ratio;
}

float runSteps(ControllerType type, int steps, int nodes)
{
	StackParams p;
	p.controller = static_cast<int32_t>(type);

	if (nodes > 0) { p.pid.nn_nodes = nodes; }

	ControlStack stack;
	stack.setParams(p);
	stack.reset();
	float checksum = 0.f;
	StackOutput out;

	for (int k = 0; k < steps; k++) {
		stack.update(g_meas[k], g_sp[k], kDt, out);
		checksum += out.surfaces_rad.x + out.surfaces_rad.y + out.surfaces_rad.z + out.throttle;
	}

	return checksum;
}

}  // namespace

int main(int argc, char **argv)
{
	if (argc < 3) {
		std::fprintf(stderr, "usage: %s CONTROLLER STEPS [--time REPEATS] [--nodes N] [--flight normal|stress]\n", argv[0]);
		return 2;
	}

	ControllerType type;

	if (!controllerFromName(argv[1], type)) {
		std::fprintf(stderr, "unknown controller '%s'\n", argv[1]);
		return 2;
	}

	const int steps = std::atoi(argv[2]);

	if (steps < 0 || steps > kRecordSteps) {
		std::fprintf(stderr, "STEPS must be in 0..%d, got '%s'\n", kRecordSteps, argv[2]);
		return 2;
	}

	int repeats = 0;
	int nodes = 0;
	Flight flight = Flight::Normal;

	for (int a = 3; a < argc; a += 2) {
		if (a + 1 >= argc) {
			std::fprintf(stderr, "%s: missing value\n", argv[a]);
			return 2;
		}

		if (std::strcmp(argv[a], "--time") == 0) {
			repeats = std::atoi(argv[a + 1]);

		} else if (std::strcmp(argv[a], "--flight") == 0) {
			if (std::strcmp(argv[a + 1], "normal") == 0) {
				flight = Flight::Normal;

			} else if (std::strcmp(argv[a + 1], "stress") == 0) {
				flight = Flight::Stress;

			} else {
				std::fprintf(stderr, "--flight must be normal or stress, got '%s'\n", argv[a + 1]);
				return 2;
			}

		} else if (std::strcmp(argv[a], "--nodes") == 0) {
			nodes = std::atoi(argv[a + 1]);

			if (nodes < 1 || nodes > kRbfMaxNodes) {
				std::fprintf(stderr, "--nodes must be in 1..%d, got '%s'\n", kRbfMaxNodes, argv[a + 1]);
				return 2;
			}

		} else {
			std::fprintf(stderr, "unknown option '%s'\n", argv[a]);
			return 2;
		}
	}

	const float worst_ratio = record(flight);
	const float checksum = runSteps(type, steps, nodes);
	std::printf("controller %s\nsteps %d\nchecksum %.6g\nrecording_worst_ratio %.3f\n", controllerName(type), steps,
		    static_cast<double>(checksum), static_cast<double>(worst_ratio));

	if (repeats > 0) {
		double best_ns = 1e30;

		for (int r = 0; r < repeats; r++) {
			const auto t0 = std::chrono::steady_clock::now();
			const float c = runSteps(type, kRecordSteps, nodes);
			const auto t1 = std::chrono::steady_clock::now();
			const double ns = static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());

			if (ns < best_ns) { best_ns = ns; }

			if (!std::isfinite(c)) { return 1; }
		}

		std::printf("ns_per_update %.1f\n", best_ns / kRecordSteps);
	}

	return 0;
}
