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

// The paper's model terms (eqs. 1-12, docs/control-law.md section 1): x1' = f1 + g1 x2,
// x2' = f2 + g2 u with x1 = (mu, alpha, beta), x2 = (p, q, r), u = (da, de, dr).
#pragma once

#include "math3.hpp"
#include "stack_params.hpp"

namespace ftppc
{

// Where the model is evaluated: what the core reconstructs from a Measurement.
struct FlightState {
	Vec3f x1_rad;             // mu, alpha, beta
	Vec3f x2_radps;           // p, q, r
	float gamma_rad{0.f};     // flight-path angle
	float chi_dot_radps{0.f}; // d1
	float gamma_dot_radps{0.f}; // d2
	float airspeed_mps{25.f};
	float air_density_kgpm3{1.2682f};
};

class AirframeModel
{
public:
	AirframeModel() { setParams(AirframeParams{}); }
	void setParams(const AirframeParams &p);
	const AirframeParams &params() const { return _p; }
	// Stevens & Lewis inertia terms c1..c9 (index 0..8).
	float inertiaTerm(int i) const { return _c[i]; }

	Vec3f f1(const FlightState &s) const;
	static Mat3f g1(const Vec3f &x1_rad);
	// f1 and g1 together, sharing their sines and cosines (the per-step path).
	void kinematics(const FlightState &s, Vec3f &f1_out, Mat3f &g1_out) const;
	Vec3f f2(const FlightState &s) const;
	Mat3f g2(const FlightState &s) const;
	// g1 g2 using g2's structure (the elevator only pitches, aileron and rudder never do:
	// g2(0,1) = g2(2,1) = g2(1,0) = g2(1,2) = 0), 15 products instead of 27.
	static Mat3f g1TimesG2(const Mat3f &g1, const Mat3f &g2);
	// x1' = f1 + g1 x2 (pure kinematics given chi', gamma').
	Vec3f x1Dot(const FlightState &s) const { return f1(s) + g1(s.x1_rad) * s.x2_radps; }
	// x2' = f2 + g2 u
	Vec3f x2Dot(const FlightState &s, const Vec3f &u_rad) const { return f2(s) + g2(s) * u_rad; }

private:
	AirframeParams _p{};
	float _c[9] {};
};

}  // namespace ftppc
