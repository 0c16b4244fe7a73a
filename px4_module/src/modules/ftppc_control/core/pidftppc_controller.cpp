#include "pidftppc_controller.hpp"

namespace ftppc {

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
	const PidftppcParams &g = _c.gains;
	const float k1 = g.k1, k2 = g.k2;
	const Vec3f error = in.state.x1_rad - in.ref.x1d_rad;
	const Vec3f error_dot = in.x1_dot_radps - in.ref.x1d_dot_radps;

	// The controller's envelope: eps(t), or with recovery on, eps(t) widened just enough to
	// keep the error at 0.9 of it and shrinking back at the recovery rate, so the barrier
	// (and with it the transform's feedback) survives an excursion past the prescribed bound.
	PpfEnvelope env_own;
	PpfTransform tr_own;
	bool recover = false;
	if (g.recovery_rate_per_s > 0.f && in.ppf != nullptr) {
		const PpfConfig &pc = in.ppf->config();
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
		} else {
			const float rho = g.recovery_rate_per_s;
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
				env_own.eps(i) = in.env.eps(i) * sc;
				env_own.eps_dot(i) = in.env.eps_dot(i) * sc + in.env.eps(i) * sc_dot;
				env_own.eps_ddot(i) = in.env.eps_ddot(i) * sc + 2.f * in.env.eps_dot(i) * sc_dot + in.env.eps(i) * sc_ddot;
				env_own.lower_rad(i) = -pc.kl(i) * env_own.eps(i);
				env_own.upper_rad(i) = pc.ku(i) * env_own.eps(i);
			}
			recover = true;
		}
	} else {
		_scale = Vec3f{1.f, 1.f, 1.f};
	}
	// Inside 0.9 of every bound the envelope is the prescribed one.
	const PpfEnvelope &env = recover ? env_own : in.env;
	if (in.ppf != nullptr) {
		in.ppf->transform(error, env, tr_own);
	} else {
		tr_own = in.tr;  // a caller without a PrescribedPerformance supplies the transform
	}
	const PpfTransform &tr = tr_own;
	const Vec3f &s = tr.s;
	const Vec3f &xi = tr.xi;
	// s' = xi (x~' - x~ eps'/eps)   (eq. 24)
	const Vec3f w = error_dot - error.emult(env.eps_dot).edivide(env.eps);
	const Vec3f s_dot = xi.emult(w);

	if (!_started || in.first) {
		_lpf.configure(g.lpf_cutoff_hz, in.dt_s);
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
		_observer.reset(_c.initial_values ? e0 * (-g.k4) : Vec3f{});
		_xi_prev = xi;
		_u_last = Vec3f{};
		_started = true;
	} else if (std::fabs(_lpf.dt() - in.dt_s) > 1e-6f) {
		_lpf.configure(g.lpf_cutoff_hz, in.dt_s);  // keep the state, follow the loop rate
	}

	const Vec3f e = _filter.filtered(s, s_dot);
	const int n = _net.nodes();

	const Vec3f ratio = _c.physical_units ? xi.edivide(_xi_prev) : Vec3f{1.f, 1.f, 1.f};
	const bool observer_on = g.observer != 0;
	if (_c.physical_units && observer_on) { _observer.scaleEstimate(ratio, e, g.k4); }

	const Mat3f g1g2 = AirframeModel::g1TimesG2(in.g1, in.g2);
	const Mat3f b = g1g2.scaleRows(xi * k2);
	Mat3f b_inv;
	const bool inverse_failed = !b.inverse(b_inv);  // singular this step: the last command is kept

	float z[kRbfInputs];
	float phi[kRbfMaxNodes];
	rbfInput(s, s_dot, in.state.x2_radps, _u0_filtered, g.nn_sdot_scale, g.nn_rate_scale_radps, _c.u_scale_rad, z);
	_net.evaluate(z, phi);
	const Vec3f nn = _c.physical_units ? _w.scaleAndOutput(ratio, phi, n) : _w.output(phi, n);
	const Vec3f d_hat = observer_on ? _observer.estimate(e, g.k4) : Vec3f{};

	const Vec3f f_nom = g.feedforward != 0 ? nominalF(in, env, tr, k2, w) : Vec3f{};
	// Known part of e' without the control: 2 k1 k2 s' + k1^2 k2 s - k2 xi x1d'' (+ nominal F).
	const Vec3f known_free = s_dot * (2.f * k1 * k2) + s * (k1 * k1 * k2) - xi.emult(in.ref.x1d_ddot_radps2) * k2 + f_nom;

	Vec3f u_unclipped = _u_last;
	if (!inverse_failed) {
		u_unclipped = b_inv * (-g.k8.emult(e) - known_free - nn - d_hat);
	}
	bool sat[3];
	const Vec3f u = saturate(u_unclipped, in.limit_rad, sat);
	const Vec3f u_learn = _c.clipped_to_learning ? u : u_unclipped;
	const Vec3f known = known_free + b * u_learn;
	const Vec3f y = _predictor.predictionError(e);

	_predictor.update(in.dt_s, g.k3, nn, d_hat, known, y);
	if (observer_on) { _observer.update(in.dt_s, g.k4, g.k5, nn, known, e, y); }
	const float w_norm = _w.update(in.dt_s, g.k6, g.k7, phi, n, y * g.k5 + e, nn);

	// Per-axis anti-windup (docs/control-law.md 4.4): hold Int(s_i) while a saturated surface j
	// carries more than the set share of axis i's pseudo-control.
	bool hold[3] = {false, false, false};
	if (!inverse_failed && (sat[0] || sat[1] || sat[2])) {
		for (int i = 0; i < 3; i++) {
			for (int j = 0; j < 3; j++) {
				if (sat[j] && std::fabs(b_inv(j, i) * b(i, j)) > g.antiwindup_share) { hold[i] = true; }
			}
		}
	}
	_filter.integrate(s, in.dt_s, hold);
	_u0_filtered = _lpf.update(u_learn);
	_xi_prev = xi;
	_u_last = u;

	out.u_rad = u;
	out.u_unclipped_rad = u_unclipped;
	for (int i = 0; i < 3; i++) { out.saturated[i] = sat[i]; }
	out.s = s;
	out.e = e;
	out.d_hat = d_hat;
	out.nn_out = nn;
	out.w_norm = w_norm;
}

}  // namespace ftppc
