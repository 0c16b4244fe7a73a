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

// The composite learning of docs/control-law.md section 4 (paper eqs. 26-32): the PID-type
// error filter, the predictor, the disturbance observer and the adaptive law of the
// RBF weights. Each integrates its own state by forward Euler (adequate at 50-500 Hz,
// docs/control-law.md 4.8). "known" below is everything of e' the controller can compute:
// 2 k1 k2 s' + k1^2 k2 s + k2 xi g1 g2 u0 - k2 xi x1d'' (+ the nominal F if fed forward).
#pragma once

#include "math3.hpp"
#include "rbf_network.hpp"

namespace ftppc
{

// e = 2 k1 k2 s + k1^2 k2 Int(s) + k2 s'   (eq. 26)
class PidErrorFilter
{
public:
	void setGains(float k1, float k2) { _k1 = k1; _k2 = k2; }
	void reset() { _integral = Vec3f{}; }
	// Choose Int(s)(0) so that e(0) = 0 (docs/control-law.md 4.2).
	void initialiseForZeroError(const Vec3f &s, const Vec3f &s_dot);
	Vec3f filtered(const Vec3f &s, const Vec3f &s_dot) const;
	// Int(s) += s dt on every axis not held (anti-windup).
	void integrate(const Vec3f &s, float dt_s, const bool hold[3]);
	const Vec3f &integral() const { return _integral; }

private:
	float _k1{20.f}, _k2{11.6f};
	Vec3f _integral;
};

// e^' = W^T phi + D^ + known + k3 Y,  Y = e - e^   (eq. 30)
class Predictor
{
public:
	void reset(const Vec3f &e_hat0) { _e_hat = e_hat0; }
	Vec3f predictionError(const Vec3f &e) const { return e - _e_hat; }
	void update(float dt_s, float k3, const Vec3f &nn_out, const Vec3f &d_hat, const Vec3f &known, const Vec3f &y)
	{
		_e_hat += (nn_out + d_hat + known + y * k3) * dt_s;
	}

private:
	Vec3f _e_hat;
};

// D^ = zeta + k4 e,
// zeta' = -k4 zeta - k4 (W^T phi + known + k4 e) + k5 Y + e   (eq. 31)
// which gives D^' = k4 (D - D^) + k4 W~^T phi + k5 Y + e (eq. 35).
class DisturbanceObserver
{
public:
	void reset(const Vec3f &zeta0) { _zeta = zeta0; }
	Vec3f estimate(const Vec3f &e, float k4) const { return _zeta + e * k4; }
	void update(float dt_s, float k4, float k5, const Vec3f &nn_out, const Vec3f &known, const Vec3f &e,
		    const Vec3f &y)
	{
		const Vec3f zeta_dot = _zeta * (-k4) - (nn_out + known + e * k4) * k4 + y * k5 + e;
		_zeta += zeta_dot * dt_s;
	}
	// D^_i *= ratio_i with e unchanged (learning in physical units, docs/control-law.md 4.1).
	void scaleEstimate(const Vec3f &ratio, const Vec3f &e, float k4)
	{
		const Vec3f d = estimate(e, k4).emult(ratio);
		_zeta = d - e * k4;
	}

private:
	Vec3f _zeta;
};

// W^' = k6 (phi (k5 Y + e)^T - k7 W^)   (eq. 32), W^ is N x 3.
constexpr float kWeightFlush = 1e-20f;
class AdaptiveLaw
{
public:
	void reset();
	Vec3f output(const float phi[kRbfMaxNodes], int nodes) const;  // W^T phi
	// Column i *= ratio_i, then W^T phi, in one pass over W.
	Vec3f scaleAndOutput(const Vec3f &ratio, const float phi[kRbfMaxNodes], int nodes);
	// One Euler step; nn_out = W^T phi of the W^ being updated. Returns the Frobenius norm of
	// the new W^, kept by the identity |decay w + g phi|^2 = decay^2 |w|^2 + 2 decay g (w.phi)
	// + g^2 |phi|^2 per column (so the weight loop has no reduction), resynchronised exactly
	// at every flush pass.
	float update(float dt_s, float k6, float k7, const float phi[kRbfMaxNodes], int nodes, const Vec3f &k5y_plus_e,
		     const Vec3f &nn_out);
	float frobeniusNorm(int nodes) const;
	float weight(int j, int i) const { return _w[i][j]; }

private:
	// Stored by output column (axis i, node j) so every loop runs over contiguous nodes.
	float _w[3][kRbfMaxNodes] {};
	static constexpr int kFlushEvery = 64;  // about 2000 steps pass before a weight could go denormal
	int _updates_since_flush{0};
	float _col_sq[3] {0.f, 0.f, 0.f};
};

}  // namespace ftppc
