#include "composite_learning.hpp"

namespace ftppc {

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
	for (int j = 0; j < kRbfMaxNodes; j++) { _w[j][0] = _w[j][1] = _w[j][2] = 0.f; }
}

Vec3f AdaptiveLaw::output(const float phi[kRbfMaxNodes], int nodes) const
{
	Vec3f o;
	for (int j = 0; j < nodes; j++) {
		o.x += _w[j][0] * phi[j];
		o.y += _w[j][1] * phi[j];
		o.z += _w[j][2] * phi[j];
	}
	return o;
}

void AdaptiveLaw::update(float dt_s, float k6, float k7, const float phi[kRbfMaxNodes], int nodes,
			 const Vec3f &k5y_plus_e)
{
	// Forward Euler of W' = k6 (phi g^T - k7 W): W <- W (1 - k6 k7 dt) + k6 dt phi g^T.
	const float decay = 1.f - k6 * k7 * dt_s;
	const Vec3f g = k5y_plus_e * (k6 * dt_s);
	for (int j = 0; j < nodes; j++) {
		_w[j][0] = _w[j][0] * decay + phi[j] * g.x;
		_w[j][1] = _w[j][1] * decay + phi[j] * g.y;
		_w[j][2] = _w[j][2] * decay + phi[j] * g.z;
	}
}

void AdaptiveLaw::scaleColumns(const Vec3f &ratio, int nodes)
{
	for (int j = 0; j < nodes; j++) {
		_w[j][0] *= ratio.x;
		_w[j][1] *= ratio.y;
		_w[j][2] *= ratio.z;
	}
}

float AdaptiveLaw::frobeniusNorm(int nodes) const
{
	float sum = 0.f;
	for (int j = 0; j < nodes; j++) {
		sum += _w[j][0] * _w[j][0] + _w[j][1] * _w[j][1] + _w[j][2] * _w[j][2];
	}
	return std::sqrt(sum);
}

}  // namespace ftppc
