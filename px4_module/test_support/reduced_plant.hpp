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

// The reduced plant every core test and the core bench fly: the core's own model
// (x1' = f1 + g1 x2, x2' = f2 + g2 u) at a fixed airspeed, plus the flight path (chi, gamma),
// integrated by RK4. chi' and gamma' come from a coordinated turn, from the forces of eq. 12
// (docs/control-law.md 1) or are held. Host tests only: not part of the core.
#pragma once

#include <cmath>
#include <cstdint>

#include "airframe_model.hpp"
#include "stack_io.hpp"
#include "wind_axes.hpp"

namespace ftppc
{
namespace test
{

constexpr float kAirspeed = 25.f;
constexpr float kRho = 1.2682f;
constexpr float kAlphaTrimRad = 5.359f * kDegToRad;
constexpr double kPlantDt = 0.001;

// How the controller's chi', gamma' (d1, d2) are obtained in a run (DESIGN.md 5): from the
// measured acceleration (the core's way: exact, or with estimator-grade noise) or, for the
// comparison only, from the model-based eq. 12 evaluated here and handed to the stack as the
// acceleration it implies (so the stack's own formula returns exactly eq. 12's values).
enum class PathEstimate { Measured, MeasuredNoisy, Eq12, Eq12NoThrust, Eq12Lift10, Zero };

// Lift and side force of docs/airframe.md (the core's model has no force terms: it needs none).
constexpr float kCL0 = 0.28f, kCLa = 3.45f, kCY0 = 0.f, kCYb = -0.98f;
constexpr float kGravity = 9.80665f;
constexpr float kMassKg = 13.5f;  // docs/airframe.md (the core's model needs no mass)

struct ReducedPlant {
	AirframeModel model;
	Vec3f x1, x2;
	bool turn{false};   // level coordinated turn: chi' = g tan(mu) / V (else the held rates)
	// true: chi' and gamma' from the forces (eq. 12; lift, side force, a constant thrust that
	// holds trim level, gravity), so alpha and beta excursions move the flight path as they do
	// in flight; V stays fixed.
	bool path_forces{false};
	float thrust_n{0.f};
	// Neither turn nor path_forces: chi' and gamma' held at these.
	float chi_dot_held_radps{0.f};
	float gamma_dot_held_radps{0.f};
	float chi{0.f};
	float gamma{0.f};

	// Eq. 12 (docs/control-law.md 1; as harness plant_model.path_rates) with lift scaled by lift_scale.
	void pathRates(const Vec3f &a, float gamma_rad, float lift_scale, float thrust, float &chi_dot, float &gamma_dot) const
	{
		const float qs = 0.5f * kRho * kAirspeed * kAirspeed * model.params().wing_area_m2;
		const float lift = lift_scale * qs * (kCL0 + kCLa * a.y);
		const float side = qs * (kCY0 + kCYb * a.z);
		const float sm = std::sin(a.x), cm = std::cos(a.x), sa = std::sin(a.y), ca = std::cos(a.y), sb = std::sin(a.z);
		const float mv = kMassKg * kAirspeed;
		chi_dot = (lift * sm + side * cm + thrust * sa * sm - thrust * ca * sb * cm) / (mv * std::cos(gamma_rad));
		gamma_dot = (lift * cm - side * sm + thrust * ca * sb * sm + thrust * sa * cm) / mv
			    - kGravity * std::cos(gamma_rad) / kAirspeed;
	}
	// The constant thrust for which trim (alpha trim, level, wings level) has gamma' = 0.
	void trimThrust(float alpha_trim_rad)
	{
		float c, g;
		pathRates(Vec3f{0.f, alpha_trim_rad, 0.f}, 0.f, 1.f, 0.f, c, g);
		thrust_n = -g * kMassKg * kAirspeed / std::sin(alpha_trim_rad);
	}
	void truePathRates(const Vec3f &a, float gamma_rad, float &chi_dot, float &gamma_dot) const
	{
		if (path_forces) {
			pathRates(a, gamma_rad, 1.f, thrust_n, chi_dot, gamma_dot);

		} else if (turn) {
			chi_dot = kGravity * std::tan(a.x) / kAirspeed;
			gamma_dot = 0.f;

		} else {
			chi_dot = chi_dot_held_radps;
			gamma_dot = gamma_dot_held_radps;
		}
	}
	FlightState state() const { return state(x1, x2, gamma); }
	FlightState state(const Vec3f &a, const Vec3f &b, float gamma_rad) const
	{
		FlightState s;
		s.x1_rad = a;
		s.x2_radps = b;
		s.gamma_rad = gamma_rad;
		truePathRates(a, gamma_rad, s.chi_dot_radps, s.gamma_dot_radps);
		s.airspeed_mps = kAirspeed;
		s.air_density_kgpm3 = kRho;
		return s;
	}
	void deriv(const Vec3f &a, const Vec3f &b, float g, const Vec3f &u, Vec3f &da, Vec3f &db, float &dchi,
		   float &dgamma) const
	{
		const FlightState s = state(a, b, g);
		da = model.x1Dot(s);
		db = model.x2Dot(s, u);
		dchi = s.chi_dot_radps;
		dgamma = s.gamma_dot_radps;
	}
	void step(const Vec3f &u, float h)
	{
		Vec3f a1, b1, a2, b2, a3, b3, a4, b4;
		float c1, c2, c3, c4, g1, g2, g3, g4;
		deriv(x1, x2, gamma, u, a1, b1, c1, g1);
		deriv(x1 + a1 * (0.5f * h), x2 + b1 * (0.5f * h), gamma + g1 * 0.5f * h, u, a2, b2, c2, g2);
		deriv(x1 + a2 * (0.5f * h), x2 + b2 * (0.5f * h), gamma + g2 * 0.5f * h, u, a3, b3, c3, g3);
		deriv(x1 + a3 * h, x2 + b3 * h, gamma + g3 * h, u, a4, b4, c4, g4);
		chi += (c1 + 2.f * c2 + 2.f * c3 + c4) * (h / 6.f);
		gamma += (g1 + 2.f * g2 + 2.f * g3 + g4) * (h / 6.f);
		x1 += (a1 + a2 * 2.f + a3 * 2.f + a4) * (h / 6.f);
		x2 += (b1 + b2 * 2.f + b3 * 2.f + b4) * (h / 6.f);
	}
	// d/dt of v_ned = V (cos g cos chi, cos g sin chi, -sin g) at constant V: what an
	// estimator's acceleration is when the flight path turns at (chi', gamma').
	Vec3f accelFromPathRates(float chi_dot, float gamma_dot) const
	{
		const float sc = std::sin(chi), cc = std::cos(chi), sg = std::sin(gamma), cg = std::cos(gamma);
		return Vec3f{-cg *sc *chi_dot - sg *cc * gamma_dot, cg *cc *chi_dot - sg *sc * gamma_dot, -cg * gamma_dot}
		       * kAirspeed;
	}
	Measurement measure(PathEstimate est, float noise_mps2, uint32_t &seed) const
	{
		Measurement m{};
		stateFromWindAxes(chi, gamma, x1.x, x1.y, x1.z, kAirspeed, Vec3f{}, m.q_body_to_ned, m.vel_ned_mps);
		float cd = 0.f, gd = 0.f;

		switch (est) {
		case PathEstimate::Measured:
		case PathEstimate::MeasuredNoisy: truePathRates(x1, gamma, cd, gd); break;

		case PathEstimate::Eq12: pathRates(x1, gamma, 1.f, thrust_n, cd, gd); break;

		case PathEstimate::Eq12NoThrust: pathRates(x1, gamma, 1.f, 0.f, cd, gd); break;

		case PathEstimate::Eq12Lift10: pathRates(x1, gamma, 1.1f, thrust_n, cd, gd); break;

		case PathEstimate::Zero: break;
		}

		m.accel_ned_mps2 = accelFromPathRates(cd, gd);

		if (est == PathEstimate::MeasuredNoisy) {
			for (int i = 0; i < 3; i++) {  // xorshift32, uniform in [-1, 1]: deterministic
				seed ^= seed << 13;
				seed ^= seed >> 17;
				seed ^= seed << 5;
				m.accel_ned_mps2(i) += noise_mps2 * (static_cast<float>(seed) / 2147483648.f - 1.f);
			}
		}

		m.rates_body_radps = x2;
		m.airspeed_mps = kAirspeed;
		m.air_density_kgpm3 = kRho;
		return m;
	}
};

}  // namespace test
}  // namespace ftppc
