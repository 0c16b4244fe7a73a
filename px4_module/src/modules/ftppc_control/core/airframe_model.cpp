#include "airframe_model.hpp"

namespace ftppc {

void AirframeModel::setParams(const AirframeParams &p)
{
	_p = p;
	const float jx = p.jx_kgm2, jy = p.jy_kgm2, jz = p.jz_kgm2, jxz = p.jxz_kgm2;
	const float g = jx * jz - jxz * jxz;
	_c[0] = ((jy - jz) * jz - jxz * jxz) / g;
	_c[1] = (jx - jy + jz) * jxz / g;
	_c[2] = jz / g;
	_c[3] = jxz / g;
	_c[4] = (jz - jx) / jy;
	_c[5] = jxz / jy;
	_c[6] = 1.f / jy;
	_c[7] = (jx * (jx - jy) + jxz * jxz) / g;
	_c[8] = jx / g;
}

Vec3f AirframeModel::f1(const FlightState &s) const
{
	const float mu = s.x1_rad.x, b = s.x1_rad.z;
	const float d1 = s.chi_dot_radps, d2 = s.gamma_dot_radps;
	const float smu = std::sin(mu), cmu = std::cos(mu);
	const float sg = std::sin(s.gamma_rad), cg = std::cos(s.gamma_rad);
	const float cb = std::cos(b), tb = std::tan(b);
	return {d1 * (sg + cg * smu * tb) + d2 * cmu * tb,
		-(d1 * cg * smu + d2 * cmu) / cb,
		d1 * cg * cmu - d2 * smu};
}

Mat3f AirframeModel::g1(const Vec3f &x1_rad)
{
	const float a = x1_rad.y, b = x1_rad.z;
	const float ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), tb = std::tan(b);
	return Mat3f::fromRows({ca / cb, 0.f, sa / cb}, {-ca * tb, 1.f, -sa * tb}, {sa, 0.f, -ca});
}

Vec3f AirframeModel::f2(const FlightState &s) const
{
	const float a = s.x1_rad.y, b = s.x1_rad.z;
	const float p = s.x2_radps.x, q = s.x2_radps.y, r = s.x2_radps.z;
	const float v = s.airspeed_mps > 1.f ? s.airspeed_mps : 1.f;
	const float qbar = 0.5f * s.air_density_kgpm3 * v * v;
	const float bi2v = _p.span_m / (2.f * v), ci2v = _p.chord_m / (2.f * v);
	const float cl = _p.cl0 + _p.clb * b + _p.clp * bi2v * p + _p.clr * bi2v * r;
	const float cn = _p.cn0 + _p.cnb * b + _p.cnp * bi2v * p + _p.cnr * bi2v * r;
	const float cm = _p.cm0 + _p.cma * a + _p.cmq * ci2v * q;
	const float qsb = qbar * _p.wing_area_m2 * _p.span_m;
	const float qsc = qbar * _p.wing_area_m2 * _p.chord_m;
	return {_c[0] * q * r + _c[1] * p * q + qsb * (_c[2] * cl + _c[3] * cn),
		_c[4] * p * r - _c[5] * (p * p - r * r) + _c[6] * qsc * cm,
		_c[7] * p * q - _c[1] * q * r + qsb * (_c[3] * cl + _c[8] * cn)};
}

Mat3f AirframeModel::g2(const FlightState &s) const
{
	const float v = s.airspeed_mps > 1.f ? s.airspeed_mps : 1.f;
	const float qs = 0.5f * s.air_density_kgpm3 * v * v * _p.wing_area_m2;
	const float bs = _p.span_m;
	return Mat3f::fromRows(
		{qs * bs * (_c[2] * _p.clda + _c[3] * _p.cnda), 0.f, qs * bs * (_c[2] * _p.cldr + _c[3] * _p.cndr)},
		{0.f, qs * _c[6] * _p.chord_m * _p.cmde, 0.f},
		{qs * bs * (_c[3] * _p.clda + _c[8] * _p.cnda), 0.f, qs * bs * (_c[3] * _p.cldr + _c[8] * _p.cndr)});
}

}  // namespace ftppc
