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

// ControlStack: Measurement -> wind axes, chi'/gamma' -> reference shaper -> prescribed
// performance -> selected attitude controller -> saturation; throttle by airspeed hold.
#include <cstring>

#include "control_stack.hpp"
#include "param_table.hpp"

namespace ftppc
{
namespace
{

constexpr float kMaxRateRadps = 20.f;    // beyond any airframe this core is for
constexpr float kMaxAccelMps2 = 200.f;
constexpr float kMaxAirspeedMps = 200.f;

Vec3f degToRad(const Vec3f &d) { return d * kDegToRad; }
Vec3f finiteOrZero(const Vec3f &v) { return v.isFinite() ? v : Vec3f{}; }
float clampedOrZero(float v, float lo, float hi) { return std::isfinite(v) ? clampf(v, lo, hi) : 0.f; }

}  // namespace

ControlStack::ControlStack()
{
	applyParams();
	reset();
}

namespace
{
template <typename T>
bool bytesEqual(const T &a, const T &b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }  // plain 4-byte fields
}  // namespace

void ControlStack::setParams(const StackParams &requested)
{
	// Each value outside its row's range (or not finite) keeps the one in force: the shells
	// check every write against the table, and no other caller can hand the law a NaN gain.
	StackParams p = _params;

	for (size_t i = 0; i < paramCount(); i++) { (void)setParam(p, i, getParam(requested, i)); }

	const StackParams old = _params;
	_params = p;
#if FTPPC_BASELINES

	if (p.controller != old.controller) {
		applyParams();
		reset();
		return;
	}

#endif
	// Re-initialise only what a change touches: the airspeed hold and the shaper keep
	// their state, a controller restarts (its learning, integrators, filters) only when
	// one of its own inputs changed.
	const bool shared = !bytesEqual(p.airframe, old.airframe) || !bytesEqual(p.ppf, old.ppf)
			    || !bytesEqual(p.surface_limit_deg, old.surface_limit_deg);
	const bool pid_changed = shared || !bytesEqual(p.pid, old.pid);
#if FTPPC_BASELINES
	const bool bsc_changed = shared || !bytesEqual(p.bsc, old.bsc);
	const bool cascade_changed = shared || !bytesEqual(p.cascade, old.cascade);
#else
	const bool bsc_changed = false, cascade_changed = false;
#endif
	_speed.setParams(p.speed);
	_shaper.setOmega(p.ref_omega_radps);

	if (pid_changed || bsc_changed || cascade_changed) {
		applyParams(pid_changed, bsc_changed, cascade_changed);
	}
}

const StackParams &ControlStack::params() const { return _params; }

void ControlStack::applyParams(bool pid, bool bsc, bool cascade)
{
	const StackParams &p = _params;
#if FTPPC_BASELINES
	const int32_t c = p.controller;
	_type = (c >= 0 && c < static_cast<int32_t>(ControllerType::Count)) ? static_cast<ControllerType>(c)
		: ControllerType::Pidftppc;
#endif
	_limit_rad = p.surface_limit_deg * kDegToRad;
	_model.setParams(p.airframe);

	PpfConfig ppf;
	ppf.eta_per_s = p.ppf.eta_per_s;
	ppf.kl = p.ppf.kl;
	ppf.ku = p.ppf.ku;
	ppf.eps0_rad = degToRad(p.ppf.eps0_deg);
	ppf.epsinf_rad = degToRad(p.ppf.epsinf_deg);
	ppf.clamp_delta = p.ppf.clamp_delta;
	_ppf.setConfig(ppf);

	_shaper.setOmega(p.ref_omega_radps);

	if (pid) {
#if FTPPC_BASELINES
		PidftppcConfig pc = _type == ControllerType::PidftppcLiteral ? PidftppcConfig::literal(p.pid)
				    : PidftppcConfig::corrected(p.pid);
#else
		PidftppcConfig pc = PidftppcConfig::corrected(p.pid);
#endif
		pc.u_scale_rad = _limit_rad;
		_pid.setConfig(pc);
	}

#if FTPPC_BASELINES

	if (bsc) {
		BscConfig bc;
		const bool soft = _type == ControllerType::BscSoft;
		bc.k1 = soft ? p.bsc.soft_k : p.bsc.k1;
		bc.k2 = soft ? p.bsc.soft_k : p.bsc.k2;
		bc.tau_s = p.bsc.tau_s;
		_bsc.setConfig(bc);
	}

	if (cascade) { _cascade.setConfig(p.cascade); }

#else
	(void)bsc;
	(void)cascade;
#endif
	_speed.setParams(p.speed);
}

AttitudeController &ControlStack::active()
{
#if FTPPC_BASELINES

	switch (_type) {
	case ControllerType::Bsc:
	case ControllerType::BscSoft: return _bsc;

	case ControllerType::Cascade: return _cascade;

	case ControllerType::Pidftppc:
	case ControllerType::PidftppcLiteral:
	case ControllerType::Count: break;
	}

#endif
	return _pid;
}

void ControlStack::reset()
{
	_engaged = false;
	_time_s = 0.f;
	_shaper.reset();
	_pid.reset();
#if FTPPC_BASELINES
	_bsc.reset();
	_cascade.reset();
#endif
	_speed.reset();
	_status = ControllerStatus{};
}

void ControlStack::update(const Measurement &m, const Setpoint &sp, float dt_s, StackOutput &out)
{
	const float dt = (std::isfinite(dt_s) && dt_s > 0.f) ? clampf(dt_s, 1e-4f, 0.1f) : 0.004f;
	const bool first = !_engaged;
	_time_s = first ? 0.f : _time_s + dt;
	_engaged = true;

	const FlightState fs = flightState(m);
	ControlInput in;
	controlInput(fs, sp, dt, first, in);

	ControlOutput co;
	active().update(in, co);

	// A non-finite output means a poisoned internal state (it cannot come from the inputs,
	// which are sanitised above): restart the law, and the shaper with it, rather than fly
	// zeros forever. This step flies 0 (saturate) and reports zeros for the law's internals.
	if (!(co.u_unclipped_rad.isFinite() && co.s.isFinite() && co.e.isFinite() && co.d_hat.isFinite()
	      && co.nn_out.isFinite() && std::isfinite(co.w_norm))) {
		active().reset();
		_shaper.reset();
		_restarts++;
		co.s = finiteOrZero(co.s);
		co.e = finiteOrZero(co.e);
		co.d_hat = finiteOrZero(co.d_hat);
		co.nn_out = finiteOrZero(co.nn_out);
		co.w_norm = std::isfinite(co.w_norm) ? co.w_norm : 0.f;
	}

	bool sat[3];
	const Vec3f u = saturate(co.u_rad, _limit_rad, sat);  // final guard: finite and within limits
	out.surfaces_rad = u;
	out.surfaces_norm = u * (1.f / _limit_rad);

	for (int i = 0; i < 3; i++) { out.saturated[i] = sat[i] || co.saturated[i]; }

	out.throttle = _speed.update(clampedOrZero(sp.airspeed_mps, 0.f, kSetpointMaxAirspeedMps), fs.airspeed_mps, dt);
	updateStatus(in, co, u);
}

FlightState ControlStack::flightState(const Measurement &m)
{
	// Wind-axes attitude; below the minimum airspeed (or on bad input) windAxesFromState leaves
	// _wind_axes untouched, so the last valid angles are kept.
	(void)windAxesFromState(m.q_body_to_ned, m.vel_ned_mps, m.wind_ned_mps, _wind_axes, false);

	FlightState fs;
	fs.x1_rad = {_wind_axes.mu_rad, _wind_axes.alpha_rad, _wind_axes.beta_rad};
	// Physical ranges: a glitch cannot drive the model terms to overflow and poison the states.
	const Vec3f rates = m.rates_body_radps.isFinite() ? m.rates_body_radps : Vec3f{};
	fs.x2_radps = {clampf(rates.x, -kMaxRateRadps, kMaxRateRadps), clampf(rates.y, -kMaxRateRadps, kMaxRateRadps),
		       clampf(rates.z, -kMaxRateRadps, kMaxRateRadps)
		      };
	const Vec3f accel = m.accel_ned_mps2.isFinite() ? m.accel_ned_mps2 : Vec3f{};
	const Vec3f accel_clamped{clampf(accel.x, -kMaxAccelMps2, kMaxAccelMps2), clampf(accel.y, -kMaxAccelMps2, kMaxAccelMps2),
				  clampf(accel.z, -kMaxAccelMps2, kMaxAccelMps2)};
	fs.gamma_rad = _wind_axes.gamma_rad;
	// The wind estimate is taken as steady: air-relative acceleration = kinematic acceleration.
	flightPathRates(_wind_axes.v_air_ned_mps, accel_clamped, fs.chi_dot_radps, fs.gamma_dot_radps);
	fs.airspeed_mps = (std::isfinite(m.airspeed_mps) && m.airspeed_mps > kMinAirspeedForAnglesMps)
			  ? m.airspeed_mps : (_wind_axes.airspeed_mps > kMinAirspeedForAnglesMps ? _wind_axes.airspeed_mps : 1.f);
	fs.airspeed_mps = fs.airspeed_mps < kMaxAirspeedMps ? fs.airspeed_mps : kMaxAirspeedMps;
	fs.air_density_kgpm3 = (std::isfinite(m.air_density_kgpm3) && m.air_density_kgpm3 > 0.01f)
			       ? m.air_density_kgpm3 : kIsaSeaLevelDensityKgpm3;
	return fs;
}

void ControlStack::controlInput(const FlightState &fs, const Setpoint &sp, float dt, bool first, ControlInput &in)
{
	const Vec3f command{clampedOrZero(sp.mu_rad, -kSetpointMaxMuRad, kSetpointMaxMuRad),
			    clampedOrZero(sp.alpha_rad, -kSetpointMaxAlphaRad, kSetpointMaxAlphaRad),
			    clampedOrZero(sp.beta_rad, -kSetpointMaxBetaRad, kSetpointMaxBetaRad)};
	in.dt_s = dt;
	in.first = first;
	in.state = fs;
	_model.kinematics(fs, in.f1, in.g1);
	in.g2 = _model.g2(fs);
	in.x1_dot_radps = in.f1 + in.g1 * fs.x2_radps;
	_shaper.update(command, dt, in.ref);

	if (first) {
		_ppf.restartDecay();

	} else {
		_ppf.advanceDecay(dt);
	}

	_ppf.envelopeFromDecay(in.env);  // = envelope(time_s), one exp per loop rate
	_ppf.check(fs.x1_rad - in.ref.x1d_rad, in.env, in.tr);  // pidftppc runs the full transform itself
	in.model = &_model;
	in.limit_rad = _limit_rad;
}

void ControlStack::updateStatus(const ControlInput &in, const ControlOutput &co, const Vec3f &u)
{
	ControllerStatus &st = _status;
	st.time_s = _time_s;
	st.x1_rad = in.state.x1_rad;
	st.x1d_rad = in.ref.x1d_rad;
	st.error_rad = in.state.x1_rad - in.ref.x1d_rad;
	st.bound_lower_rad = in.env.lower_rad;
	st.bound_upper_rad = in.env.upper_rad;
	st.s = co.s;
	st.e = co.e;
	st.d_hat = co.d_hat;
	st.nn_out = co.nn_out;
	st.w_norm = co.w_norm;
	st.u_unclipped_rad = co.u_unclipped_rad.isFinite() ? co.u_unclipped_rad : u;

	for (int i = 0; i < 3; i++) { st.bound_reached[i] = in.tr.bound_reached[i]; }

	st.chi_dot_radps = in.state.chi_dot_radps;
	st.gamma_dot_radps = in.state.gamma_dot_radps;
}

const ControllerStatus &ControlStack::status() const { return _status; }

}  // namespace ftppc
