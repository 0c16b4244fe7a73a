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

// Wind-axes attitude from what any autopilot has (docs/control-law.md section 1):
// body air velocity [u v w] = R_bn (v_ned - wind), alpha = atan2(w, u), beta = asin(v/V),
// R_wn = R_wb R_bn, and (chi, gamma, mu) read off R_wn as 3-2-1 Euler angles.
#pragma once

#include "math3.hpp"

namespace ftppc
{

struct WindAxesAttitude {
	float mu_rad{0.f};
	float alpha_rad{0.f};
	float beta_rad{0.f};
	float chi_rad{0.f};
	float gamma_rad{0.f};
	float airspeed_mps{0.f};  // |v_ned - wind|
	Vec3f v_air_ned_mps;
};

// Below this air-relative speed the aerodynamic angles are undefined.
constexpr float kMinAirspeedForAnglesMps = 1.f;

// Body-from-wind rotation R_bw (columns: wind axes in body coordinates).
Mat3f bodyFromWind(float alpha_rad, float beta_rad);

// Returns false (out untouched) if the air-relative speed is below kMinAirspeedForAnglesMps
// or an input is not finite.
// with_heading = false leaves chi_rad at 0 (the control law never needs it; saves an atan2).
bool windAxesFromState(const Quatf &q_body_to_ned, const Vec3f &vel_ned_mps, const Vec3f &wind_ned_mps,
		       WindAxesAttitude &out, bool with_heading = true);

// chi' and gamma' from the air-relative velocity and acceleration in NED. Returns false
// (outputs zero) when the horizontal speed is too small for chi to be defined.
bool flightPathRates(const Vec3f &v_air_ned_mps, const Vec3f &accel_ned_mps2, float &chi_dot_radps,
		     float &gamma_dot_radps);

// The inverse, for tests and the bench: attitude and ground velocity of a vehicle with
// the given wind-axes angles, airspeed and wind.
void stateFromWindAxes(float chi_rad, float gamma_rad, float mu_rad, float alpha_rad, float beta_rad,
		       float airspeed_mps, const Vec3f &wind_ned_mps, Quatf &q_body_to_ned, Vec3f &vel_ned_mps);

}  // namespace ftppc
