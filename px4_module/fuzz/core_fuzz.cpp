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

// libFuzzer target: the core's ControlStack::update with arbitrary inputs.
//
// The input is a program of records over one stack, starting in trimmed level flight
// (kTrim below). Each record is a tag byte, then its operands:
//   tag % 4 == 0  set one input field (next byte: field index, see Field) to a raw float
//                 (4 bytes, little-endian: NaN, inf, denormals, anything)
//   tag % 4 == 1  set one parameter (next byte: table index) to a raw float, through
//                 setParam as both shells do, then ControlStack::setParams
//   tag % 4 == 2  run 1 + tag / 4 control steps (1..64) with the current inputs
//   tag % 4 == 3  ControlStack::reset (a shell re-engaging)
// Every step's output must be finite, the surfaces within the surface limit (and their
// normalised form within [-1, 1]), the throttle within [0, 1]. At the end of the input the
// inputs go back to kTrim for kRecoverySteps steps, after which the status must be finite
// again (the shaped reference, the error, the bounds): one bad input may not disable
// control for good. A violation aborts, which libFuzzer reports as a crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "control_stack.hpp"
#include "fuzz_checks.hpp"
#include "param_table.hpp"
#include "stack_params.hpp"

namespace
{

using ftppc::Vec3f;

// Every input of one step, as floats (Measurement, Setpoint, dt).
enum Field : uint8_t {
	kQw, kQx, kQy, kQz,
	kP, kQ, kR,
	kVn, kVe, kVd,
	kAn, kAe, kAd,
	kWn, kWe, kWd,
	kAirspeed, kDensity,
	kSpMu, kSpAlpha, kSpBeta, kSpAirspeed,
	kDt,
	kFieldCount
};

// Level flight at 25 m/s, 3 deg angle of attack, 250 Hz.
constexpr float kTrimPitch_rad = 0.0524f;
const float kTrim[kFieldCount] = {
	0.99966f, 0.f, 0.02619f, 0.f,  // cos/sin of half the pitch
	0.f, 0.f, 0.f,
	25.f, 0.f, 0.f,
	0.f, 0.f, 0.f,
	0.f, 0.f, 0.f,
	25.f, 1.225f,
	0.f, kTrimPitch_rad, 0.f, 25.f,
	0.004f,
};

// Steps of good input after which every status value must be finite again.
constexpr int kRecoverySteps = 10;

[[noreturn]] void violation(const char *what, double value) { ftppc_fuzz::violation("core_fuzz", what, value); }

void checkRange(const char *what, float v, float lo, float hi) { ftppc_fuzz::checkRange("core_fuzz", what, v, lo, hi); }

void checkFinite(const char *what, const Vec3f &v)
{
	if (!v.isFinite()) {
		violation(what, static_cast<double>(v.x + v.y + v.z));
	}
}

void checkOutput(const ftppc::ControlStack &stack, const ftppc::StackOutput &out)
{
	const float limit = stack.surfaceLimitRad();
	checkRange("surface limit not positive", limit, 1e-6f, 10.f);
	const float *u = &out.surfaces_rad.x;
	const float *n = &out.surfaces_norm.x;

	for (int i = 0; i < 3; ++i) {
		checkRange("surface outside the limit", u[i], -limit, limit);
		checkRange("normalised surface outside [-1, 1]", n[i], -1.f, 1.f);
	}

	checkRange("throttle outside [0, 1]", out.throttle, 0.f, 1.f);
}

void checkStatusFinite(const ftppc::ControllerStatus &st)
{
	checkRange("status time not finite", st.time_s, 0.f, 1e30f);
	checkFinite("x1d_rad not finite after recovery", st.x1d_rad);
	checkFinite("error_rad not finite after recovery", st.error_rad);
	checkFinite("bound_lower_rad not finite after recovery", st.bound_lower_rad);
	checkFinite("bound_upper_rad not finite after recovery", st.bound_upper_rad);
	checkFinite("u_unclipped_rad not finite after recovery", st.u_unclipped_rad);
}

struct Inputs {
	float f[kFieldCount];

	void step(ftppc::ControlStack &stack) const
	{
		ftppc::Measurement m;
		m.q_body_to_ned = ftppc::Quatf{f[kQw], f[kQx], f[kQy], f[kQz]};
		m.rates_body_radps = {f[kP], f[kQ], f[kR]};
		m.vel_ned_mps = {f[kVn], f[kVe], f[kVd]};
		m.accel_ned_mps2 = {f[kAn], f[kAe], f[kAd]};
		m.wind_ned_mps = {f[kWn], f[kWe], f[kWd]};
		m.airspeed_mps = f[kAirspeed];
		m.air_density_kgpm3 = f[kDensity];
		const ftppc::Setpoint sp{f[kSpMu], f[kSpAlpha], f[kSpBeta], f[kSpAirspeed]};
		ftppc::StackOutput out;
		stack.update(m, sp, f[kDt], out);
		checkOutput(stack, out);
	}
};

class Reader
{
public:
	Reader(const uint8_t *data, size_t size) : _p(data), _end(data + size) {}
	bool byte(uint8_t &b)
	{
		if (_p >= _end) {
			return false;
		}

		b = *_p++;
		return true;
	}
	bool raw(float &v)
	{
		if (_end - _p < 4) {
			return false;
		}

		std::memcpy(&v, _p, 4);
		_p += 4;
		return true;
	}

private:
	const uint8_t *_p;
	const uint8_t *_end;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	ftppc::StackParams params{};
	ftppc::ControlStack stack;
	stack.setParams(params);
	Inputs in;
	std::memcpy(in.f, kTrim, sizeof(in.f));

	Reader r(data, size);
	uint8_t tag;

	while (r.byte(tag)) {
		uint8_t index;
		float value;

		switch (tag % 4) {
		case 0:
			if (!r.byte(index) || !r.raw(value)) {
				break;
			}

			in.f[index % kFieldCount] = value;
			break;

		case 1:
			if (!r.byte(index) || !r.raw(value)) {
				break;
			}

			if (ftppc::setParam(params, index % ftppc::paramCount(), value)) {
				stack.setParams(params);
			}

			break;

		case 2:
			for (int k = 0; k <= tag / 4; ++k) {
				in.step(stack);
			}

			break;

		default:
			stack.reset();
			break;
		}
	}

	std::memcpy(in.f, kTrim, sizeof(in.f));

	for (int k = 0; k < kRecoverySteps; ++k) {
		in.step(stack);
	}

	checkStatusFinite(stack.status());
	return 0;
}
