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

// What the stack reads each step (Measurement, Setpoint) and what it gives back
// (StackOutput, ControllerStatus): the data every shell exchanges with the core.
#pragma once

#include "math3.hpp"  // Vec3f, Quatf: fixed-size, header-only, no heap

namespace ftppc
{

// ISA sea-level density: what the core flies with when Measurement.air_density_kgpm3 is not
// usable (not finite or below 0.01 kg/m^3); the shells use it when their baro data is not.
constexpr float kIsaSeaLevelDensityKgpm3 = 1.225f;

// What any autopilot measures (PX4: vehicle_attitude, vehicle_angular_velocity,
// vehicle_local_position, airspeed_validated, wind).
struct Measurement {
	Quatf q_body_to_ned;        // Hamilton, w first (PX4 vehicle_attitude.q)
	Vec3f rates_body_radps;     // p, q, r
	Vec3f vel_ned_mps;          // ground velocity
	Vec3f accel_ned_mps2;       // kinematic acceleration (d/dt of vel_ned)
	Vec3f wind_ned_mps;         // wind estimate (zero if none)
	float airspeed_mps;         // true airspeed
	float air_density_kgpm3;    // from baro/temperature, or standard atmosphere
};

// What the pilot / mission / harness asks for. update() clamps each value to its range below
// before anything uses it (a non-finite value counts as 0): a command outside it is a
// sender's error, and clamping keeps the shaper, the bounds and the law finite whatever arrives.
struct Setpoint {
	float mu_rad;       // bank about the velocity vector, [-kSetpointMaxMuRad, kSetpointMaxMuRad]
	float alpha_rad;    // angle of attack, [-kSetpointMaxAlphaRad, kSetpointMaxAlphaRad]
	float beta_rad;     // sideslip, [-kSetpointMaxBetaRad, kSetpointMaxBetaRad]
	float airspeed_mps; // for the throttle's airspeed hold, [0, kSetpointMaxAirspeedMps]; 0 = no hold
};
constexpr float kSetpointMaxMuRad = 0.5f * kPi;
constexpr float kSetpointMaxAlphaRad = kPi / 6.f;
constexpr float kSetpointMaxBetaRad = kPi / 6.f;
constexpr float kSetpointMaxAirspeedMps = 200.f;

struct StackOutput {
	Vec3f surfaces_rad;   // aileron, elevator, rudder after saturation
	Vec3f surfaces_norm;  // surfaces_rad / surface limit, in [-1, 1]
	float throttle;       // [0, 1]
	bool saturated[3];
};

// Everything the logs and the judge want from one step.
struct ControllerStatus {
	float time_s;             // time since engage (the prescribed bounds' clock)
	Vec3f x1_rad;             // measured mu, alpha, beta
	Vec3f x1d_rad;            // shaped reference
	Vec3f error_rad;          // x1 - x1d
	Vec3f bound_lower_rad;    // -kl eps(t)  (negative)
	Vec3f bound_upper_rad;    //  ku eps(t)
	Vec3f s;                  // transformed error
	Vec3f e;                  // PID-type filtered error
	Vec3f d_hat;              // disturbance-observer output
	Vec3f nn_out;             // W^T phi
	float w_norm;             // Frobenius norm of W^
	Vec3f u_unclipped_rad;    // before saturation
	bool bound_reached[3];    // transform clamp active this step
	float chi_dot_radps;
	float gamma_dot_radps;
};

}  // namespace ftppc
