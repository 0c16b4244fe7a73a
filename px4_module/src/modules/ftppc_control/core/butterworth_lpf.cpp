#include "butterworth_lpf.hpp"

namespace ftppc {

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
