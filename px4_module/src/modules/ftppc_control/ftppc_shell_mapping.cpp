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

#include "ftppc_shell_mapping.hpp"

#include <cmath>

#include "core/wind_axes.hpp"

namespace ftppc_shell
{

bool referenceFromAttitudeSetpoint(const Quatf &q_setpoint, const Quatf &q_now, const Vec3f &vel_ned_mps,
				   const Vec3f &wind_ned_mps, const ReferenceLimits &limits, float airspeed_sp_mps,
				   ftppc::Setpoint &out)
{
	const Euler321 sp = eulerFromQuat(q_setpoint);
	const Euler321 now = eulerFromQuat(q_now);
	const Quatf q_ref = Quatf::fromEuler(sp.roll_rad, sp.pitch_rad, now.yaw_rad);

	ftppc::WindAxesAttitude wa;

	if (!ftppc::windAxesFromState(q_ref, vel_ned_mps, wind_ned_mps, wa)) {
		return false;
	}

	out.mu_rad = ftppc::clampf(wa.mu_rad, -limits.mu_max_rad, limits.mu_max_rad);
	out.alpha_rad = ftppc::clampf(wa.alpha_rad, limits.alpha_min_rad, limits.alpha_max_rad);
	out.beta_rad = 0.f;
	out.airspeed_mps = airspeed_sp_mps;
	return true;
}

Vec3f primaryAxisSigns(const ftppc::AirframeParams &airframe)
{
	// A zero derivative would mean the surface does not act on its axis; keep +1 so the
	// output stays defined (the core's model inverse would already have failed then).
	return {airframe.clda < 0.f ? -1.f : 1.f, airframe.cmde < 0.f ? -1.f : 1.f, airframe.cndr < 0.f ? -1.f : 1.f};
}

Vec3f torqueFromSurfaces(const Vec3f &surfaces_rad, float limit_rad, const Vec3f &signs)
{
	Vec3f t;

	for (int i = 0; i < 3; i++) {
		const float n = (limit_rad > 0.f && std::isfinite(surfaces_rad(i))) ? surfaces_rad(i) / limit_rad : 0.f;
		t(i) = ftppc::clampf(signs(i) * n, -1.f, 1.f);
	}

	return t;
}

bool shouldEngage(const EngageInputs &in)
{
	return in.fixed_wing && in.armed && in.attitude_enabled && in.setpoint_fresh && in.state_valid
	       && in.airspeed_consistent && std::isfinite(in.airspeed_mps) && in.airspeed_mps >= in.engage_airspeed_mps;
}

bool airspeedConsistent(float air_relative_speed_mps, float sensor_airspeed_mps, bool sensor_valid,
			float tolerance_mps)
{
	if (!sensor_valid) {
		return std::isfinite(air_relative_speed_mps);
	}

	return std::fabs(air_relative_speed_mps - sensor_airspeed_mps) <= tolerance_mps;
}

}  // namespace ftppc_shell
