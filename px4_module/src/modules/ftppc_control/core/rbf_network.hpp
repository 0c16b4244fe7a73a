// Gaussian RBF network phi_j(z) = exp(-|z - c_j|^2 / w^2) on the 12 scaled inputs
// z = [s, s'/sc, x2/rate_sc, u0_f/limit]. Centres on the diagonal of the input cube,
// c_j = linspace(-1, 1, N)_j * ones(12) (docs/control-law.md 4.7), so
// |z - c_j 1|^2 = |z|^2 - 2 c_j sum(z) + 12 c_j^2 costs O(N), not O(12 N). The exponent
// is then quadratic in j, so phi_(j+1)/phi_j is geometric: three exp() calls per step
// instead of N, walking out from the largest node so nothing overflows.
#pragma once

#include "math3.hpp"

namespace ftppc {

constexpr int kRbfMaxNodes = 49;
constexpr int kRbfInputs = 12;

class RbfNetwork {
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
	float _centre[kRbfMaxNodes]{};
};

// Scaled network input from the controller's signals.
void rbfInput(const Vec3f &s, const Vec3f &s_dot, const Vec3f &x2_radps, const Vec3f &u0_filtered_rad,
	      float sdot_scale, float rate_scale_radps, float u_scale_rad, float z[kRbfInputs]);

}  // namespace ftppc
