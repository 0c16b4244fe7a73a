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

#include "rbf_network.hpp"

namespace ftppc
{
namespace
{

// exp() clipped to the float range: below e^-80 the node is zero, above e^80 the ratio is
// capped (the walk zeroes what it overshoots); libm's under/overflow path is slow (errno).
float expClipped(float x)
{
	if (x < -80.f) { return 0.f; }

	return std::exp(x < 80.f ? x : 80.f);
}

}  // namespace

void RbfNetwork::configure(int nodes, float width)
{
	_nodes = nodes < 1 ? 1 : (nodes > kRbfMaxNodes ? kRbfMaxNodes : nodes);
	const float w = width > 1e-3f ? width : 1e-3f;
	_inv_w2 = 1.f / (w * w);
	_dc = _nodes > 1 ? 2.f / static_cast<float>(_nodes - 1) : 0.f;
	_q = std::exp(-2.f * static_cast<float>(kRbfInputs) * _dc * _dc * _inv_w2);

	for (int j = 0; j < kRbfMaxNodes; j++) {
		_centre[j] = (_nodes == 1 || j >= _nodes) ? 0.f : -1.f + _dc * static_cast<float>(j);
	}
}

namespace
{
// The geometric walk away from the largest node: phi_j = phi_(j - dir) ratio_j, with the ratio
// itself multiplied by q each node (the exponent is quadratic in j on the diagonal).
void walkNodes(float v, float ratio, float q, int from, int end, int dir, float phi[kRbfMaxNodes])
{
	constexpr float kTiny = 1e-20f;  // below this a node is zero (and no denormals are made)

	for (int j = from + dir; j != end; j += dir) {
		v *= ratio;
		ratio *= q;

		if (v < kTiny) { v = 0.f; ratio = 0.f; }

		phi[j] = v;
	}
}
}  // namespace

void RbfNetwork::evaluate(const float z[kRbfInputs], float phi[kRbfMaxNodes]) const
{
	float sum = 0.f, sum2 = 0.f;

	for (int k = 0; k < kRbfInputs; k++) {
		sum += z[k];
		sum2 += z[k] * z[k];
	}

	const float n_in = static_cast<float>(kRbfInputs);
	// Exponent E_j = -(|z|^2 - 2 c_j sum + n c_j^2) / w^2.
	auto exponent = [&](int j) {
		const float c = _centre[j];
		const float d2 = sum2 - 2.f * c * sum + n_in * c * c;
		return -(d2 > 0.f ? d2 : 0.f) * _inv_w2;
	};

	if (_nodes == 1) {
		phi[0] = expClipped(exponent(0));
		return;
	}

	// Largest node: the centre nearest sum / n.
	// Clamped while still a float: a huge or NaN input must not reach the int conversion (UB).
	const float j_star = (sum / n_in + 1.f) / _dc;
	const float j_last = static_cast<float>(_nodes - 1);
	const int jp = static_cast<int>((j_star > 0.f ? (j_star < j_last ? j_star : j_last) : 0.f) + 0.5f);
	const float e_p = exponent(jp);
	phi[jp] = expClipped(e_p);
	// D_j = E_(j+1) - E_j = (2 dc sum - n dc (2 c_j + dc)) / w^2, and D_(j+1) - D_j = ln q.
	auto step = [&](int j) { return (2.f * _dc * sum - n_in * _dc * (2.f * _centre[j] + _dc)) * _inv_w2; };
	// exp(D_jp) walks up; exp(-D_(jp-1)) = q / exp(D_jp) walks down (one exp for both).
	const float up = expClipped(step(jp));

	if (jp + 1 < _nodes) { walkNodes(phi[jp], up, _q, jp, _nodes, 1, phi); }

	if (jp > 0) { walkNodes(phi[jp], up > 1e-30f ? _q / up : expClipped(-step(jp - 1)), _q, jp, -1, -1, phi); }
}

void rbfInput(const Vec3f &s, const Vec3f &s_dot, const Vec3f &x2_radps, const Vec3f &u0_filtered_rad,
	      float sdot_scale, float rate_scale_radps, float u_scale_rad, float z[kRbfInputs])
{
	for (int i = 0; i < 3; i++) {
		z[i] = s(i);
		z[3 + i] = s_dot(i) / sdot_scale;
		z[6 + i] = x2_radps(i) / rate_scale_radps;
		z[9 + i] = u0_filtered_rad(i) / u_scale_rad;
	}
}

}  // namespace ftppc
