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

// Fixed-size 3-vectors, 3x3 matrices and quaternions in float: header-only, no heap,
// no exceptions. Written for this project in the spirit of PX4's matrix library.
#pragma once

#include <cmath>

namespace ftppc
{

struct Vec3f {
	float x{0.f}, y{0.f}, z{0.f};

	constexpr Vec3f() = default;
	constexpr Vec3f(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}

	float &operator()(int i) { return i == 0 ? x : (i == 1 ? y : z); }
	float operator()(int i) const { return i == 0 ? x : (i == 1 ? y : z); }
	float &operator[](int i) { return (*this)(i); }
	float operator[](int i) const { return (*this)(i); }

	Vec3f operator+(const Vec3f &o) const { return {x + o.x, y + o.y, z + o.z}; }
	Vec3f operator-(const Vec3f &o) const { return {x - o.x, y - o.y, z - o.z}; }
	Vec3f operator-() const { return {-x, -y, -z}; }
	Vec3f operator*(float k) const { return {x * k, y * k, z * k}; }
	Vec3f operator/(float k) const { return {x / k, y / k, z / k}; }
	Vec3f &operator+=(const Vec3f &o) { x += o.x; y += o.y; z += o.z; return *this; }
	Vec3f &operator-=(const Vec3f &o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
	Vec3f &operator*=(float k) { x *= k; y *= k; z *= k; return *this; }

	float dot(const Vec3f &o) const { return x * o.x + y * o.y + z * o.z; }
	Vec3f cross(const Vec3f &o) const { return {y *o.z - z * o.y, z *o.x - x * o.z, x *o.y - y * o.x}; }
	float norm() const { return std::sqrt(dot(*this)); }
	// Element-wise product (diagonal matrix times vector).
	Vec3f emult(const Vec3f &o) const { return {x * o.x, y * o.y, z * o.z}; }
	Vec3f edivide(const Vec3f &o) const { return {x / o.x, y / o.y, z / o.z}; }
	// x - x is 0 for a finite x and NaN for an infinite or NaN one: one test, no branches.
	bool isFinite() const { return !std::isnan((x - x) + (y - y) + (z - z)); }
};

inline Vec3f operator*(float k, const Vec3f &v) { return v * k; }

// Row-major 3x3 matrix.
struct Mat3f {
	float m[3][3] {{0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}};

	static Mat3f identity()
	{
		Mat3f r;
		r.m[0][0] = r.m[1][1] = r.m[2][2] = 1.f;
		return r;
	}
	static Mat3f diag(const Vec3f &d)
	{
		Mat3f r;
		r.m[0][0] = d.x; r.m[1][1] = d.y; r.m[2][2] = d.z;
		return r;
	}
	static Mat3f fromRows(const Vec3f &r0, const Vec3f &r1, const Vec3f &r2)
	{
		Mat3f r;

		for (int j = 0; j < 3; j++) { r.m[0][j] = r0(j); r.m[1][j] = r1(j); r.m[2][j] = r2(j); }

		return r;
	}

	float &operator()(int i, int j) { return m[i][j]; }
	float operator()(int i, int j) const { return m[i][j]; }

	Vec3f row(int i) const { return {m[i][0], m[i][1], m[i][2]}; }

	Vec3f operator*(const Vec3f &v) const
	{
		return {m[0][0] *v.x + m[0][1] *v.y + m[0][2] *v.z,
			m[1][0] *v.x + m[1][1] *v.y + m[1][2] *v.z,
			m[2][0] *v.x + m[2][1] *v.y + m[2][2] *v.z};
	}
	Mat3f operator*(const Mat3f &o) const
	{
		Mat3f r;

		for (int i = 0; i < 3; i++) {
			for (int j = 0; j < 3; j++) {
				r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
			}
		}

		return r;
	}
	Mat3f operator+(const Mat3f &o) const
	{
		Mat3f r;

		for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { r.m[i][j] = m[i][j] + o.m[i][j]; } }

		return r;
	}
	Mat3f operator*(float k) const
	{
		Mat3f r;

		for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { r.m[i][j] = m[i][j] * k; } }

		return r;
	}
	Mat3f transpose() const
	{
		Mat3f r;

		for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { r.m[i][j] = m[j][i]; } }

		return r;
	}
	// diag(d) * this: scales row i by d(i).
	Mat3f scaleRows(const Vec3f &d) const
	{
		Mat3f r;

		for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { r.m[i][j] = m[i][j] * d(i); } }

		return r;
	}
	float determinant() const
	{
		return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
		       - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
		       + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
	}
	// Inverse by the adjugate. Returns false (and leaves out untouched) when the matrix is
	// singular relative to its own scale, so callers can keep their last good value.
	bool inverse(Mat3f &out) const
	{
		float scale = 0.f;

		for (int i = 0; i < 3; i++) {
			for (int j = 0; j < 3; j++) {
				const float a = std::fabs(m[i][j]);
				scale = a > scale ? a : scale;
			}
		}

		const float det = determinant();

		if (!(scale > 0.f) || !std::isfinite(det) || std::fabs(det) <= 1e-12f * scale * scale * scale) {
			return false;
		}

		const float inv = 1.f / det;
		Mat3f r;
		r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * inv;
		r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv;
		r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv;
		r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * inv;
		r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv;
		r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv;
		r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * inv;
		r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv;
		r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv;
		out = r;
		return true;
	}
	bool isFinite() const
	{
		for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { if (!std::isfinite(m[i][j])) { return false; } } }

		return true;
	}
};

// Hamilton quaternion, w first. As an attitude it rotates body vectors into NED
// (PX4 vehicle_attitude.q convention).
struct Quatf {
	float w{1.f}, x{0.f}, y{0.f}, z{0.f};

	constexpr Quatf() = default;
	constexpr Quatf(float w_, float x_, float y_, float z_) : w(w_), x(x_), y(y_), z(z_) {}

	Quatf operator*(const Quatf &o) const
	{
		return {w *o.w - x *o.x - y *o.y - z * o.z,
			w *o.x + x *o.w + y *o.z - z * o.y,
			w *o.y - x *o.z + y *o.w + z * o.x,
			w *o.z + x *o.y - y *o.x + z * o.w};
	}
	float norm() const { return std::sqrt(w * w + x * x + y * y + z * z); }
	Quatf normalized() const
	{
		const float n = norm();

		if (!(n > 0.f)) { return {}; }

		return {w / n, x / n, y / n, z / n};
	}
	Quatf conjugate() const { return {w, -x, -y, -z}; }

	// Rotation matrix R such that v_ned = R v_body (normalises first).
	Mat3f toDcm() const
	{
		const Quatf q = normalized();
		const float ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
		Mat3f r;
		r.m[0][0] = ww + xx - yy - zz;
		r.m[0][1] = 2.f * (q.x * q.y - q.w * q.z);
		r.m[0][2] = 2.f * (q.x * q.z + q.w * q.y);
		r.m[1][0] = 2.f * (q.x * q.y + q.w * q.z);
		r.m[1][1] = ww - xx + yy - zz;
		r.m[1][2] = 2.f * (q.y * q.z - q.w * q.x);
		r.m[2][0] = 2.f * (q.x * q.z - q.w * q.y);
		r.m[2][1] = 2.f * (q.y * q.z + q.w * q.x);
		r.m[2][2] = ww - xx - yy + zz;
		return r;
	}

	// From a proper rotation matrix (Shepperd's method, stable for every attitude).
	static Quatf fromDcm(const Mat3f &r)
	{
		const float tr = r.m[0][0] + r.m[1][1] + r.m[2][2];
		Quatf q;

		if (tr > 0.f) {
			const float s = 2.f * std::sqrt(tr + 1.f);
			q = {0.25f * s, (r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s, (r.m[1][0] - r.m[0][1]) / s};

		} else if (r.m[0][0] > r.m[1][1] && r.m[0][0] > r.m[2][2]) {
			const float s = 2.f * std::sqrt(1.f + r.m[0][0] - r.m[1][1] - r.m[2][2]);
			q = {(r.m[2][1] - r.m[1][2]) / s, 0.25f * s, (r.m[0][1] + r.m[1][0]) / s, (r.m[0][2] + r.m[2][0]) / s};

		} else if (r.m[1][1] > r.m[2][2]) {
			const float s = 2.f * std::sqrt(1.f + r.m[1][1] - r.m[0][0] - r.m[2][2]);
			q = {(r.m[0][2] - r.m[2][0]) / s, (r.m[0][1] + r.m[1][0]) / s, 0.25f * s, (r.m[1][2] + r.m[2][1]) / s};

		} else {
			const float s = 2.f * std::sqrt(1.f + r.m[2][2] - r.m[0][0] - r.m[1][1]);
			q = {(r.m[1][0] - r.m[0][1]) / s, (r.m[0][2] + r.m[2][0]) / s, (r.m[1][2] + r.m[2][1]) / s, 0.25f * s};
		}

		return q.normalized();
	}

	// Body-to-NED attitude from 3-2-1 Euler angles (yaw psi, pitch theta, roll phi).
	static Quatf fromEuler(float phi, float theta, float psi)
	{
		const float cr = std::cos(0.5f * phi), sr = std::sin(0.5f * phi);
		const float cp = std::cos(0.5f * theta), sp = std::sin(0.5f * theta);
		const float cy = std::cos(0.5f * psi), sy = std::sin(0.5f * psi);
		return {cr *cp *cy + sr *sp * sy, sr *cp *cy - cr *sp * sy,
			cr *sp *cy + sr *cp * sy, cr *cp *sy - sr *sp * cy};
	}
};

constexpr float kPi = 3.14159265358979f;
constexpr float kDegToRad = kPi / 180.f;
constexpr float kRadToDeg = 180.f / kPi;

// Two selects the compiler maps to min/max instructions; a NaN v comes out as NaN.
inline float clampf(float v, float lo, float hi)
{
	const float a = v < lo ? lo : v;
	return a > hi ? hi : a;
}

// 3-2-1 Euler angles (roll phi, pitch theta, yaw psi) of a body-to-NED quaternion: the
// inverse of Quatf::fromEuler, pitch kept in [-pi/2, pi/2].
struct Euler321 {
	float roll_rad{0.f};
	float pitch_rad{0.f};
	float yaw_rad{0.f};
};

inline Euler321 eulerFromQuat(const Quatf &q_body_to_ned)
{
	const Mat3f r = q_body_to_ned.toDcm();
	Euler321 e;
	e.roll_rad = std::atan2(r.m[2][1], r.m[2][2]);
	e.pitch_rad = std::asin(clampf(-r.m[2][0], -1.f, 1.f));
	e.yaw_rad = std::atan2(r.m[1][0], r.m[0][0]);
	return e;
}

// Frame-from-NED rotation (passive) for 3-2-1 Euler angles: C = Rx(phi) Ry(theta) Rz(psi).
inline Mat3f frameFromNedEuler(float phi, float theta, float psi)
{
	const float cph = std::cos(phi), sph = std::sin(phi);
	const float cth = std::cos(theta), sth = std::sin(theta);
	const float cps = std::cos(psi), sps = std::sin(psi);
	Mat3f c;
	c.m[0][0] = cth * cps;
	c.m[0][1] = cth * sps;
	c.m[0][2] = -sth;
	c.m[1][0] = sph * sth * cps - cph * sps;
	c.m[1][1] = sph * sth * sps + cph * cps;
	c.m[1][2] = sph * cth;
	c.m[2][0] = cph * sth * cps + sph * sps;
	c.m[2][1] = cph * sth * sps - sph * cps;
	c.m[2][2] = cph * cth;
	return c;
}

}  // namespace ftppc
