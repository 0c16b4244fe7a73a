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

#include "pidftppc_controller.hpp"

namespace ftppc
{

PidftppcConfig PidftppcConfig::corrected(const PidftppcParams &g)
{
	PidftppcConfig c;
	c.gains = g;
	return c;
}

PidftppcConfig PidftppcConfig::literal(const PidftppcParams &g)
{
	PidftppcConfig c;
	c.gains = g;
	c.physical_units = false;
	c.initial_values = false;
	c.clipped_to_learning = false;
	c.gains.recovery_rate_per_s = 0.f;  // the paper has no recovery after the bound
	return c;
}

void PidftppcController::setConfig(const PidftppcConfig &c)
{
	_c = c;
	_decay_dt = -1.f;
	_net.configure(c.gains.nn_nodes, c.gains.nn_width);
	_filter.setGains(c.gains.k1, c.gains.k2);
	_started = false;
}

Vec3f PidftppcController::nominalF(const ControlInput &in, const PpfEnvelope &env, const PpfTransform &tr, float k2,
				   const Vec3f &w)
{
	const Vec3f error = in.state.x1_rad - in.ref.x1d_rad;
	const Vec3f error_dot = in.x1_dot_radps - in.ref.x1d_dot_radps;
	// f1' + g1' x2 by a directional difference along the state derivative (x2 held).
	const float h = 1e-3f;
	FlightState ahead = in.state;
	ahead.x1_rad += in.x1_dot_radps * h;
	ahead.gamma_rad += in.state.gamma_dot_radps * h;
	const Vec3f kin_dot = (in.model->x1Dot(ahead) - in.x1_dot_radps) / h;
	const Vec3f g1f2 = in.g1 * in.model->f2(in.state);
	Vec3f f;

	for (int i = 0; i < 3; i++) {
		const float eps = env.eps(i);
		const float r1 = env.eps_dot(i) / eps;
		const float xi = tr.xi(i);
		const float xi_dot = -r1 * xi + tr.dxi_dv(i) * w(i) / eps;
		f(i) = k2 * (xi_dot * w(i) + xi * (-error_dot(i) * r1 - error(i) * (env.eps_ddot(i) / eps - r1 * r1))
			     + xi * (kin_dot(i) + g1f2(i)));
	}

	return f;
}

void PidftppcController::update(const ControlInput &in, ControlOutput &out)
{
	const Vec3f error = in.state.x1_rad - in.ref.x1d_rad;
	const Vec3f error_dot = in.x1_dot_radps - in.ref.x1d_dot_radps;
	PpfEnvelope env_own;
	const PpfEnvelope &env = envelope(in, error, env_own);
	PpfTransform tr;
	_ppf.transform(error, env, tr);
	// s' = xi (x~' - x~ eps'/eps)   (eq. 24)
	const Vec3f w = error_dot - error.emult(env.eps_dot).edivide(env.eps);
	const Vec3f s_dot = tr.xi.emult(w);

	if (!_started || in.first) {
		initialise(in.dt_s, tr.s, s_dot, tr.xi);

	} else if (std::fabs(_lpf.dt() - in.dt_s) > 1e-6f) {
		_lpf.configure(_c.gains.lpf_cutoff_hz, in.dt_s);  // keep the state, follow the loop rate
	}

	const Vec3f e = _filter.filtered(tr.s, s_dot);
	Law law;
	command(in, env, tr, w, s_dot, e, law);
	const float w_norm = learn(in.dt_s, law, e);
	updateIntegral(tr.s, in.dt_s, law);
	_u0_filtered = _lpf.update(law.u_learn);
	_xi_prev = tr.xi;
	_u_last = law.u;

	out.u_rad = law.u;
	out.u_unclipped_rad = law.u_unclipped;

	for (int i = 0; i < 3; i++) { out.saturated[i] = law.sat[i]; }

	out.s = tr.s;
	out.e = e;
	out.d_hat = law.d_hat;
	out.nn_out = law.nn;
	out.w_norm = w_norm;
}

// The controller's envelope: eps(t), or with recovery on, eps(t) widened just enough to
// keep the error at 0.9 of it and shrinking back at the recovery rate, so the barrier
// (and with it the transform's feedback) survives an excursion past the prescribed bound.
// Inside 0.9 of every bound the envelope is the prescribed one.
const PpfEnvelope &PidftppcController::envelope(const ControlInput &in, const Vec3f &error, PpfEnvelope &own)
{
	const bool recovery_on = _c.gains.recovery_rate_per_s > 0.f;

	if (!recovery_on) {
		_scale = Vec3f{1.f, 1.f, 1.f};
		return in.env;
	}

	const PpfConfig &pc = _ppf.config();
	const bool running = _started && !in.first;
	Vec3f need;
	bool any = false;

	for (int i = 0; i < 3; i++) {
		const float k = error(i) >= 0.f ? pc.ku(i) : pc.kl(i);
		need(i) = std::fabs(error(i)) * (1.f / 0.9f) / (k * in.env.eps(i));
		any = any || need(i) > 1.f || (running && _scale(i) > 1.f);
	}

	if (!any) {
		_scale = Vec3f{1.f, 1.f, 1.f};  // the usual case: on the prescribed envelope
		return in.env;
	}

	widenEnvelope(in, need, running, own);
	return own;
}

// own = eps(t) times _scale per axis: the scale jumps up to what the error needs and
// decays back to 1 at the recovery rate; eps' and eps'' follow the product rule.
void PidftppcController::widenEnvelope(const ControlInput &in, const Vec3f &need, bool running, PpfEnvelope &own)
{
	const PpfConfig &pc = _ppf.config();
	const float rho = _c.gains.recovery_rate_per_s;

	if (std::fabs(in.dt_s - _decay_dt) > 1e-9f) {  // exp once per loop rate, not per step
		_decay_dt = in.dt_s;
		_decay = std::exp(-rho * in.dt_s);
	}

	for (int i = 0; i < 3; i++) {
		const float prev = running ? _scale(i) : 1.f;
		float sc = 1.f + (prev - 1.f) * _decay;

		if (sc < 1.f + 1e-4f) { sc = 1.f; }  // back on the prescribed envelope (0.01 % off)

		const bool widening = need(i) > sc;

		if (widening) { sc = need(i); }

		const float sc_dot = running ? (sc - prev) / in.dt_s : 0.f;
		const float sc_ddot = widening ? 0.f : rho * rho * (sc - 1.f);
		_scale(i) = sc;
		own.eps(i) = in.env.eps(i) * sc;
		own.eps_dot(i) = in.env.eps_dot(i) * sc + in.env.eps(i) * sc_dot;
		own.eps_ddot(i) = in.env.eps_ddot(i) * sc + 2.f * in.env.eps_dot(i) * sc_dot + in.env.eps(i) * sc_ddot;
		own.lower_rad(i) = -pc.kl(i) * own.eps(i);
		own.upper_rad(i) = pc.ku(i) * own.eps(i);
	}
}

// First step after reset(): the corrected form starts with e(0) = 0, D^(0) = 0 and
// e^(0) = e(0) (docs/control-law.md 4.2); the literal form from all zeros.
void PidftppcController::initialise(float dt_s, const Vec3f &s, const Vec3f &s_dot, const Vec3f &xi)
{
	_lpf.configure(_c.gains.lpf_cutoff_hz, dt_s);
	_lpf.reset(Vec3f{});
	_u0_filtered = Vec3f{};
	_w.reset();

	if (_c.initial_values) {
		_filter.initialiseForZeroError(s, s_dot);

	} else {
		_filter.reset();
	}

	const Vec3f e0 = _filter.filtered(s, s_dot);
	_predictor.reset(_c.initial_values ? e0 : Vec3f{});
	_observer.reset(_c.initial_values ? e0 * (-_c.gains.k4) : Vec3f{});
	_xi_prev = xi;
	_u_last = Vec3f{};
	_started = true;
}

// W^T phi and D^ for this step; in physical units (4.1) both follow xi_i(k)/xi_i(k-1) first.
void PidftppcController::learnedTerms(const ControlInput &in, const PpfTransform &tr, const Vec3f &s_dot,
				      const Vec3f &e, Law &law)
{
	const PidftppcParams &g = _c.gains;
	const int n = _net.nodes();
	const Vec3f ratio = _c.physical_units ? tr.xi.edivide(_xi_prev) : Vec3f{1.f, 1.f, 1.f};
	const bool observer_on = g.observer != 0;

	if (_c.physical_units && observer_on) { _observer.scaleEstimate(ratio, e, g.k4); }

	float z[kRbfInputs];
	rbfInput(tr.s, s_dot, in.state.x2_radps, _u0_filtered, g.nn_sdot_scale, g.nn_rate_scale_radps, _c.u_scale_rad, z);
	_net.evaluate(z, law.phi);
	law.nn = _c.physical_units ? _w.scaleAndOutput(ratio, law.phi, n) : _w.output(law.phi, n);
	law.d_hat = observer_on ? _observer.estimate(e, g.k4) : Vec3f{};
}

// u0 = B^-1 (-k8 e - 2 k1 k2 s' - k1^2 k2 s + k2 xi x1d'' - F_nom - W^T phi - D^), saturated.
void PidftppcController::command(const ControlInput &in, const PpfEnvelope &env, const PpfTransform &tr,
				 const Vec3f &w, const Vec3f &s_dot, const Vec3f &e, Law &law)
{
	const PidftppcParams &g = _c.gains;
	const float k1 = g.k1, k2 = g.k2;
	const Mat3f g1g2 = AirframeModel::g1TimesG2(in.g1, in.g2);
	law.b = g1g2.scaleRows(tr.xi * k2);
	law.inverse_ok = law.b.inverse(law.b_inv);
	learnedTerms(in, tr, s_dot, e, law);

	const Vec3f f_nom = g.feedforward != 0 ? nominalF(in, env, tr, k2, w) : Vec3f{};
	// Known part of e' without the control: 2 k1 k2 s' + k1^2 k2 s - k2 xi x1d'' (+ nominal F).
	law.known_free = s_dot * (2.f * k1 * k2) + tr.s * (k1 * k1 * k2) - tr.xi.emult(in.ref.x1d_ddot_radps2) * k2 + f_nom;

	law.u_unclipped = _u_last;

	if (law.inverse_ok) {
		law.u_unclipped = law.b_inv * (-g.k8.emult(e) - law.known_free - law.nn - law.d_hat);
	}

	law.u = saturate(law.u_unclipped, in.limit_rad, law.sat);
	law.u_learn = _c.clipped_to_learning ? law.u : law.u_unclipped;
}

// Composite learning (eqs. 30-32): predictor, disturbance observer and adaptive law advance
// on the same known part of e'. Returns the Frobenius norm of W^.
float PidftppcController::learn(float dt_s, const Law &law, const Vec3f &e)
{
	const PidftppcParams &g = _c.gains;
	const Vec3f known = law.known_free + law.b * law.u_learn;
	const Vec3f y = _predictor.predictionError(e);
	_predictor.update(dt_s, g.k3, law.nn, law.d_hat, known, y);

	if (g.observer != 0) { _observer.update(dt_s, g.k4, g.k5, law.nn, known, e, y); }

	return _w.update(dt_s, g.k6, g.k7, law.phi, _net.nodes(), y * g.k5 + e, law.nn);
}

// Int(s) with per-axis anti-windup (docs/control-law.md 4.4): hold Int(s_i) while a saturated
// surface j carries more than the set share of axis i's pseudo-control.
void PidftppcController::updateIntegral(const Vec3f &s, float dt_s, const Law &law)
{
	bool hold[3] = {false, false, false};

	if (law.inverse_ok && (law.sat[0] || law.sat[1] || law.sat[2])) {
		for (int i = 0; i < 3; i++) {
			for (int j = 0; j < 3; j++) {
				if (law.sat[j] && std::fabs(law.b_inv(j, i) * law.b(i, j)) > _c.gains.antiwindup_share) { hold[i] = true; }
			}
		}
	}

	_filter.integrate(s, dt_s, hold);
}

}  // namespace ftppc
