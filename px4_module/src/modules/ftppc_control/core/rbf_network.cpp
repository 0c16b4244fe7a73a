#include "rbf_network.hpp"

namespace ftppc {

void RbfNetwork::configure(int nodes, float width)
{
	_nodes = nodes < 1 ? 1 : (nodes > kRbfMaxNodes ? kRbfMaxNodes : nodes);
	const float w = width > 1e-3f ? width : 1e-3f;
	_inv_w2 = 1.f / (w * w);
	for (int j = 0; j < kRbfMaxNodes; j++) {
		_centre[j] = (_nodes == 1 || j >= _nodes) ? 0.f
			     : -1.f + 2.f * static_cast<float>(j) / static_cast<float>(_nodes - 1);
	}
}

void RbfNetwork::evaluate(const float z[kRbfInputs], float phi[kRbfMaxNodes]) const
{
	float sum = 0.f, sum2 = 0.f;
	for (int k = 0; k < kRbfInputs; k++) {
		sum += z[k];
		sum2 += z[k] * z[k];
	}
	const float n_in = static_cast<float>(kRbfInputs);
	for (int j = 0; j < _nodes; j++) {
		const float c = _centre[j];
		float d2 = sum2 - 2.f * c * sum + n_in * c * c;
		d2 = d2 > 0.f ? d2 : 0.f;  // rounding can make it slightly negative
		phi[j] = std::exp(-d2 * _inv_w2);
	}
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
