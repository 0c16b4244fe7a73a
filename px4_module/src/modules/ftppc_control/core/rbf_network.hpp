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

// Gaussian RBF network phi_j(z) = exp(-|z - c_j|^2 / w^2) on the 12 scaled inputs
// z = [s, s'/sc, x2/rate_sc, u0_f/limit]. Centres on the diagonal of the input cube,
// c_j = linspace(-1, 1, N)_j * ones(12) (docs/control-law.md 4.7), so
// |z - c_j 1|^2 = |z|^2 - 2 c_j sum(z) + 12 c_j^2 costs O(N), not O(12 N). The exponent
// is then quadratic in j, so phi_(j+1)/phi_j is geometric: three exp() calls per step
// instead of N, walking out from the largest node so nothing overflows.
#pragma once

#include "math3.hpp"

namespace ftppc
{

constexpr int kRbfMaxNodes = 49;
constexpr int kRbfInputs = 12;

class RbfNetwork
{
public:
	// nodes is clamped to [1, kRbfMaxNodes]; width > 0.
	void configure(int nodes, float width);
	int nodes() const { return _nodes; }
	float centre(int j) const { return _centre[j]; }
	// phi[0.._nodes-1]
	void evaluate(const float z[kRbfInputs], float phi[kRbfMaxNodes]) const;

private:
	int _nodes{25};
	float _inv_w2{1.f};
	float _dc{0.f};       // centre spacing
	float _q{1.f};        // ratio of successive node ratios, exp(-2 n dc^2 / w^2)
	float _centre[kRbfMaxNodes] {};
};

// Scaled network input from the controller's signals.
void rbfInput(const Vec3f &s, const Vec3f &s_dot, const Vec3f &x2_radps, const Vec3f &u0_filtered_rad,
	      float sdot_scale, float rate_scale_radps, float u_scale_rad, float z[kRbfInputs]);

}  // namespace ftppc
