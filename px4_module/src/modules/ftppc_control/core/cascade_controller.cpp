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

#include "cascade_controller.hpp"

namespace ftppc
{

void CascadeController::update(const ControlInput &in, ControlOutput &out)
{
	const FlightState &st = in.state;
	const Vec3f trim = _c.trim_deg * kDegToRad;

	if (!_started || in.first) {
		_integrator = Vec3f{};
		_u_last = trim;
		_sat_last[0] = _sat_last[1] = _sat_last[2] = false;
		_started = true;
	}

	// Attitude loop: wanted (mu, alpha, beta) rates, then body rates via the kinematics.
	const Vec3f x1_rate_sp = (in.ref.x1d_rad - st.x1_rad).edivide(_c.att_tc_s) + in.ref.x1d_dot_radps;
	Mat3f g1_inv;
	Vec3f rate_sp = _rate_sp_last;

	if (in.g1.inverse(g1_inv)) {
		rate_sp = g1_inv * (x1_rate_sp - in.f1);
	}

	for (int i = 0; i < 3; i++) { rate_sp(i) = clampf(rate_sp(i), -_c.rate_max_radps, _c.rate_max_radps); }

	// Allocation: effectiveness at trim airspeed and the measured density (g2 scales with V^2).
	const float v_model = st.airspeed_mps > 1.f ? st.airspeed_mps : 1.f;
	const float to_trim = (_c.trim_airspeed_mps * _c.trim_airspeed_mps) / (v_model * v_model);
	Mat3f alloc;

	if (!(in.g2 * to_trim).inverse(alloc)) { alloc = Mat3f{}; }

	const float v = clampf(st.airspeed_mps, 0.5f * _c.trim_airspeed_mps, 2.f * _c.trim_airspeed_mps);
	const float scaler = _c.trim_airspeed_mps / v;

	const Vec3f rate_err = rate_sp - st.x2_radps;
	// Integrate unless the step pushes a saturated surface further into its limit.
	const Vec3f di = _c.rate_i.emult(rate_err) * in.dt_s;

	for (int i = 0; i < 3; i++) {
		bool hold = false;

		for (int j = 0; j < 3; j++) {
			if (_sat_last[j] && alloc(j, i) * di(i) * _u_last(j) > 0.f) { hold = true; }
		}

		if (!hold) {
			_integrator(i) = clampf(_integrator(i) + di(i), -_c.int_max_radps2, _c.int_max_radps2);
		}
	}

	const Vec3f accel_sp = (_c.rate_p.emult(rate_err) + _integrator) * (scaler * scaler)
			       + _c.rate_ff.emult(rate_sp) * scaler;
	const Vec3f u_unclipped = trim + alloc * accel_sp;
	out = clippedOutput(u_unclipped, in.limit_rad);
	_u_last = out.u_rad;

	for (int i = 0; i < 3; i++) { _sat_last[i] = out.saturated[i]; }

	_rate_sp_last = rate_sp;
}

}  // namespace ftppc
