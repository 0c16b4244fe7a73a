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

#include "airframe_model.hpp"

namespace ftppc
{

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

namespace
{

Vec3f f1From(float smu, float cmu, float sg, float cg, float cb, float tb, float d1, float d2)
{
	return {d1 *(sg + cg *smu * tb) + d2 *cmu * tb,
		-(d1 *cg * smu + d2 * cmu) / cb,
		d1 *cg *cmu - d2 * smu};
}

Mat3f g1From(float sa, float ca, float cb, float tb)
{
	const float icb = 1.f / cb;
	return Mat3f::fromRows({ca * icb, 0.f, sa * icb}, {-ca * tb, 1.f, -sa * tb}, {sa, 0.f, -ca});
}

}  // namespace

// tan(b) as sin/cos: libm's tanf costs several times a sine on the per-step path.
Vec3f AirframeModel::f1(const FlightState &s) const
{
	const float cb = std::cos(s.x1_rad.z);
	return f1From(std::sin(s.x1_rad.x), std::cos(s.x1_rad.x), std::sin(s.gamma_rad), std::cos(s.gamma_rad), cb,
		      std::sin(s.x1_rad.z) / cb, s.chi_dot_radps, s.gamma_dot_radps);
}

Mat3f AirframeModel::g1(const Vec3f &x1_rad)
{
	const float cb = std::cos(x1_rad.z);
	return g1From(std::sin(x1_rad.y), std::cos(x1_rad.y), cb, std::sin(x1_rad.z) / cb);
}

void AirframeModel::kinematics(const FlightState &s, Vec3f &f1_out, Mat3f &g1_out) const
{
	const float cb = std::cos(s.x1_rad.z);
	const float tb = std::sin(s.x1_rad.z) / cb;
	f1_out = f1From(std::sin(s.x1_rad.x), std::cos(s.x1_rad.x), std::sin(s.gamma_rad), std::cos(s.gamma_rad), cb, tb,
			s.chi_dot_radps, s.gamma_dot_radps);
	g1_out = g1From(std::sin(s.x1_rad.y), std::cos(s.x1_rad.y), cb, tb);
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
	return {_c[0] *q *r + _c[1] *p *q + qsb *(_c[2] * cl + _c[3] * cn),
		_c[4] *p *r - _c[5] *(p * p - r * r) + _c[6] *qsc * cm,
		_c[7] *p *q - _c[1] *q *r + qsb *(_c[3] * cl + _c[8] * cn)};
}

Mat3f AirframeModel::g1TimesG2(const Mat3f &g1, const Mat3f &g2)
{
	Mat3f p;

	for (int i = 0; i < 3; i++) {
		p.m[i][0] = g1.m[i][0] * g2.m[0][0] + g1.m[i][2] * g2.m[2][0];
		p.m[i][1] = g1.m[i][1] * g2.m[1][1];
		p.m[i][2] = g1.m[i][0] * g2.m[0][2] + g1.m[i][2] * g2.m[2][2];
	}

	return p;
}

Mat3f AirframeModel::g2(const FlightState &s) const
{
	const float v = s.airspeed_mps > 1.f ? s.airspeed_mps : 1.f;
	const float qs = 0.5f * s.air_density_kgpm3 * v * v * _p.wing_area_m2;
	const float bs = _p.span_m;
	return Mat3f::fromRows(
	{qs *bs * (_c[2] * _p.clda + _c[3] * _p.cnda), 0.f, qs *bs * (_c[2] * _p.cldr + _c[3] * _p.cndr)},
	{0.f, qs *_c[6] * _p.chord_m * _p.cmde, 0.f},
	{qs *bs * (_c[3] * _p.clda + _c[8] * _p.cnda), 0.f, qs *bs * (_c[3] * _p.cldr + _c[8] * _p.cndr)});
}

}  // namespace ftppc
