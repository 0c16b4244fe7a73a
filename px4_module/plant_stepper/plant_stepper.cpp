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


// The plant stepper (plant_stepper.h). The arithmetic is the harness's Python one, operation
// for operation (built with -ffp-contract=off, no fast-math; libm's functions where Python's
// math module calls them): the logs of a run stay the same to the bit whichever way it is
// flown, and the noise is CPython's random.Random.gauss on its own Mersenne Twister state.

#include "plant_stepper.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <new>

#include <ftppc/mavlink.h>

#include "links.hpp"

namespace
{

// JSBSim's members, taken from the jsbsim module's library by their (Itanium ABI) names: a
// non-virtual member is a function of the object's address.
using GetDouble = double (*)(const void *node);
using SetDouble = bool (*)(void *node, double value);
using RunFdm = bool (*)(void *fdm);
using SimTime = double (*)(const void *fdm);

constexpr char kGetDouble[] = "_ZNK14SGPropertyNode14getDoubleValueEv";   // SGPropertyNode::getDoubleValue() const
constexpr char kSetDouble[] = "_ZN14SGPropertyNode14setDoubleValueEd";    // SGPropertyNode::setDoubleValue(double)
constexpr char kRun[] = "_ZN6JSBSim9FGFDMExec3RunEv";                     // JSBSim::FGFDMExec::Run()
constexpr char kSimTime[] = "_ZNK6JSBSim9FGFDMExec10GetSimTimeEv";        // JSBSim::FGFDMExec::GetSimTime() const

// ISA (ICAO Doc 7488) troposphere, the model PX4's baro altitude uses.
constexpr double kIsaP0Pa = 101325.0;
constexpr double kIsaT0K = 288.15;
constexpr double kIsaLapseKpm = 0.0065;
constexpr double kIsaRJpkgk = 287.05287;
constexpr double kIsaRho0Kgpm3 = 1.225;
constexpr double kCelsiusZeroK = 273.15;

// HIL_SENSOR.fields_updated: every field is new in every sample.
constexpr uint32_t kFieldsAll = HIL_SENSOR_UPDATED_XACC | HIL_SENSOR_UPDATED_YACC | HIL_SENSOR_UPDATED_ZACC
				| HIL_SENSOR_UPDATED_XGYRO | HIL_SENSOR_UPDATED_YGYRO | HIL_SENSOR_UPDATED_ZGYRO
				| HIL_SENSOR_UPDATED_XMAG | HIL_SENSOR_UPDATED_YMAG | HIL_SENSOR_UPDATED_ZMAG
				| HIL_SENSOR_UPDATED_ABS_PRESSURE | HIL_SENSOR_UPDATED_DIFF_PRESSURE
				| HIL_SENSOR_UPDATED_PRESSURE_ALT | HIL_SENSOR_UPDATED_TEMPERATURE;
constexpr uint8_t kGpsFix3d = GPS_FIX_TYPE_3D_FIX;
constexpr int kInt16Max = 32767;
constexpr int kUint16Max = 65535;

// Python's math.radians / math.degrees factors.
constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;

constexpr size_t kHeaderLen = MAVLINK_NUM_HEADER_BYTES;   // magic .. msgid
constexpr size_t kCrcLen = MAVLINK_NUM_CHECKSUM_BYTES;
constexpr size_t kSignatureLen = MAVLINK_SIGNATURE_BLOCK_LEN;
constexpr size_t kMaxFrame = kHeaderLen + MAVLINK_MAX_PAYLOAD_LEN + kCrcLen + kSignatureLen;
constexpr size_t kAnswerCapacity = 64 * 1024;   // ftppc_sitl's send buffer
constexpr size_t kMaxPending = 32;              // decoded frames an answer may hold beyond its step's
constexpr size_t kStepFramesCapacity = 5 * kMaxFrame;

// Indices into the flat state (FTC_STEPPER_STATE_SIZE, PlantState's field order).
enum StateIndex : size_t {
	kTime = 0, kQw = 1, kQx, kQy, kQz, kP = 5, kQ, kR, kVn = 8, kVe, kVd, kFx = 11, kFy, kFz,
	kLat = 14, kLon, kAlt, kVt = 17, kAlpha, kBeta, kGamma, kPhi = 21, kTheta, kPsi,
	kDa = 24, kDe, kDr, kThrottle = 27, kPressure = 28, kTemperature, kDensity, kQbar,
	kWindN = 32, kWindE, kWindD, kU = 35, kV, kW, kUdot = 38, kVdot, kWdot,
};
static_assert(kWdot + 1 == FTC_STEPPER_STATE_SIZE, "the flat state is PlantState's fields");

// State nodes, in _STATE_PROPS order.
enum NodeIndex : size_t {
	nTime = 0, nPhi, nTheta, nPsi, nP, nQ, nR, nVn, nVe, nVd, nFx, nFy, nFz, nMass, nUdot, nVdot, nWdot,
	nU, nV, nW, nLat, nLon, nH, nVt, nAlpha, nBeta, nGamma, nDa, nDe, nDr, nThr, nPressure, nTemperature,
	nRho, nQbar, nWindN, nWindE, nWindD,
};
static_assert(nWindD + 1 == FTC_STEPPER_STATE_NODES, "one node per _STATE_PROPS entry");

// CPython's random.Random: MT19937 (genrand_uint32), random() = genrand_res53, gauss() =
// its Box-Muller with the second value kept for the next call.
class PythonRandom
{
public:
	void set(const uint32_t *state, uint32_t index, bool gauss_next_valid, double gauss_next)
	{
		std::memcpy(_mt, state, sizeof(_mt));
		_index = index;
		_has_next = gauss_next_valid;
		_next = gauss_next;
	}

	double gauss(double mu, double sigma)
	{
		double z;

		if (_has_next) {
			z = _next;
			_has_next = false;

		} else {
			const double x2pi = random() * (2.0 * M_PI);
			const double g2rad = std::sqrt(-2.0 * std::log(1.0 - random()));
			z = std::cos(x2pi) * g2rad;
			_next = std::sin(x2pi) * g2rad;
			_has_next = true;
		}

		return mu + z * sigma;
	}

private:
	static constexpr int kN = FTC_STEPPER_MT_WORDS;
	static constexpr int kM = 397;

	uint32_t next()
	{
		if (_index >= kN) {
			for (int kk = 0; kk < kN; ++kk) {
				const uint32_t y = (_mt[kk] & 0x80000000u) | (_mt[(kk + 1) % kN] & 0x7fffffffu);
				_mt[kk] = _mt[(kk + kM) % kN] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
			}

			_index = 0;
		}

		uint32_t y = _mt[_index++];
		y ^= (y >> 11);
		y ^= (y << 7) & 0x9d2c5680u;
		y ^= (y << 15) & 0xefc60000u;
		y ^= (y >> 18);
		return y;
	}

	double random()
	{
		const uint32_t a = next() >> 5;
		const uint32_t b = next() >> 6;
		return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
	}

	uint32_t _mt[kN] {};
	uint32_t _index{kN};
	bool _has_next{false};
	double _next{0.0};
};

// Python's round() of a float (half to even, the FE_TONEAREST default), clamped as the
// sensor model clamps.
int16_t i16(double v)
{
	const double r = std::nearbyint(v);
	return (-kInt16Max <= r && r <= kInt16Max) ? static_cast<int16_t>(r) : (r > 0 ? kInt16Max : -kInt16Max);
}

uint16_t u16(double v)
{
	const double r = std::nearbyint(v);
	return (0 <= r && r < kUint16Max) ? static_cast<uint16_t>(r) : (r < 0 ? 0 : kUint16Max - 1);
}

int32_t i32(double v)
{
	return static_cast<int32_t>(std::nearbyint(v));
}

// Python's float % for a positive modulus.
double pyMod(double x, double m)
{
	double mod = std::fmod(x, m);

	if (mod != 0.0) {
		if ((m < 0) != (mod < 0)) {
			mod += m;
		}

	} else {
		mod = std::copysign(0.0, m);
	}

	return mod;
}

// Python's math.hypot (CPython's vector_norm for two coordinates: an error-free sum of the
// squares, then one correction of the root).
struct DoubleLength {
	double hi;
	double lo;
};

DoubleLength fastSum(double a, double b)
{
	const double x = a + b;
	return {x, (a - x) + b};
}

DoubleLength exactProduct(double x, double y)
{
	const double z = x * y;
	return {z, std::fma(x, y, -z)};
}

double pyHypot(double x, double y)
{
	const double vec[2] {std::fabs(x), std::fabs(y)};
	const bool found_nan = std::isnan(vec[0]) || std::isnan(vec[1]);
	double max = 0.0;

	for (double v : vec) {
		if (v > max) {
			max = v;
		}
	}

	if (std::isinf(max)) {
		return max;
	}

	if (found_nan) {
		return NAN;
	}

	if (max == 0.0) {
		return max;
	}

	int max_e;
	std::frexp(max, &max_e);

	if (max_e < -1023) {   // subnormal magnitudes: far below anything a plant reads
		return std::hypot(x, y);
	}

	const double scale = std::ldexp(1.0, -max_e);
	double csum = 1.0, frac1 = 0.0, frac2 = 0.0;

	for (double v : vec) {
		const double s = v * scale;
		const DoubleLength pr = exactProduct(s, s);
		const DoubleLength sm = fastSum(csum, pr.hi);
		csum = sm.hi;
		frac1 += pr.lo;
		frac2 += sm.lo;
	}

	double h = std::sqrt(csum - 1.0 + (frac1 + frac2));
	const DoubleLength pr = exactProduct(-h, h);
	const DoubleLength sm = fastSum(csum, pr.hi);
	csum = sm.hi;
	frac1 += pr.lo;
	frac2 += sm.lo;
	const double d = csum - 1.0 + (frac1 + frac2);
	h += d / (2.0 * h);
	return h / scale;
}

struct Decoded {
	uint32_t msg_id;
	uint8_t payload[MAVLINK_MAX_PAYLOAD_LEN];
};

}  // namespace

struct ftc_plant_stepper {
	GetDouble get_double{nullptr};
	SetDouble set_double{nullptr};
	RunFdm run{nullptr};
	SimTime sim_time{nullptr};
	ftc_stepper_config config{};
	double isa_exponent{0.0};
	double mg_per_mps2{0.0};
	PythonRandom rng;
	uint64_t sent_steps{0};
	uint8_t seq{0};
	size_t rows{0};
	ftppc_sitl::MavlinkFramer framer;
	double last_state[FTC_STEPPER_STATE_SIZE] {};
	uint8_t frames[kStepFramesCapacity] {};
	uint8_t answer[kAnswerCapacity] {};
	// An answer's frames after its step's HIL_ACTUATOR_CONTROLS belong to the next step.
	Decoded pending[kMaxPending] {};
	size_t pending_count{0};
	size_t pending_first{0};

	double node(size_t i) const { return get_double(config.state_nodes[i]); }

	int read(double *st)
	{
		const double ft = config.ft_m;
		const double phi = node(nPhi), theta = node(nTheta), psi = node(nPsi);
		const double hp = 0.5 * phi, ht = 0.5 * theta, hs = 0.5 * psi;
		const double cp = std::cos(hp), sp = std::sin(hp), ct = std::cos(ht), st_ = std::sin(ht);
		const double cs = std::cos(hs), ss = std::sin(hs);
		double qw = cp * ct * cs + sp * st_ * ss, qx = sp * ct * cs - cp * st_ * ss;
		double qy = cp * st_ * cs + sp * ct * ss, qz = cp * ct * ss - sp * st_ * cs;

		if (qw < 0.0) {   // psi comes in 0..2 pi; the quaternion stays in the w >= 0 hemisphere
			qw = -qw;
			qx = -qx;
			qy = -qy;
			qz = -qz;
		}

		// JSBSim's total body force leaves weight out: what an accelerometer at the CG reads.
		const double k = ft / node(nMass);
		const double psf = config.psf_pa;
		st[kTime] = node(nTime);
		st[kQw] = qw;
		st[kQx] = qx;
		st[kQy] = qy;
		st[kQz] = qz;
		st[kP] = node(nP);
		st[kQ] = node(nQ);
		st[kR] = node(nR);
		st[kVn] = node(nVn) * ft;
		st[kVe] = node(nVe) * ft;
		st[kVd] = node(nVd) * ft;
		st[kFx] = node(nFx) * k;
		st[kFy] = node(nFy) * k;
		st[kFz] = node(nFz) * k;
		st[kLat] = node(nLat);
		st[kLon] = node(nLon);
		st[kAlt] = node(nH);
		st[kVt] = node(nVt) * ft;
		st[kAlpha] = node(nAlpha);
		st[kBeta] = node(nBeta);
		st[kGamma] = node(nGamma);
		st[kPhi] = phi;
		st[kTheta] = theta;
		st[kPsi] = psi;
		st[kDa] = node(nDa);
		st[kDe] = node(nDe);
		st[kDr] = node(nDr);
		st[kThrottle] = node(nThr);
		st[kPressure] = node(nPressure) * psf;
		st[kTemperature] = node(nTemperature) * config.rankine_k;
		st[kDensity] = node(nRho) * config.slugft3_kgpm3;
		st[kQbar] = node(nQbar) * psf;
		st[kWindN] = node(nWindN) * ft;
		st[kWindE] = node(nWindE) * ft;
		st[kWindD] = node(nWindD) * ft;
		st[kU] = node(nU) * ft;
		st[kV] = node(nV) * ft;
		st[kW] = node(nW) * ft;
		st[kUdot] = node(nUdot) * ft;
		st[kVdot] = node(nVdot) * ft;
		st[kWdot] = node(nWdot) * ft;
		return diverged(st);
	}

	// One isfinite on a sum: a NaN or infinity anywhere makes the sum non-finite.
	static int diverged(const double *st)
	{
		if (!std::isfinite(st[kAlt] + st[kVt] + st[kAlpha] + st[kBeta] + st[kP] + st[kQ] + st[kR])) {
			return FTC_STEPPER_NON_FINITE;
		}

		return st[kAlt] <= 0.0 ? FTC_STEPPER_CRASHED : FTC_STEPPER_OK;
	}

	uint8_t *frame(uint8_t *at, uint32_t msg_id, const void *payload, uint8_t len, uint8_t crc_extra)
	{
		at[0] = MAVLINK_STX;
		at[1] = len;
		at[2] = 0;
		at[3] = 0;
		at[4] = seq++;
		at[5] = config.system_id;
		at[6] = config.component_id;
		at[7] = msg_id & 0xFF;
		at[8] = (msg_id >> 8) & 0xFF;
		at[9] = (msg_id >> 16) & 0xFF;
		std::memcpy(at + kHeaderLen, payload, len);
		uint16_t crc = crc_calculate(at + 1, static_cast<uint16_t>(kHeaderLen - 1 + len));
		crc_accumulate(crc_extra, &crc);
		at[kHeaderLen + len] = crc & 0xFF;
		at[kHeaderLen + len + 1] = crc >> 8;
		return at + kHeaderLen + len + kCrcLen;
	}

	// The sensor model: what PX4 reads from a simulator, computed from one state.
	void hilStateQuaternion(const double *st, uint64_t t, mavlink_hil_state_quaternion_t &m) const
	{
		const double to_mg = mg_per_mps2;
		m.time_usec = t;
		m.attitude_quaternion[0] = static_cast<float>(st[kQw]);
		m.attitude_quaternion[1] = static_cast<float>(st[kQx]);
		m.attitude_quaternion[2] = static_cast<float>(st[kQy]);
		m.attitude_quaternion[3] = static_cast<float>(st[kQz]);
		m.rollspeed = static_cast<float>(st[kP]);
		m.pitchspeed = static_cast<float>(st[kQ]);
		m.yawspeed = static_cast<float>(st[kR]);
		m.lat = i32(st[kLat] * 1e7);
		m.lon = i32(st[kLon] * 1e7);
		m.alt = i32(st[kAlt] * 1000.0);
		m.vx = i16(st[kVn] * 100.0);
		m.vy = i16(st[kVe] * 100.0);
		m.vz = i16(st[kVd] * 100.0);
		// Equivalent airspeed (what a pitot calibrated at sea level shows at these speeds).
		const double rho = st[kDensity];
		const double ias = st[kVt] * std::sqrt((0.0 > rho ? 0.0 : rho) / kIsaRho0Kgpm3);
		m.ind_airspeed = u16(ias * 100.0);
		m.true_airspeed = u16(st[kVt] * 100.0);
		m.xacc = i16(st[kFx] * to_mg);
		m.yacc = i16(st[kFy] * to_mg);
		m.zacc = i16(st[kFz] * to_mg);
	}

	void hilSensor(const double *st, uint64_t t, mavlink_hil_sensor_t &m)
	{
		const ftc_stepper_config &c = config;
		// R^T of the body-to-NED quaternion, row by row: v_body = R^T v_ned.
		const double w = st[kQw], x = st[kQx], y = st[kQy], z = st[kQz];
		const double n = w * w + x * x + y * y + z * z;
		const double s = n > 0.0 ? 2.0 / n : 0.0;
		const double m00 = 1.0 - s * (y * y + z * z), m01 = s * (x * y + w * z), m02 = s * (x * z - w * y);
		const double m10 = s * (x * y - w * z), m11 = 1.0 - s * (x * x + z * z), m12 = s * (y * z + w * x);
		const double m20 = s * (x * z + w * y), m21 = s * (y * z - w * x), m22 = 1.0 - s * (x * x + y * y);
		double a = c.mag_field_ned_gauss[0], b = c.mag_field_ned_gauss[1], cc = c.mag_field_ned_gauss[2];
		double mx = m00 * a + m01 * b + m02 * cc, my = m10 * a + m11 * b + m12 * cc, mz = m20 * a + m21 * b + m22 * cc;
		double wx = st[kP], wy = st[kQ], wz = st[kR];
		double fx = st[kFx], fy = st[kFy], fz = st[kFz];
		double p_pa = st[kPressure], qbar_pa = st[kQbar], t_k = st[kTemperature];

		// A gyro measures rotation against inertial space: the Earth's rotation at this latitude added.
		if (c.earth_rate_radps != 0.0) {
			const double lat = st[kLat] * kDegToRad;
			a = c.earth_rate_radps * std::cos(lat);
			b = 0.0;
			cc = -c.earth_rate_radps * std::sin(lat);
			wx += m00 * a + m01 * b + m02 * cc;
			wy += m10 * a + m11 * b + m12 * cc;
			wz += m20 * a + m21 * b + m22 * cc;
		}

		if (c.noise) {
			const double na = c.noise_sd[0], ng = c.noise_sd[1], nm = c.noise_sd[2];
			fx += rng.gauss(0.0, na);
			fy += rng.gauss(0.0, na);
			fz += rng.gauss(0.0, na);
			wx += rng.gauss(0.0, ng);
			wy += rng.gauss(0.0, ng);
			wz += rng.gauss(0.0, ng);
			mx += rng.gauss(0.0, nm);
			my += rng.gauss(0.0, nm);
			mz += rng.gauss(0.0, nm);
			p_pa += rng.gauss(0.0, c.noise_sd[3]);
			qbar_pa += rng.gauss(0.0, c.noise_sd[4]);
			t_k += rng.gauss(0.0, c.noise_sd[5]);
		}

		// Each rate moved half a count away from zero: PX4's truncation of it to an int16 count
		// (2000 deg/s / 32768 each) is then the rounded count, an unbiased reading.
		if (c.gyro_count_radps > 0.0) {
			const double h = 0.5 * c.gyro_count_radps;
			wx += std::copysign(h, wx);
			wy += std::copysign(h, wy);
			wz += std::copysign(h, wz);
		}

		m.time_usec = t;
		m.xacc = static_cast<float>(fx);
		m.yacc = static_cast<float>(fy);
		m.zacc = static_cast<float>(fz);
		m.xgyro = static_cast<float>(wx);
		m.ygyro = static_cast<float>(wy);
		m.zgyro = static_cast<float>(wz);
		m.xmag = static_cast<float>(mx);
		m.ymag = static_cast<float>(my);
		m.zmag = static_cast<float>(mz);
		m.abs_pressure = static_cast<float>(p_pa * 0.01);
		m.diff_pressure = static_cast<float>(qbar_pa * 0.01);
		// ISA troposphere altitude at this static pressure.
		const double ratio = std::pow(p_pa / kIsaP0Pa, isa_exponent);
		m.pressure_alt = static_cast<float>(kIsaT0K / kIsaLapseKpm * (1.0 - ratio));
		m.temperature = static_cast<float>(t_k - kCelsiusZeroK);
		m.fields_updated = kFieldsAll;
		m.id = c.sensor_id;
	}

	void hilGps(const double *st, uint64_t t, mavlink_hil_gps_t &m) const
	{
		const double vn = st[kVn], ve = st[kVe], vd = st[kVd];
		const double ground_mps = pyHypot(vn, ve);
		const double cog_cdeg = pyMod(std::atan2(ve, vn) * kRadToDeg, 360.0) * 100.0;
		m.time_usec = t;
		m.lat = i32(st[kLat] * 1e7);
		m.lon = i32(st[kLon] * 1e7);
		m.alt = i32(st[kAlt] * 1000.0);
		m.eph = config.eph;
		m.epv = config.epv;
		m.vel = u16(ground_mps * 100.0);
		m.vn = i16(vn * 100.0);
		m.ve = i16(ve * 100.0);
		m.vd = i16(vd * 100.0);
		m.cog = static_cast<uint16_t>(u16(cog_cdeg) % 36000);
		m.fix_type = kGpsFix3d;
		m.satellites_visible = config.satellites;
		m.id = config.sensor_id;
		m.yaw = 0;   // not available
	}

	long stepFrames(const double *st, uint64_t k, const double *cmd, uint8_t *out, size_t capacity)
	{
		if (capacity < kStepFramesCapacity) {
			return -1;
		}

		const uint64_t t = ++sent_steps * config.dt_us;
		const bool gps = config.gps_every <= 1 || k % config.gps_every == 0;
		// HIL_SENSOR's noise draws are the only ones: the sensor frame is computed once, up front.
		mavlink_hil_state_quaternion_t hsq{};
		hilStateQuaternion(st, t, hsq);
		mavlink_hil_sensor_t sensor{};
		hilSensor(st, t, sensor);
		mavlink_ftppc_reference_t ref{};
		ref.time_usec = t;
		ref.mu_rad = static_cast<float>(cmd[0]);
		ref.alpha_rad = static_cast<float>(cmd[1]);
		ref.beta_rad = static_cast<float>(cmd[2]);
		ref.airspeed_mps = static_cast<float>(cmd[3]);
		uint8_t *at = out;
		at = frame(at, MAVLINK_MSG_ID_HIL_STATE_QUATERNION, &hsq, MAVLINK_MSG_ID_HIL_STATE_QUATERNION_LEN,
			   MAVLINK_MSG_ID_HIL_STATE_QUATERNION_CRC);
		at = frame(at, MAVLINK_MSG_ID_FTPPC_REFERENCE, &ref, MAVLINK_MSG_ID_FTPPC_REFERENCE_LEN,
			   MAVLINK_MSG_ID_FTPPC_REFERENCE_CRC);

		// With no turbulence the total wind is the steady one: it goes out with the GPS only
		// (the autopilot keeps the latest).
		if (config.wind_every_step || gps) {
			const bool total = config.wind_every_step != 0;
			mavlink_wind_cov_t wind{};
			wind.time_usec = t;
			wind.wind_x = static_cast<float>(total ? st[kWindN] : config.steady_wind_ned_mps[0]);
			wind.wind_y = static_cast<float>(total ? st[kWindE] : config.steady_wind_ned_mps[1]);
			wind.wind_z = static_cast<float>(total ? st[kWindD] : config.steady_wind_ned_mps[2]);
			wind.wind_alt = static_cast<float>(st[kAlt]);
			at = frame(at, MAVLINK_MSG_ID_WIND_COV, &wind, MAVLINK_MSG_ID_WIND_COV_LEN, MAVLINK_MSG_ID_WIND_COV_CRC);
		}

		// HIL_GPS after HIL_SENSOR: PX4's simulator stamps a GPS sample with the clock HIL_SENSOR
		// has just moved to the step's time (before it, the sample would be a step early).
		at = frame(at, MAVLINK_MSG_ID_HIL_SENSOR, &sensor, MAVLINK_MSG_ID_HIL_SENSOR_LEN, MAVLINK_MSG_ID_HIL_SENSOR_CRC);

		if (gps) {
			mavlink_hil_gps_t g{};
			hilGps(st, t, g);
			at = frame(at, MAVLINK_MSG_ID_HIL_GPS, &g, MAVLINK_MSG_ID_HIL_GPS_LEN, MAVLINK_MSG_ID_HIL_GPS_CRC);
		}

		return at - out;
	}

	// The frames of an answer this step needs (FTPPC_STATUS, HIL_ACTUATOR_CONTROLS), framed and
	// CRC-checked by the MAVLink library as ftppc_sitl's own links do (payloads zero-extended to
	// their full length); others are skipped.
	bool decode(const uint8_t *buf, size_t n)
	{
		for (size_t i = 0; i < n; ++i) {
			if (!framer.feed(buf[i])) {
				continue;
			}

			const mavlink_message_t &msg = framer.message();

			if (msg.msgid != MAVLINK_MSG_ID_FTPPC_STATUS && msg.msgid != MAVLINK_MSG_ID_HIL_ACTUATOR_CONTROLS) {
				continue;
			}

			if (pending_first + pending_count == kMaxPending) {
				return false;
			}

			Decoded &d = pending[pending_first + pending_count++];
			d.msg_id = msg.msgid;
			std::memcpy(d.payload, _MAV_PAYLOAD(&msg), sizeof(d.payload));
		}

		return true;
	}

	void logRow(size_t k)
	{
		const double *st = last_state;
		double *row = config.log_rows + k * FTC_STEPPER_LOG_COLUMNS;
		const size_t from[FTC_STEPPER_LOG_COLUMNS] {kTime, kQw, kQx, kQy, kQz, kP, kQ, kR, kVn, kVe, kVd,
				kAlpha, kBeta, kGamma, kVt, kAlt, kDa, kDe, kDr, kThrottle, kWindN, kWindE, kWindD
							   };

		for (size_t i = 0; i < FTC_STEPPER_LOG_COLUMNS; ++i) {
			row[i] = st[from[i]];
		}

		rows = k + 1;
	}

	int apply(size_t k, const uint8_t *status, size_t status_size, const uint8_t *actuators, size_t actuators_size)
	{
		logRow(k);
		uint8_t *status_row = config.status_rows + k * MAVLINK_MSG_ID_FTPPC_STATUS_LEN;

		if (status != nullptr) {
			std::memset(status_row, 0, MAVLINK_MSG_ID_FTPPC_STATUS_LEN);
			std::memcpy(status_row, status, status_size < MAVLINK_MSG_ID_FTPPC_STATUS_LEN ? status_size
				    : MAVLINK_MSG_ID_FTPPC_STATUS_LEN);
		}

		config.status_present[k] = status != nullptr;

		if (actuators != nullptr) {
			mavlink_hil_actuator_controls_t a{};
			std::memcpy(&a, actuators, actuators_size < sizeof(a) ? actuators_size : sizeof(a));

			for (size_t i = 0; i < FTC_STEPPER_CONTROL_NODES; ++i) {
				set_double(config.control_nodes[i], static_cast<double>(a.controls[i]));
			}
		}

		try {
			for (uint32_t i = 0; i < config.plant_steps_per_control; ++i) {
				run(config.fdm);
			}

		} catch (...) {
			return FTC_STEPPER_JSBSIM_ERROR;
		}

		return std::isfinite(node(nVt)) ? FTC_STEPPER_OK : FTC_STEPPER_PLANT_DIVERGED;
	}

	// One strict exchange, as the harness's SimLink.exchange: send, then the last FTPPC_STATUS
	// before this step's HIL_ACTUATOR_CONTROLS and that, from what an earlier answer left
	// pending first, then from this answer; what follows it stays pending for the next step.
	int exchangeStep(ftc_stepper_exchange_fn exchange, void *autopilot, long size, const Decoded **status,
			 const Decoded **actuators)
	{
		*status = nullptr;
		*actuators = nullptr;
		const long n = exchange(autopilot, frames, static_cast<size_t>(size), answer, sizeof(answer));

		if (n < 0) {
			return FTC_STEPPER_LINK_ERROR;
		}

		if (takePending(status, actuators)) {
			return FTC_STEPPER_OK;
		}

		// A status an earlier answer left stays valid: it moves to the front before the decode.
		if (*status != nullptr) {
			pending[0] = **status;
			*status = &pending[0];
			pending_first = 1;

		} else {
			pending_first = 0;
		}

		if (!decode(answer, static_cast<size_t>(n))) {
			return FTC_STEPPER_LINK_ERROR;
		}

		return takePending(status, actuators) ? FTC_STEPPER_OK : FTC_STEPPER_LINK_SILENT;
	}

	bool takePending(const Decoded **status, const Decoded **actuators)
	{
		while (pending_count > 0) {
			const Decoded &d = pending[pending_first];
			++pending_first;
			--pending_count;

			if (d.msg_id == MAVLINK_MSG_ID_FTPPC_STATUS) {
				*status = &d;

			} else {
				*actuators = &d;
				return true;
			}
		}

		return false;
	}

	size_t fly(size_t k_from, size_t k_to, ftc_stepper_exchange_fn exchange, void *autopilot, int *event)
	{
		for (size_t k = k_from; k < k_to; ++k) {
			int e = read(last_state);

			if (e != FTC_STEPPER_OK) {
				*event = e;
				return k;
			}

			const long size = stepFrames(last_state, k, config.commands + k * FTC_STEPPER_COMMAND_SIZE, frames,
						     sizeof(frames));
			const Decoded *status = nullptr;
			const Decoded *actuators = nullptr;
			e = exchangeStep(exchange, autopilot, size, &status, &actuators);

			if (e != FTC_STEPPER_OK) {
				*event = e;
				return k;
			}

			e = apply(k, status != nullptr ? status->payload : nullptr, MAVLINK_MSG_ID_FTPPC_STATUS_LEN,
				  actuators->payload, MAVLINK_MSG_ID_HIL_ACTUATOR_CONTROLS_LEN);

			if (e != FTC_STEPPER_OK) {
				*event = e;
				return k;
			}
		}

		*event = FTC_STEPPER_OK;
		return k_to;
	}
};

extern "C" {

	ftc_plant_stepper *ftc_stepper_open(const ftc_stepper_config *config, char *error, size_t error_size)
	{
		void *jsbsim = dlopen(config->jsbsim_library, RTLD_NOW | RTLD_NOLOAD);

		if (jsbsim == nullptr) {
			std::snprintf(error, error_size, "%s is not loaded (import jsbsim first)", config->jsbsim_library);
			return nullptr;
		}

		const char *names[] {kGetDouble, kSetDouble, kRun, kSimTime};
		void *symbols[4] {};

		for (size_t i = 0; i < 4; ++i) {
			symbols[i] = dlsym(jsbsim, names[i]);

			if (symbols[i] == nullptr) {
				std::snprintf(error, error_size, "%s exports no %s", config->jsbsim_library, names[i]);
				dlclose(jsbsim);
				return nullptr;
			}
		}

		dlclose(jsbsim);   // the jsbsim module keeps it loaded

		for (size_t i = 0; i < FTC_STEPPER_STATE_NODES; ++i) {
			if (config->state_nodes[i] == nullptr) {
				std::snprintf(error, error_size, "state node %zu is null", i);
				return nullptr;
			}
		}

		for (size_t i = 0; i < FTC_STEPPER_CONTROL_NODES; ++i) {
			if (config->control_nodes[i] == nullptr) {
				std::snprintf(error, error_size, "control node %zu is null", i);
				return nullptr;
			}
		}

		if (config->fdm == nullptr || (config->steps > 0 && (config->commands == nullptr || config->log_rows == nullptr
					       || config->status_rows == nullptr || config->status_present == nullptr))) {
			std::snprintf(error, error_size, "a null JSBSim executive, command or log array");
			return nullptr;
		}

		ftc_plant_stepper *s = new (std::nothrow) ftc_plant_stepper;

		if (s == nullptr) {
			std::snprintf(error, error_size, "out of memory");
			return nullptr;
		}

		s->get_double = reinterpret_cast<GetDouble>(symbols[0]);
		s->set_double = reinterpret_cast<SetDouble>(symbols[1]);
		s->run = reinterpret_cast<RunFdm>(symbols[2]);
		s->sim_time = reinterpret_cast<SimTime>(symbols[3]);
		s->config = *config;
		s->config.jsbsim_library = nullptr;   // not kept: the caller's string
		s->isa_exponent = kIsaRJpkgk * kIsaLapseKpm / config->g0_mps2;
		s->mg_per_mps2 = 1000.0 / config->g0_mps2;
		s->rng.set(config->mt_state, config->mt_index, config->gauss_next_valid != 0, config->gauss_next);
		return s;
	}

	void ftc_stepper_close(ftc_plant_stepper *stepper)
	{
		delete stepper;
	}

	double ftc_stepper_node_value(const ftc_plant_stepper *stepper, size_t i)
	{
		if (i < FTC_STEPPER_STATE_NODES) {
			return stepper->node(i);
		}

		i -= FTC_STEPPER_STATE_NODES;
		return i < FTC_STEPPER_CONTROL_NODES ? stepper->get_double(stepper->config.control_nodes[i]) : NAN;
	}

	double ftc_stepper_sim_time(const ftc_plant_stepper *stepper)
	{
		return stepper->sim_time(stepper->config.fdm);
	}

	int ftc_stepper_read(ftc_plant_stepper *stepper, double *state)
	{
		const int e = stepper->read(stepper->last_state);
		std::memcpy(state, stepper->last_state, sizeof(stepper->last_state));
		return e;
	}

	void ftc_stepper_last_state(const ftc_plant_stepper *stepper, double *state)
	{
		std::memcpy(state, stepper->last_state, sizeof(stepper->last_state));
	}

	long ftc_stepper_frames(ftc_plant_stepper *stepper, const double *state, uint64_t k, const double *command,
				uint8_t *out, size_t capacity)
	{
		return stepper->stepFrames(state, k, command, out, capacity);
	}

	int ftc_stepper_apply(ftc_plant_stepper *stepper, size_t k, const uint8_t *status, size_t status_size,
			      const uint8_t *actuators, size_t actuators_size)
	{
		if (k >= stepper->config.steps) {
			return FTC_STEPPER_LINK_ERROR;
		}

		return stepper->apply(k, status, status_size, actuators, actuators_size);
	}

	size_t ftc_stepper_fly(ftc_plant_stepper *stepper, size_t k_from, size_t k_to, ftc_stepper_exchange_fn exchange,
			       void *autopilot, int *event)
	{
		return stepper->fly(k_from, k_to < stepper->config.steps ? k_to : stepper->config.steps, exchange, autopilot,
				    event);
	}

	uint64_t ftc_stepper_sent_steps(const ftc_plant_stepper *stepper)
	{
		return stepper->sent_steps;
	}

	size_t ftc_stepper_rows(const ftc_plant_stepper *stepper)
	{
		return stepper->rows;
	}

	uint64_t ftc_stepper_crc_errors(const ftc_plant_stepper *stepper)
	{
		return stepper->framer.badCrcs();
	}

}  // extern "C"
