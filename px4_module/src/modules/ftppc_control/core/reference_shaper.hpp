// Commanded (mu, alpha, beta) -> x1d, x1d', x1d'' through a critically damped
// second-order filter x'' = w^2 (r - x) - 2 w x' per axis. Starts at the command
// with zero rate, so a constant command gives x1d' = x1d'' = 0.
#pragma once

#include "math3.hpp"

namespace ftppc {

struct ReferenceOutput {
	Vec3f x1d_rad;
	Vec3f x1d_dot_radps;
	Vec3f x1d_ddot_radps2;
};

class ReferenceShaper {
public:
	void setOmega(float omega_radps) { _omega = omega_radps; }
	void reset() { _initialised = false; }
	void update(const Vec3f &command_rad, float dt_s, ReferenceOutput &out);

private:
	float _omega{8.f};
	bool _initialised{false};
	Vec3f _x, _v;
};

}  // namespace ftppc
