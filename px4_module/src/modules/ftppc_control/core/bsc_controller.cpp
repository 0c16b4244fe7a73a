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

#include "bsc_controller.hpp"

namespace ftppc
{

void BscController::update(const ControlInput &in, ControlOutput &out)
{
	const FlightState &st = in.state;
	const Vec3f z1 = st.x1_rad - in.ref.x1d_rad;
	const Mat3f &g1 = in.g1;
	const Mat3f &g2 = in.g2;
	Mat3f g1_inv, g2_inv;
	const bool ok = g1.inverse(g1_inv) && g2.inverse(g2_inv);

	if (!_started || in.first) { _u_last = Vec3f{}; }

	Vec3f u_unclipped = _u_last;

	if (ok) {
		const Vec3f x2c = g1_inv * (-z1 * _c.k1 - in.f1 + in.ref.x1d_dot_radps);

		if (!_started || in.first) {
			_x2c_filtered = x2c;
			_started = true;
		}

		const float tau = _c.tau_s > in.dt_s ? _c.tau_s : in.dt_s;
		const Vec3f x2c_dot = (x2c - _x2c_filtered) / tau;
		_x2c_filtered += x2c_dot * in.dt_s;
		const Vec3f z2 = st.x2_radps - x2c;
		u_unclipped = g2_inv * (-z2 * _c.k2 - in.model->f2(st) + x2c_dot - g1.transpose() * z1);
	}

	out = clippedOutput(u_unclipped, in.limit_rad);
	_u_last = out.u_rad;
}

}  // namespace ftppc
