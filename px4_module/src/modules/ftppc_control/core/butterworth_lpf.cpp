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

#include "butterworth_lpf.hpp"

namespace ftppc
{

void ButterworthLpf3::configure(float cutoff_hz, float dt_s)
{
	_dt_s = dt_s;
	const float fs = 1.f / dt_s;
	const float fc = clampf(cutoff_hz, 1e-3f, 0.45f * fs);
	const float k = std::tan(kPi * fc / fs);
	const float sqrt2 = 1.41421356f;
	const float norm = 1.f / (1.f + sqrt2 * k + k * k);
	_b0 = k * k * norm;
	_b1 = 2.f * _b0;
	_b2 = _b0;
	_a1 = 2.f * (k * k - 1.f) * norm;
	_a2 = (1.f - sqrt2 * k + k * k) * norm;
}

void ButterworthLpf3::reset(const Vec3f &value)
{
	// Direct form II at rest: w = x / (1 + a1 + a2) and the DC gain is 1.
	const Vec3f w = value / (1.f + _a1 + _a2);
	_w1 = w;
	_w2 = w;
}

Vec3f ButterworthLpf3::update(const Vec3f &x)
{
	const Vec3f w = x - _w1 * _a1 - _w2 * _a2;
	const Vec3f y = w * _b0 + _w1 * _b1 + _w2 * _b2;
	_w2 = _w1;
	_w1 = w;
	return y;
}

}  // namespace ftppc
