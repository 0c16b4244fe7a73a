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

#include "wind_axes.hpp"

namespace ftppc
{

Mat3f bodyFromWind(float alpha_rad, float beta_rad)
{
	const float ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
	const float cb = std::cos(beta_rad), sb = std::sin(beta_rad);
	return Mat3f::fromRows({ca * cb, -ca * sb, -sa}, {sb, cb, 0.f}, {sa * cb, -sa * sb, ca});
}

bool windAxesFromState(const Quatf &q_body_to_ned, const Vec3f &vel_ned_mps, const Vec3f &wind_ned_mps,
		       WindAxesAttitude &out, bool with_heading)
{
	const Vec3f v_air = vel_ned_mps - wind_ned_mps;
	const float speed = v_air.norm();
	const float qn = q_body_to_ned.norm();

	if (!std::isfinite(speed) || speed < kMinAirspeedForAnglesMps || !(qn > 0.5f) || !std::isfinite(qn)) {
		return false;
	}

	const Mat3f r_nb = q_body_to_ned.toDcm();
	const Vec3f vb = r_nb.transpose() * v_air;
	const float alpha = std::atan2(vb.z, vb.x);
	const float beta = std::asin(clampf(vb.y / speed, -1.f, 1.f));
	// R_bw's sines and cosines straight from the body air velocity (no trig calls).
	const float uw = std::sqrt(vb.x * vb.x + vb.z * vb.z);
	const float ca = uw > 1e-6f ? vb.x / uw : 1.f, sa = uw > 1e-6f ? vb.z / uw : 0.f;
	const float cb = uw / speed, sb = clampf(vb.y / speed, -1.f, 1.f);
	// Only what the 3-2-1 angles need of R_wn = R_bw^T R_bn: its first row is the velocity
	// direction (chi, gamma), and R_wn(1,2), R_wn(2,2) are R_bw's columns 1, 2 dotted with
	// R_bn's column 2, which is R_nb's row 2.
	const Vec3f down_b = r_nb.row(2);
	const float wn12 = -ca * sb * down_b.x + cb * down_b.y - sa * sb * down_b.z;
	const float wn22 = -sa * down_b.x + ca * down_b.z;
	out.alpha_rad = alpha;
	out.beta_rad = beta;
	out.chi_rad = with_heading ? std::atan2(v_air.y, v_air.x) : 0.f;
	out.gamma_rad = -std::asin(clampf(v_air.z / speed, -1.f, 1.f));
	out.mu_rad = std::atan2(wn12, wn22);
	out.airspeed_mps = speed;
	out.v_air_ned_mps = v_air;
	return true;
}

bool flightPathRates(const Vec3f &v, const Vec3f &a, float &chi_dot_radps, float &gamma_dot_radps)
{
	const float vh2 = v.x * v.x + v.y * v.y;
	const float vh = std::sqrt(vh2);

	if (!(vh > 0.5f) || !a.isFinite()) {
		chi_dot_radps = 0.f;
		gamma_dot_radps = 0.f;
		return false;
	}

	chi_dot_radps = (v.x * a.y - v.y * a.x) / vh2;
	gamma_dot_radps = (-a.z * vh + v.z * (v.x * a.x + v.y * a.y) / vh) / (vh2 + v.z * v.z);
	return true;
}

void stateFromWindAxes(float chi_rad, float gamma_rad, float mu_rad, float alpha_rad, float beta_rad,
		       float airspeed_mps, const Vec3f &wind_ned_mps, Quatf &q_body_to_ned, Vec3f &vel_ned_mps)
{
	const Mat3f r_wn = frameFromNedEuler(mu_rad, gamma_rad, chi_rad);
	const Mat3f r_bn = bodyFromWind(alpha_rad, beta_rad) * r_wn;
	q_body_to_ned = Quatf::fromDcm(r_bn.transpose());
	vel_ned_mps = r_wn.transpose() * Vec3f{airspeed_mps, 0.f, 0.f} + wind_ned_mps;
}

}  // namespace ftppc
