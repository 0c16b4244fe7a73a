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

#include "airspeed_hold.hpp"

#include "math3.hpp"

namespace ftppc
{

float AirspeedHold::update(float airspeed_sp_mps, float airspeed_mps, float dt_s)
{
	float err = 0.f;

	if (std::isfinite(airspeed_sp_mps) && airspeed_sp_mps > 0.f && std::isfinite(airspeed_mps)) {
		err = airspeed_sp_mps - airspeed_mps;
	}

	const float unsat = _p.trim_throttle + _p.p_per_mps * err + _integral;
	const bool push_high = unsat >= 1.f && err > 0.f;
	const bool push_low = unsat <= 0.f && err < 0.f;

	if (!push_high && !push_low) {
		_integral = clampf(_integral + _p.i_per_mps_s * err * dt_s, -_p.int_max, _p.int_max);
	}

	const float thr = _p.trim_throttle + _p.p_per_mps * err + _integral;
	return std::isfinite(thr) ? clampf(thr, 0.f, 1.f) : _p.trim_throttle;
}

}  // namespace ftppc
