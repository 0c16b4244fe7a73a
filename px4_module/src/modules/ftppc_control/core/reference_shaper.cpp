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

#include "reference_shaper.hpp"

#include <cmath>

namespace ftppc
{
namespace
{
constexpr float kMaxOmegaStep = 0.5f;  // w h of one Euler sub-step
constexpr float kMaxSubSteps = 16.f;   // the stack's range (50 rad/s, 0.1 s) needs 10
}  // namespace

void ReferenceShaper::update(const Vec3f &command_rad, float dt_s, ReferenceOutput &out)
{
	if (!_initialised) {
		_x = command_rad;
		_v = Vec3f{};
		_initialised = true;
	}

	const float w = _omega;
	const Vec3f acc = (command_rad - _x) * (w * w) - _v * (2.f * w);
	out.x1d_rad = _x;
	out.x1d_dot_radps = _v;
	out.x1d_ddot_radps2 = acc;
	// Semi-implicit Euler: stable and free of oscillation for w h <= 0.5 (both eigenvalues
	// real, in [0, 1)); a slow loop with a fast shaper (up to 50 rad/s at 10 Hz) takes
	// equal sub-steps that keep it there.
	const float wdt = w * dt_s;
	const int n = wdt > kMaxOmegaStep ? static_cast<int>(std::ceil(std::fmin(wdt, kMaxSubSteps * kMaxOmegaStep) / kMaxOmegaStep)) : 1;
	const float h = n == 1 ? dt_s : dt_s / static_cast<float>(n);
	Vec3f a = acc;

	for (int i = 0; i < n; i++) {
		if (i > 0) { a = (command_rad - _x) * (w * w) - _v * (2.f * w); }

		_v += a * h;
		_x += _v * h;
	}
}

}  // namespace ftppc
