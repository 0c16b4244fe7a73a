// Second-order Butterworth low-pass on three channels, bilinear transform with the
// cutoff pre-warped (docs/control-law.md section 4: breaks the u0 -> F algebraic loop).
#pragma once

#include "math3.hpp"

namespace ftppc {

class ButterworthLpf3 {
public:
	// Coefficients for cutoff_hz at sample rate 1/dt_s; the cutoff is kept below 0.45 of Nyquist's rate.
	void configure(float cutoff_hz, float dt_s);
	void reset(const Vec3f &value);   // output equals value from the next sample on, steady
	Vec3f update(const Vec3f &x);
	float dt() const { return _dt_s; }

private:
	float _b0{1.f}, _b1{0.f}, _b2{0.f}, _a1{0.f}, _a2{0.f};
	float _dt_s{0.f};
	Vec3f _w1, _w2;
};

}  // namespace ftppc
