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

#include "composite_learning.hpp"

namespace ftppc
{

void PidErrorFilter::initialiseForZeroError(const Vec3f &s, const Vec3f &s_dot)
{
	// 2 k1 k2 s + k1^2 k2 I + k2 s' = 0
	_integral = -(s * (2.f * _k1) + s_dot) / (_k1 * _k1);
}

Vec3f PidErrorFilter::filtered(const Vec3f &s, const Vec3f &s_dot) const
{
	return s * (2.f * _k1 * _k2) + _integral * (_k1 * _k1 * _k2) + s_dot * _k2;
}

void PidErrorFilter::integrate(const Vec3f &s, float dt_s, const bool hold[3])
{
	for (int i = 0; i < 3; i++) {
		if (!hold[i]) { _integral(i) += s(i) * dt_s; }
	}
}

void AdaptiveLaw::reset()
{
	_updates_since_flush = 0;
	_col_sq[0] = _col_sq[1] = _col_sq[2] = 0.f;

	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < kRbfMaxNodes; j++) { _w[i][j] = 0.f; }
	}
}


Vec3f AdaptiveLaw::scaleAndOutput(const Vec3f &ratio, const float phi[kRbfMaxNodes], int nodes)
{
	float o[3];

	for (int i = 0; i < 3; i++) {
		const float r = ratio(i);
		float *__restrict w = _w[i];
		const float *__restrict ph = phi;

		for (int j = 0; j < nodes; j++) { w[j] *= r; }

		// Four partial sums in a fixed order: the same result on every compiler, SIMD-friendly.
		float a0 = 0.f, a1 = 0.f, a2 = 0.f, a3 = 0.f;
		int j = 0;

		for (; j + 4 <= nodes; j += 4) {
			a0 += w[j] * ph[j];
			a1 += w[j + 1] * ph[j + 1];
			a2 += w[j + 2] * ph[j + 2];
			a3 += w[j + 3] * ph[j + 3];
		}

		for (; j < nodes; j++) { a0 += w[j] * ph[j]; }

		o[i] = (a0 + a1) + (a2 + a3);
		_col_sq[i] *= r * r;
	}

	return {o[0], o[1], o[2]};
}

float AdaptiveLaw::update(float dt_s, float k6, float k7, const float phi[kRbfMaxNodes], int nodes,
			  const Vec3f &k5y_plus_e, const Vec3f &nn_out)
{
	// Forward Euler of W' = k6 (phi g^T - k7 W): W <- W (1 - k6 k7 dt) + k6 dt phi g^T.
	const float decay = 1.f - k6 * k7 * dt_s;
	float phi_sq = 0.f;

	for (int j = 0; j < nodes; j++) { phi_sq += phi[j] * phi[j]; }

	for (int i = 0; i < 3; i++) {
		const float g = k5y_plus_e(i) * (k6 * dt_s);
		float *__restrict w = _w[i];
		const float *__restrict ph = phi;

		for (int j = 0; j < nodes; j++) { w[j] = w[j] * decay + ph[j] * g; }

		const float c = decay * decay * _col_sq[i] + 2.f * decay * g * nn_out(i) + g * g * phi_sq;
		_col_sq[i] = c > 0.f ? c : 0.f;
	}

	// The sigma term shrinks unexcited weights geometrically: flush them now and then, long
	// before they turn denormal (slow on x86, and nothing at float precision anyway).
	if (++_updates_since_flush >= kFlushEvery) {
		_updates_since_flush = 0;

		for (int i = 0; i < 3; i++) {
			float c = 0.f;

			for (int j = 0; j < nodes; j++) {
				if (std::fabs(_w[i][j]) < kWeightFlush) { _w[i][j] = 0.f; }

				c += _w[i][j] * _w[i][j];
			}

			_col_sq[i] = c;
		}
	}

	return std::sqrt(_col_sq[0] + _col_sq[1] + _col_sq[2]);
}

Vec3f AdaptiveLaw::output(const float phi[kRbfMaxNodes], int nodes) const
{
	float o[3] = {0.f, 0.f, 0.f};

	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < nodes; j++) { o[i] += _w[i][j] * phi[j]; }
	}

	return {o[0], o[1], o[2]};
}

float AdaptiveLaw::frobeniusNorm(int nodes) const
{
	float sum = 0.f;

	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < nodes; j++) { sum += _w[i][j] * _w[i][j]; }
	}

	return std::sqrt(sum);
}

}  // namespace ftppc
