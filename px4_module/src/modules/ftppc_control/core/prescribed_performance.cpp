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

#include "prescribed_performance.hpp"

namespace ftppc
{
namespace
{

// A non-positive envelope cannot be divided by: treat it as the smallest float scale.
float safeEps(float eps) { return eps > 1e-9f ? eps : 1e-9f; }

// v = error / eps clamped to (-kl (1 - delta), ku (1 - delta)); true if the clamp acted.
bool clampedV(float error, float eps_safe, float kl, float ku, float delta, float &v)
{
	const float v_raw = error / eps_safe;
	const float v_lo = -kl * (1.f - delta);
	const float v_hi = ku * (1.f - delta);

	if (!(v_raw > v_lo)) { v = v_lo; return true; }  // also catches NaN

	if (!(v_raw < v_hi)) { v = v_hi; return true; }

	v = v_raw;
	return false;
}

}  // namespace

void PrescribedPerformance::fill(int i, float decay, PpfEnvelope &out) const
{
	const float eta = _c.eta_per_s(i);
	const float span = _c.eps0_rad(i) - _c.epsinf_rad(i);
	out.eps(i) = span * decay + _c.epsinf_rad(i);
	out.eps_dot(i) = -eta * span * decay;
	out.eps_ddot(i) = eta * eta * span * decay;
	out.lower_rad(i) = -_c.kl(i) * out.eps(i);
	out.upper_rad(i) = _c.ku(i) * out.eps(i);
}

void PrescribedPerformance::envelope(float t_s, PpfEnvelope &out) const
{
	const float t = t_s > 0.f ? t_s : 0.f;

	for (int i = 0; i < 3; i++) { fill(i, std::exp(-_c.eta_per_s(i) * t), out); }
}

void PrescribedPerformance::restartDecay() { _decay = Vec3f{1.f, 1.f, 1.f}; }

void PrescribedPerformance::advanceDecay(float dt_s)
{
	if (std::fabs(dt_s - _step_dt) > 1e-9f) {
		_step_dt = dt_s;

		for (int i = 0; i < 3; i++) { _step_factor(i) = std::exp(-_c.eta_per_s(i) * dt_s); }
	}

	_decay = _decay.emult(_step_factor);
}

void PrescribedPerformance::envelopeFromDecay(PpfEnvelope &out) const
{
	for (int i = 0; i < 3; i++) { fill(i, _decay(i), out); }
}

bool PrescribedPerformance::transformAxis(float error, float eps, float kl, float ku, float delta,
		float &v, float &s, float &xi, float &dxi_dv)
{
	const float eps_safe = safeEps(eps);
	const bool clamped = clampedV(error, eps_safe, kl, ku, delta, v);
	// Both log arguments are positive inside the clamped interval.
	const float a = kl + v;
	const float b = ku - v;
	s = 0.5f * std::log((ku * a) / (kl * b));
	xi = 0.5f * (1.f / a + 1.f / b) / eps_safe;
	dxi_dv = 0.5f * (1.f / (b * b) - 1.f / (a * a)) / eps_safe;
	return clamped;
}

float PrescribedPerformance::lambda(float s, float kl, float ku)
{
	// Eq. 21 with sigma = 0.5 ln(kl/ku): Lambda(s) = (ku e^(s+sigma) - kl e^-(s+sigma)) / (e^(s+sigma) + e^-(s+sigma)).
	const float sigma = 0.5f * std::log(kl / ku);
	const float ep = std::exp(s + sigma);
	const float em = std::exp(-(s + sigma));
	return (ku * ep - kl * em) / (ep + em);
}

void PrescribedPerformance::check(const Vec3f &error_rad, const PpfEnvelope &env, PpfTransform &out) const
{
	for (int i = 0; i < 3; i++) {
		float v;
		out.bound_reached[i] = clampedV(error_rad(i), safeEps(env.eps(i)), _c.kl(i), _c.ku(i), _c.clamp_delta, v);
		out.s(i) = 0.f;
		out.xi(i) = 0.f;
		out.dxi_dv(i) = 0.f;
	}
}

void PrescribedPerformance::transform(const Vec3f &error_rad, const PpfEnvelope &env, PpfTransform &out) const
{
	for (int i = 0; i < 3; i++) {
		float v, s, xi, dxi;
		const bool clamped = transformAxis(error_rad(i), env.eps(i), _c.kl(i), _c.ku(i), _c.clamp_delta, v, s, xi, dxi);
		out.s(i) = s;
		out.xi(i) = xi;
		out.dxi_dv(i) = dxi;
		out.bound_reached[i] = clamped;
	}
}

}  // namespace ftppc
