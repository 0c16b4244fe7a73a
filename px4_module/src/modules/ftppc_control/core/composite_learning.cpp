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
	_updates_since_flush = 0;
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < kRbfMaxNodes; j++) { _w[i][j] = 0.f; }
	}
}


Vec3f AdaptiveLaw::scaleAndOutput(const Vec3f &ratio, const float phi[kRbfMaxNodes], int nodes)
{
	float o[3] = {0.f, 0.f, 0.f};
	for (int i = 0; i < 3; i++) {
		const float r = ratio(i);
		for (int j = 0; j < nodes; j++) {
			_w[i][j] *= r;
			o[i] += _w[i][j] * phi[j];
		}
	}
	return {o[0], o[1], o[2]};
}

float AdaptiveLaw::update(float dt_s, float k6, float k7, const float phi[kRbfMaxNodes], int nodes,
			  const Vec3f &k5y_plus_e)
{
	// Forward Euler of W' = k6 (phi g^T - k7 W): W <- W (1 - k6 k7 dt) + k6 dt phi g^T.
	const float decay = 1.f - k6 * k7 * dt_s;
	float sum = 0.f;
	for (int i = 0; i < 3; i++) {
		const float g = k5y_plus_e(i) * (k6 * dt_s);
		for (int j = 0; j < nodes; j++) {
			_w[i][j] = _w[i][j] * decay + phi[j] * g;
			sum += _w[i][j] * _w[i][j];
		}
	}
	// The sigma term shrinks unexcited weights geometrically: flush them now and then, long
	// before they turn denormal (slow on x86, and nothing at float precision anyway).
	if (++_updates_since_flush >= kFlushEvery) {
		_updates_since_flush = 0;
		for (int i = 0; i < 3; i++) {
			for (int j = 0; j < nodes; j++) {
				if (std::fabs(_w[i][j]) < kWeightFlush) { _w[i][j] = 0.f; }
			}
		}
	}
	return std::sqrt(sum);
}

void AdaptiveLaw::scaleColumns(const Vec3f &ratio, int nodes)
{
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < nodes; j++) { _w[i][j] *= ratio(i); }
	}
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
