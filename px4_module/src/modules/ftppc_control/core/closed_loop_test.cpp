// Closed loop on the core's own reduced model at a fixed flight condition
// (x1' = f1 + g1 x2, x2' = f2 + g2 u; V = 25 m/s, level, chi' = gamma' = 0), the
// ControlStack driven through Measurements exactly as a shell drives it, the
// SurfaceFaultStage between the stack and the plant, RK4 at 1 kHz, control at 250 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "control_stack.hpp"
#include "surface_fault_stage.hpp"

using namespace ftppc;

namespace {

constexpr float kAirspeed = 25.f;
constexpr float kRho = 1.2682f;
constexpr float kAlphaTrimRad = 5.359f * kDegToRad;
constexpr double kPlantDt = 0.001;

// How the controller's chi', gamma' (d1, d2) are obtained in a run (DESIGN.md 5): from the
// measured acceleration (the core's way: exact, or with estimator-grade noise) or, for the
// comparison only, from the model-based eq. 12 evaluated here and handed to the stack as the
// acceleration it implies (so the stack's own formula returns exactly eq. 12's values).
enum class PathEstimate { Measured, MeasuredNoisy, Eq12, Eq12NoThrust, Eq12Lift10, Zero };

// Lift and side force of docs/airframe.md (the core's model has no force terms: it needs none).
constexpr float kCL0 = 0.28f, kCLa = 3.45f, kCY0 = 0.f, kCYb = -0.98f;
constexpr float kGravity = 9.80665f;
constexpr float kMassKg = 13.5f;  // docs/airframe.md (the core's model needs no mass)

struct Plant {
	AirframeModel model;
	Vec3f x1, x2;
	bool turn{false};   // level coordinated turn: chi' = g tan(mu) / V (else chi' = 0)
	// true: chi' and gamma' from the forces (eq. 12; lift, side force, a constant thrust that
	// holds trim level, gravity), so alpha and beta excursions move the flight path as they do
	// in flight; V stays fixed.
	bool path_forces{false};
	float thrust_n{0.f};
	float chi{0.f};
	float gamma{0.f};

	// Eq. 12 (docs/control-law.md 1; as harness plant_model.path_rates) with lift scaled by lift_scale.
	void pathRates(const Vec3f &a, float gamma_rad, float lift_scale, float thrust, float &chi_dot, float &gamma_dot) const
	{
		const float qs = 0.5f * kRho * kAirspeed * kAirspeed * model.params().wing_area_m2;
		const float lift = lift_scale * qs * (kCL0 + kCLa * a.y);
		const float side = qs * (kCY0 + kCYb * a.z);
		const float sm = std::sin(a.x), cm = std::cos(a.x), sa = std::sin(a.y), ca = std::cos(a.y), sb = std::sin(a.z);
		const float mv = kMassKg * kAirspeed;
		chi_dot = (lift * sm + side * cm + thrust * sa * sm - thrust * ca * sb * cm) / (mv * std::cos(gamma_rad));
		gamma_dot = (lift * cm - side * sm + thrust * ca * sb * sm + thrust * sa * cm) / mv
			    - kGravity * std::cos(gamma_rad) / kAirspeed;
	}
	// The constant thrust for which trim (alpha trim, level, wings level) has gamma' = 0.
	void trimThrust(float alpha_trim_rad)
	{
		float c, g;
		pathRates(Vec3f{0.f, alpha_trim_rad, 0.f}, 0.f, 1.f, 0.f, c, g);
		thrust_n = -g * kMassKg * kAirspeed / std::sin(alpha_trim_rad);
	}
	void truePathRates(const Vec3f &a, float gamma_rad, float &chi_dot, float &gamma_dot) const
	{
		if (path_forces) {
			pathRates(a, gamma_rad, 1.f, thrust_n, chi_dot, gamma_dot);
		} else {
			chi_dot = turn ? kGravity * std::tan(a.x) / kAirspeed : 0.f;
			gamma_dot = 0.f;
		}
	}
	FlightState state(const Vec3f &a, const Vec3f &b, float gamma_rad) const
	{
		FlightState s;
		s.x1_rad = a;
		s.x2_radps = b;
		s.gamma_rad = gamma_rad;
		truePathRates(a, gamma_rad, s.chi_dot_radps, s.gamma_dot_radps);
		s.airspeed_mps = kAirspeed;
		s.air_density_kgpm3 = kRho;
		return s;
	}
	void deriv(const Vec3f &a, const Vec3f &b, float g, const Vec3f &u, Vec3f &da, Vec3f &db, float &dchi,
		   float &dgamma) const
	{
		const FlightState s = state(a, b, g);
		da = model.x1Dot(s);
		db = model.x2Dot(s, u);
		dchi = s.chi_dot_radps;
		dgamma = s.gamma_dot_radps;
	}
	void step(const Vec3f &u, float h)
	{
		Vec3f a1, b1, a2, b2, a3, b3, a4, b4;
		float c1, c2, c3, c4, g1, g2, g3, g4;
		deriv(x1, x2, gamma, u, a1, b1, c1, g1);
		deriv(x1 + a1 * (0.5f * h), x2 + b1 * (0.5f * h), gamma + g1 * 0.5f * h, u, a2, b2, c2, g2);
		deriv(x1 + a2 * (0.5f * h), x2 + b2 * (0.5f * h), gamma + g2 * 0.5f * h, u, a3, b3, c3, g3);
		deriv(x1 + a3 * h, x2 + b3 * h, gamma + g3 * h, u, a4, b4, c4, g4);
		chi += (c1 + 2.f * c2 + 2.f * c3 + c4) * (h / 6.f);
		gamma += (g1 + 2.f * g2 + 2.f * g3 + g4) * (h / 6.f);
		x1 += (a1 + a2 * 2.f + a3 * 2.f + a4) * (h / 6.f);
		x2 += (b1 + b2 * 2.f + b3 * 2.f + b4) * (h / 6.f);
	}
	// d/dt of v_ned = V (cos g cos chi, cos g sin chi, -sin g) at constant V: what an
	// estimator's acceleration is when the flight path turns at (chi', gamma').
	Vec3f accelFromPathRates(float chi_dot, float gamma_dot) const
	{
		const float sc = std::sin(chi), cc = std::cos(chi), sg = std::sin(gamma), cg = std::cos(gamma);
		return Vec3f{-cg * sc * chi_dot - sg * cc * gamma_dot, cg * cc * chi_dot - sg * sc * gamma_dot, -cg * gamma_dot}
		       * kAirspeed;
	}
	Measurement measure(PathEstimate est, float noise_mps2, uint32_t &seed) const
	{
		Measurement m{};
		stateFromWindAxes(chi, gamma, x1.x, x1.y, x1.z, kAirspeed, Vec3f{}, m.q_body_to_ned, m.vel_ned_mps);
		float cd = 0.f, gd = 0.f;
		switch (est) {
		case PathEstimate::Measured:
		case PathEstimate::MeasuredNoisy: truePathRates(x1, gamma, cd, gd); break;
		case PathEstimate::Eq12: pathRates(x1, gamma, 1.f, thrust_n, cd, gd); break;
		case PathEstimate::Eq12NoThrust: pathRates(x1, gamma, 1.f, 0.f, cd, gd); break;
		case PathEstimate::Eq12Lift10: pathRates(x1, gamma, 1.1f, thrust_n, cd, gd); break;
		case PathEstimate::Zero: break;
		}
		m.accel_ned_mps2 = accelFromPathRates(cd, gd);
		if (est == PathEstimate::MeasuredNoisy) {
			for (int i = 0; i < 3; i++) {  // xorshift32, uniform in [-1, 1]: deterministic
				seed ^= seed << 13;
				seed ^= seed >> 17;
				seed ^= seed << 5;
				m.accel_ned_mps2(i) += noise_mps2 * (static_cast<float>(seed) / 2147483648.f - 1.f);
			}
		}
		m.rates_body_radps = x2;
		m.airspeed_mps = kAirspeed;
		m.air_density_kgpm3 = kRho;
		return m;
	}
};

struct RunOptions {
	ControllerType controller{ControllerType::Pidftppc};
	bool feedforward{false};
	bool faults{false};
	float duration_s{60.f};
	float rate_kick_time_s{-1.f};   // add kick to x2 at this time (decay test)
	Vec3f rate_kick_radps;
	int plant_steps_per_control{4};  // 4: control at 250 Hz, 1: at 1 kHz
	int nn_nodes{25};
	float nn_width{1.f};
	float lpf_hz{10.f};
	float k6{10.f};
	bool observer{true};            // false: D^ = 0 in the law (FTC_DOB_EN = 0)
	float fault_effectiveness{0.5f};
	float fault_bias_deg{2.f};
	float bank_step_time_s{-1.f};   // command mu = bank_step_deg from this time on
	float bank_step_deg{0.f};
	float ref_omega_radps{-1.f};    // > 0: override FTC_REF_OMEGA
	float k4{1.5f};
	float nn_sdot_scale{20.f};
	float nn_rate_scale_radps{0.5f};
	float recovery_rate_per_s{StackParams{}.pid.recovery_rate_per_s};
	float turn_bank_deg{0.f};       // != 0: ramp into a level turn at this bank over 2-6 s
					// (alpha + 1.6 deg), faults at 15/25/35 s
	bool path_forces{false};        // chi', gamma' of the plant from eq. 12 (Plant::path_forces)
	PathEstimate path_estimate{PathEstimate::Measured};
	float accel_noise_mps2{0.f};    // MeasuredNoisy: uniform +- this on each NED axis
};

struct RunResult {
	float max_ratio[3]{0.f, 0.f, 0.f};         // max |error| / bound on its side
	float max_ratio_after[3]{0.f, 0.f, 0.f};   // same, from the first fault (or the bank step) on
	int clamp_steps[3]{0, 0, 0};
	float first_exit_s[3]{-1.f, -1.f, -1.f};   // first time |error| > bound, -1 if never
	bool exit_lower[3]{false, false, false};    // that first exit was through the lower bound
	bool finite{true};
	float max_abs_u_rad{0.f};
	float chi_dot_err_rms{0.f}, gamma_dot_err_rms{0.f};  // the stack's d1, d2 against the plant's
	float chi_dot_err_max{0.f}, gamma_dot_err_max{0.f};
	float gamma_end_deg{0.f};
	std::vector<float> t;                      // per control step (decay test)
	std::vector<Vec3f> e;
	std::vector<Vec3f> learned;                // W^T phi + D^
	std::vector<Vec3f> error;                  // x1 - x1d (settling test)
};

RunResult run(const RunOptions &o)
{
	StackParams p;
	p.controller = static_cast<int32_t>(o.controller);
	p.pid.feedforward = o.feedforward ? 1 : 0;
	p.pid.nn_nodes = o.nn_nodes;
	p.pid.nn_width = o.nn_width;
	p.pid.lpf_cutoff_hz = o.lpf_hz;
	if (o.ref_omega_radps > 0.f) { p.ref_omega_radps = o.ref_omega_radps; }
	p.pid.k6 = o.k6;
	p.pid.observer = o.observer ? 1 : 0;
	p.pid.k4 = o.k4;
	p.pid.nn_sdot_scale = o.nn_sdot_scale;
	p.pid.nn_rate_scale_radps = o.nn_rate_scale_radps;
	p.pid.recovery_rate_per_s = o.recovery_rate_per_s;
	FaultParams fault;
	fault.effectiveness = Vec3f{1.f, 1.f, 1.f} * o.fault_effectiveness;
	fault.bias_deg = Vec3f{1.f, 1.f, 1.f} * o.fault_bias_deg;
	ControlStack stack;
	stack.setParams(p);
	stack.reset();
	SurfaceFaultStage faults;

	Plant plant;
	plant.turn = o.turn_bank_deg != 0.f;
	plant.path_forces = o.path_forces;
	plant.trimThrust(kAlphaTrimRad);
	uint32_t seed = 2463534242u;
	double chi_sq = 0., gamma_sq = 0.;
	const Vec3f x1d{0.f, kAlphaTrimRad, 0.f};
	plant.x1 = x1d + Vec3f{0.57f, -1.43f, 0.57f} * kDegToRad;  // paper's initial errors
	plant.x2 = Vec3f{};
	Setpoint sp{x1d.x, x1d.y, x1d.z, kAirspeed};
	const float fault_time[3] = {15.f, plant.turn ? 25.f : 30.f, plant.turn ? 35.f : 45.f};
	bool fault_on[3] = {false, false, false};
	bool kicked = false;

	RunResult r;
	const float dt = static_cast<float>(kPlantDt) * static_cast<float>(o.plant_steps_per_control);
	const int steps = static_cast<int>(o.duration_s / dt + 0.5f);
	for (int k = 0; k < steps; k++) {
		const float t = static_cast<float>(k) * dt;
		if (o.faults) {
			for (int i = 0; i < 3; i++) {
				if (!fault_on[i] && t >= fault_time[i]) {
					faults.setFromParams(i, SurfaceFault::Wrong, fault);
					fault_on[i] = true;
				}
			}
		}
		if (o.rate_kick_time_s >= 0.f && !kicked && t >= o.rate_kick_time_s) {
			plant.x2 += o.rate_kick_radps;
			kicked = true;
		}
		if (o.bank_step_time_s >= 0.f && t >= o.bank_step_time_s) { sp.mu_rad = o.bank_step_deg * kDegToRad; }
		if (plant.turn) {
			const float ramp = clampf((t - 2.f) / 4.f, 0.f, 1.f);
			sp.mu_rad = o.turn_bank_deg * kDegToRad * ramp;
			sp.alpha_rad = x1d.y + 1.6f * kDegToRad * ramp;
		}
		StackOutput out;
		float chi_dot_true, gamma_dot_true;
		const Measurement m = plant.measure(o.path_estimate, o.accel_noise_mps2, seed);
		plant.truePathRates(plant.x1, plant.gamma, chi_dot_true, gamma_dot_true);
		stack.update(m, sp, dt, out);
		const ControllerStatus &st = stack.status();
		const float chi_err = st.chi_dot_radps - chi_dot_true, gamma_err = st.gamma_dot_radps - gamma_dot_true;
		chi_sq += static_cast<double>(chi_err * chi_err);
		gamma_sq += static_cast<double>(gamma_err * gamma_err);
		r.chi_dot_err_max = std::fmax(r.chi_dot_err_max, std::fabs(chi_err));
		r.gamma_dot_err_max = std::fmax(r.gamma_dot_err_max, std::fabs(gamma_err));
		for (int i = 0; i < 3; i++) {
			const float err = st.error_rad(i);
			const float bound = err >= 0.f ? st.bound_upper_rad(i) : -st.bound_lower_rad(i);
			const float ratio = std::fabs(err) / bound;
			r.max_ratio[i] = std::fmax(r.max_ratio[i], ratio);
			const float after_s = o.bank_step_time_s >= 0.f ? o.bank_step_time_s : fault_time[0];
			if ((o.faults || o.bank_step_time_s >= 0.f) && t >= after_s) {
				r.max_ratio_after[i] = std::fmax(r.max_ratio_after[i], ratio);
			}
			if (st.bound_reached[i]) { r.clamp_steps[i]++; }
			if (ratio > 1.f && r.first_exit_s[i] < 0.f) {
				r.first_exit_s[i] = t;
				r.exit_lower[i] = err < 0.f;
			}
			r.max_abs_u_rad = std::fmax(r.max_abs_u_rad, std::fabs(out.surfaces_rad(i)));
		}
		if (!out.surfaces_rad.isFinite() || !plant.x1.isFinite() || !plant.x2.isFinite()) {
			r.finite = false;
			break;
		}
		r.t.push_back(t);
		r.e.push_back(st.e);
		r.learned.push_back(st.nn_out + st.d_hat);
		r.error.push_back(st.error_rad);
		Vec3f applied;
		faults.apply(out.surfaces_rad, stack.surfaceLimitRad(), applied);
		for (int j = 0; j < o.plant_steps_per_control; j++) { plant.step(applied, static_cast<float>(kPlantDt)); }
	}
	const double n = std::fmax(1., static_cast<double>(r.t.size()));
	r.chi_dot_err_rms = static_cast<float>(std::sqrt(chi_sq / n));
	r.gamma_dot_err_rms = static_cast<float>(std::sqrt(gamma_sq / n));
	r.gamma_end_deg = plant.gamma / kDegToRad;
	return r;
}

void print(const char *label, const RunResult &r)
{
	std::printf("[closed loop] %-34s max |err|/bound mu %.3f alpha %.3f beta %.3f  (clamped steps %d %d %d)\n",
		    label, static_cast<double>(r.max_ratio[0]), static_cast<double>(r.max_ratio[1]),
		    static_cast<double>(r.max_ratio[2]), r.clamp_steps[0], r.clamp_steps[1], r.clamp_steps[2]);
	const char *axis[3] = {"mu", "alpha", "beta"};
	for (int i = 0; i < 3; i++) {
		if (r.first_exit_s[i] >= 0.f) {
			std::printf("[closed loop] %-34s   %s leaves its %s bound first at %.2f s\n", label, axis[i],
				    r.exit_lower[i] ? "lower" : "upper", static_cast<double>(r.first_exit_s[i]));
		}
	}
}

}  // namespace

namespace {

// Largest |e' + k8 e + W^T phi + D^| / |k8 e| over 0.3 s after a body-rate kick at 2 s,
// e' by the forward difference of the logged e. With the model exact and no fault,
// eq. 34 says e' = -k8 e + W~^T phi + D~ and the true F is the nominal F, so
// W~^T phi + D~ = -(W^T phi + D^): the residual is only the sampling's.
float eq34Residual(bool feedforward, int plant_steps_per_control, float &apparent_rate_mu)
{
	RunOptions o;
	o.feedforward = feedforward;
	o.duration_s = 2.5f;
	o.rate_kick_time_s = 2.f;
	o.rate_kick_radps = {0.02f, 0.02f, -0.02f};
	o.plant_steps_per_control = plant_steps_per_control;
	const RunResult r = run(o);
	EXPECT_TRUE(r.finite);
	const Vec3f k8 = StackParams{}.pid.k8;
	float worst = 0.f;
	size_t k0 = 0;
	while (k0 < r.t.size() && r.t[k0] < 2.f - 1e-4f) { k0++; }
	for (size_t k = k0; k + 1 < r.t.size() && r.t[k] < 2.3f; k++) {
		const float h = r.t[k + 1] - r.t[k];
		for (int i = 0; i < 3; i++) {
			const float e_dot = (r.e[k + 1](i) - r.e[k](i)) / h;
			const float scale = std::fabs(k8(i) * r.e[k](i));
			if (scale < 0.2f * std::fabs(k8(i) * r.e[k0](i))) { continue; }  // only while e is large
			const float res = std::fabs(e_dot + k8(i) * r.e[k](i) + r.learned[k](i)) / scale;
			if (std::getenv("FTPPC_TRACE") != nullptr) {
				std::printf("k %zu axis %d e %.4g edot %.4g k8e %.4g learned %.4g res %.3f\n", k, i,
					    static_cast<double>(r.e[k](i)), static_cast<double>(e_dot),
					    static_cast<double>(k8(i) * r.e[k](i)), static_cast<double>(r.learned[k](i)),
					    static_cast<double>(res));
			}
			worst = std::fmax(worst, res);
		}
	}
	const size_t k1 = k0 + static_cast<size_t>(0.02f / (r.t[k0 + 1] - r.t[k0]) + 0.5f);
	apparent_rate_mu = -std::log(r.e[k1].x / r.e[k0].x) / (r.t[k1] - r.t[k0]);
	return worst;
}

}  // namespace

TEST(ClosedLoop, FilteredErrorDecaysAtK8WithFeedForward)
{
	float rate250, rate1k, rate_noff;
	const float res250 = eq34Residual(true, 4, rate250);
	const float res1k = eq34Residual(true, 1, rate1k);
	const float res_noff = eq34Residual(false, 4, rate_noff);
	std::printf("[closed loop] eq. 34 residual |e' + k8 e + W^T phi + D^| / |k8 e|: ff on 250 Hz %.3f, "
		    "ff on 1 kHz %.3f, ff off 250 Hz %.3f\n", static_cast<double>(res250), static_cast<double>(res1k),
		    static_cast<double>(res_noff));
	std::printf("[closed loop] apparent decay rate of e_mu over the first 20 ms: %.1f 1/s (250 Hz), "
		    "%.1f 1/s (1 kHz); k8 = 20\n", static_cast<double>(rate250), static_cast<double>(rate1k));
	// The residual is the zero-order hold's: e' drifts within a sample at about (2 k1 + k8),
	// so it is first order in dt (4x smaller at 4x the rate) and its Richardson extrapolation,
	// the continuous-time residual, is zero: eq. 34 holds exactly.
	const float continuous = (4.f * res1k - res250) / 3.f;
	std::printf("[closed loop] eq. 34 residual extrapolated to continuous time: %.4f\n", static_cast<double>(continuous));
	EXPECT_LT(res250, 0.3f);
	EXPECT_LT(res1k, 0.08f);
	EXPECT_GT(res250 / res1k, 3.f);
	EXPECT_LT(res250 / res1k, 5.f);
	EXPECT_LT(std::fabs(continuous), 0.02f);
	// Without the feed-forward the nominal F (trim moment, xi/eps terms) is not cancelled.
	EXPECT_GT(res_noff, 10.f);
}

namespace {

struct DecayFit {
	Vec3f rate_per_s;      // -slope of the least-squares line through ln|e_i| over the window
	Vec3f max_misfit;      // largest |ln|e_i| - line| in the window (0: a pure exponential)
	int samples{0};
};

// e after a body-rate kick at 2 s, fault-free, model exact, feed-forward on: the decay rate
// of each axis by a log-linear least-squares fit over the first 0.1 s (two time constants
// of k8 = 20 /s, e falls to 14 %; the kick sample itself is the window's first point).
DecayFit fitDecay(int plant_steps_per_control, float k6, bool observer)
{
	RunOptions o;
	o.feedforward = true;
	o.k6 = k6;
	o.observer = observer;
	o.duration_s = 2.2f;
	o.rate_kick_time_s = 2.f;
	o.rate_kick_radps = {0.02f, 0.02f, -0.02f};
	o.plant_steps_per_control = plant_steps_per_control;
	const RunResult r = run(o);
	EXPECT_TRUE(r.finite);
	size_t k0 = 0;
	while (k0 < r.t.size() && r.t[k0] < 2.f - 1e-4f) { k0++; }
	DecayFit f;
	for (int i = 0; i < 3; i++) {
		double n = 0., st = 0., sy = 0., stt = 0., sty = 0.;
		for (size_t k = k0; k < r.t.size() && r.t[k] <= 2.1f + 1e-4f; k++) {
			const double t = static_cast<double>(r.t[k] - r.t[k0]);
			const double y = std::log(std::fabs(static_cast<double>(r.e[k](i))));
			n += 1.;
			st += t;
			sy += y;
			stt += t * t;
			sty += t * y;
		}
		const double slope = (n * sty - st * sy) / (n * stt - st * st);
		const double icpt = (sy - slope * st) / n;
		double misfit = 0.;
		for (size_t k = k0; k < r.t.size() && r.t[k] <= 2.1f + 1e-4f; k++) {
			const double t = static_cast<double>(r.t[k] - r.t[k0]);
			const double y = std::log(std::fabs(static_cast<double>(r.e[k](i))));
			misfit = std::fmax(misfit, std::fabs(y - (icpt + slope * t)));
		}
		f.rate_per_s(i) = static_cast<float>(-slope);
		f.max_misfit(i) = static_cast<float>(misfit);
		f.samples = static_cast<int>(n);
	}
	return f;
}

void printFit(const char *label, int hz, const DecayFit &f)
{
	std::printf("[closed loop] decay of e, %-36s %4d Hz: rate mu %.2f alpha %.2f beta %.2f 1/s"
		    "  (max |ln e - fit| %.4f %.4f %.4f, %d samples)\n", label, hz, static_cast<double>(f.rate_per_s(0)),
		    static_cast<double>(f.rate_per_s(1)), static_cast<double>(f.rate_per_s(2)),
		    static_cast<double>(f.max_misfit(0)), static_cast<double>(f.max_misfit(1)),
		    static_cast<double>(f.max_misfit(2)), f.samples);
}

}  // namespace

// The claim checked: with no fault and the feed-forward on, e decays at rate k8 as eq. 34 predicts.
// Eq. 34 is e' = -k8 e + W~^T phi + D~; with the model exact and fed forward the true F is
// the nominal one, so with nothing learned acting (k6 = 0 keeps W^ = 0, FTC_DOB_EN = 0 keeps
// D^ = 0) it is e' = -k8 e: a pure exponential at k8. Measured directly, by a log-linear fit.
TEST(ClosedLoop, FilteredErrorDecayRateIsK8WithoutLearning)
{
	const Vec3f k8 = StackParams{}.pid.k8;
	const int steps[4] = {1, 2, 4, 8};  // control at 1000, 500, 250, 125 Hz (plant 1 kHz RK4)
	DecayFit fit[4];
	for (int r = 0; r < 4; r++) {
		fit[r] = fitDecay(steps[r], 0.f, false);
		printFit("k6 = 0, observer off (eq. 34: k8)", 1000 / steps[r], fit[r]);
	}
	// The zero-order hold: u0 is computed from e_k and held for dt while the rest of e'
	// (2 k1 k2 s' + k1^2 k2 s and F, which the command cancels only at the sample) moves on,
	// so the sampled loop's rate differs from k8 by a term first order in dt (about
	// k8 k1 dt: e' drifts within the sample at about 2 k1 times the held command, and the
	// hold adds half of it). First order means the deviation doubles with dt: Richardson's
	// 2 rate(1 kHz) - rate(500 Hz) is the continuous-time rate, and the 250 Hz deviation is
	// 4 times the 1 kHz one. That is the 250 Hz tolerance: 4 x (2 % at 1 kHz) = 8 %, +-2 %.
	for (int i = 0; i < 3; i++) {
		const double k8i = static_cast<double>(k8(i));
		const double r1k = static_cast<double>(fit[0].rate_per_s(i));
		const double r500 = static_cast<double>(fit[1].rate_per_s(i));
		const double r250 = static_cast<double>(fit[2].rate_per_s(i));
		const double r125 = static_cast<double>(fit[3].rate_per_s(i));
		const double rate0 = 2. * r1k - r500;
		const double doubling = (r250 - rate0) / (r500 - rate0);
		std::printf("[closed loop] decay of e, axis %d: continuous-time rate (2 r1k - r500) %.3f 1/s = k8 %+.2f %%; "
			    "k8 %+.2f %% at 1 kHz, %+.2f %% at 500 Hz, %+.2f %% at 250 Hz, %+.2f %% at 125 Hz; "
			    "(r250 - r0) / (r500 - r0) = %.2f (2 if first order in dt)\n",
			    i, rate0, 100. * (rate0 - k8i) / k8i, 100. * (r1k - k8i) / k8i, 100. * (r500 - k8i) / k8i,
			    100. * (r250 - k8i) / k8i, 100. * (r125 - k8i) / k8i, doubling);
		// A pure exponential (the log is a line within 2 %) ...
		EXPECT_LT(fit[0].max_misfit(i), 0.02f) << "axis " << i;
		// ... at k8 within 3 % at 1 kHz, and at k8 within 0.5 % in continuous time.
		EXPECT_NEAR(r1k, k8i, 0.03 * k8i) << "axis " << i;
		EXPECT_NEAR(rate0, k8i, 0.005 * k8i) << "axis " << i;
		// 250 Hz: the hold's first-order term (doubling per halving of the rate), within 10 %.
		EXPECT_NEAR(doubling, 2., 0.2) << "axis " << i;
		EXPECT_NEAR(r250, k8i, 0.10 * k8i) << "axis " << i;
		EXPECT_GT(r250, r500);  // the hold speeds the sampled decay, it does not slow it
	}
	// With the learning on (the paper's k6 = 10 and/or the observer) e does not decay at k8:
	// the learned terms answer e within the decay (H2's apparent 27 /s); eq. 34 still holds
	// as an identity (FilteredErrorDecaysAtK8WithFeedForward).
	printFit("k6 = 0, observer on", 1000, fitDecay(1, 0.f, true));
	printFit("k6 = 0, observer on", 250, fitDecay(4, 0.f, true));
	const DecayFit paper1k = fitDecay(1, 10.f, true);
	printFit("paper gains (k6 = 10, observer on)", 1000, paper1k);
	printFit("paper gains (k6 = 10, observer on)", 250, fitDecay(4, 10.f, true));
}

namespace {
// Settling time of axis i: the end of the last control step at which |x~_i| was above
// tol times its initial value (the paper's initial errors), -1 if it never settles.
float settlingTime(const RunResult &r, int i, float tol)
{
	const float band = tol * std::fabs(r.error.front()(i));
	for (size_t k = r.error.size(); k-- > 0;) {
		if (std::fabs(r.error[k](i)) > band) {
			return k + 1 < r.error.size() ? r.t[k + 1] : -1.f;
		}
	}
	return 0.f;
}
}  // namespace

// docs/control-law.md 4.6: the feed-forward speeds fault-free settling (0.22-0.28 s vs
// 0.32-0.50 s there). From the paper's initial errors, no fault, the default gains.
TEST(ClosedLoop, SettlingWithAndWithoutFeedForward)
{
	const char *axis[3] = {"mu", "alpha", "beta"};
	float settle[2][2][3];  // [ff][tolerance 5 %, 2 %][axis], 250 Hz
	float overshoot[2][3];  // [ff][axis], 250 Hz, fraction of the initial error
	for (int ff = 0; ff < 2; ff++) {
		for (int steps : {4, 1}) {
			RunOptions o;
			o.feedforward = ff != 0;
			o.duration_s = 5.f;
			o.plant_steps_per_control = steps;
			const RunResult r = run(o);
			ASSERT_TRUE(r.finite);
			for (int i = 0; i < 3; i++) {
				const float s5 = settlingTime(r, i, 0.05f);
				const float s2 = settlingTime(r, i, 0.02f);
				float os = 0.f;
				for (const Vec3f &e : r.error) { os = std::fmax(os, -e(i) / r.error.front()(i)); }
				std::printf("[closed loop] settling %-16s %4d Hz, %-5s from %+.2f deg: 5 %% band %.3f s, 2 %% band %.3f s"
					    ", max overshoot %.1f %%\n", ff ? "with feed-forward" : "without", 1000 / steps, axis[i],
					    static_cast<double>(r.error.front()(i) / kDegToRad), static_cast<double>(s5),
					    static_cast<double>(s2), static_cast<double>(100.f * os));
				if (steps == 4) {
					settle[ff][0][i] = s5;
					settle[ff][1][i] = s2;
					overshoot[ff][i] = os;
				}
			}
		}
	}
	// What the measurement shows (DESIGN.md 4): with the feed-forward every axis is inside
	// 2 % by 0.32 s with no overshoot worth the name; without it the learning leaves a 4-5 %
	// overshoot on mu and alpha whose tail reaches 2 % only after about 0.6 s. Into the 5 %
	// band the feed-forward is not faster (it removes the overshoot, not the rise time).
	float worst2[2] = {0.f, 0.f};
	for (int ff = 0; ff < 2; ff++) {
		for (int i = 0; i < 3; i++) {
			EXPECT_GT(settle[ff][0][i], 0.f) << axis[i];
			EXPECT_GT(settle[ff][1][i], 0.f) << axis[i];
			worst2[ff] = std::fmax(worst2[ff], settle[ff][1][i]);
		}
	}
	for (int i = 0; i < 3; i++) {
		EXPECT_LT(settle[1][1][i], 0.32f) << axis[i];
		EXPECT_LT(overshoot[1][i], 0.02f) << axis[i];
	}
	EXPECT_GT(overshoot[0][0], 0.03f);
	EXPECT_GT(overshoot[0][1], 0.03f);
	EXPECT_GT(worst2[0], 1.5f * worst2[1]);
	std::printf("[closed loop] settling into 2 %% (250 Hz), worst axis: %.3f s with feed-forward, %.3f s without\n",
		    static_cast<double>(worst2[1]), static_cast<double>(worst2[0]));
}

TEST(ClosedLoop, PidftppcKeepsEveryErrorInsideItsBoundsThroughThePapersFaults)
{
	RunOptions o;
	o.faults = true;
	const RunResult r = run(o);
	print("pidftppc, three faults", r);
	ASSERT_TRUE(r.finite);
	for (int i = 0; i < 3; i++) {
		EXPECT_LT(r.max_ratio[i], 1.f) << "axis " << i;
		EXPECT_EQ(r.clamp_steps[i], 0) << "axis " << i;
	}
}

TEST(ClosedLoop, PidftppcWithFeedForwardThroughThePapersFaults)
{
	RunOptions o;
	o.faults = true;
	o.feedforward = true;
	const RunResult r = run(o);
	print("pidftppc + ff, three faults", r);
	ASSERT_TRUE(r.finite);
	for (int i = 0; i < 3; i++) { EXPECT_LT(r.max_ratio[i], 1.f) << "axis " << i; }
}

TEST(ClosedLoop, LiteralFormThroughThePapersFaults)
{
	RunOptions o;
	o.controller = ControllerType::PidftppcLiteral;
	o.faults = true;
	const RunResult r = run(o);
	print("pidftppc_literal, three faults", r);
	ASSERT_TRUE(r.finite);
	// What this reduced model shows (as the full-plant simulation did): the literal form
	// leaves the bank bound at the rudder fault (45 s) and does not come back, while
	// alpha and beta stay inside.
	EXPECT_GT(r.max_ratio[0], 10.f);
	EXPECT_GE(r.first_exit_s[0], 45.f);
	EXPECT_LT(r.first_exit_s[0], 47.f);
	EXPECT_LT(r.max_ratio[1], 1.f);
	EXPECT_LT(r.max_ratio[2], 1.f);
}

TEST(ClosedLoop, ComparisonControllers)
{
	RunResult faulty[3];
	const ControllerType types[3] = {ControllerType::Bsc, ControllerType::BscSoft, ControllerType::Cascade};
	for (int c = 0; c < 3; c++) {
		RunOptions o;
		o.controller = types[c];
		o.duration_s = 15.f;
		const RunResult clean = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "%s, no fault", controllerName(types[c]));
		print(label, clean);
		ASSERT_TRUE(clean.finite);
		for (int i = 0; i < 3; i++) { EXPECT_LT(clean.max_ratio[i], 1.f) << label << " axis " << i; }
		o.faults = true;
		o.duration_s = 60.f;
		faulty[c] = run(o);
		std::snprintf(label, sizeof label, "%s, three faults", controllerName(types[c]));
		print(label, faulty[c]);
		ASSERT_TRUE(faulty[c].finite);
		EXPECT_LE(faulty[c].max_abs_u_rad, 25.f * kDegToRad + 1e-6f);
	}
	// Fair BSC (K = 20) leaves the bank bound first, at the aileron fault; alpha stays inside.
	EXPECT_GT(faulty[0].max_ratio[0], 1.f);
	EXPECT_GE(faulty[0].first_exit_s[0], 15.f);
	EXPECT_LT(faulty[0].first_exit_s[0], 16.f);
	EXPECT_LT(faulty[0].max_ratio[1], 1.f);
	// The paper's picture (alpha leaves its lower bound) appears with the soft BSC, at the elevator fault.
	EXPECT_GT(faulty[1].max_ratio[1], 1.f);
	EXPECT_TRUE(faulty[1].exit_lower[1]);
	EXPECT_GE(faulty[1].first_exit_s[1], 30.f);
	EXPECT_LT(faulty[1].first_exit_s[1], 31.f);
}

// The open choices of docs/control-law.md, measured on this reduced model through the paper's
// three faults (DESIGN.md quotes these lines). Asserts only what the choice rests on.
namespace {
void printChoice(const char *label, const RunResult &r)
{
	std::printf("[open choice] %-44s worst |err|/bound after the event: mu %.3f alpha %.3f beta %.3f%s\n", label,
		    static_cast<double>(r.max_ratio_after[0]), static_cast<double>(r.max_ratio_after[1]),
		    static_cast<double>(r.max_ratio_after[2]), r.finite ? "" : "  (not finite)");
}
float worst(const RunResult &r) { return std::fmax(r.max_ratio_after[0], std::fmax(r.max_ratio_after[1], r.max_ratio_after[2])); }
}  // namespace

TEST(OpenChoices, NetworkSizeAndWidth)
{
	float chosen = 0.f;
	for (int nodes : {9, 25, 49}) {
		for (float width : {0.5f, 1.f, 2.f}) {
			RunOptions o;
			o.faults = true;
			o.nn_nodes = nodes;
			o.nn_width = width;
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "network N %d width %.1f", nodes, static_cast<double>(width));
			printChoice(label, r);
			if (nodes == 25 && width == 1.f) { chosen = worst(r); }
		}
	}
	// Input scaling: how far s' and the rates reach across the centres.
	for (float sc : {5.f, 80.f}) {
		RunOptions o;
		o.faults = true;
		o.nn_sdot_scale = sc;
		char label[64];
		std::snprintf(label, sizeof label, "network input s'/%.0f (default /20)", static_cast<double>(sc));
		printChoice(label, run(o));
	}
	for (float sc : {0.1f, 2.f}) {
		RunOptions o;
		o.faults = true;
		o.nn_rate_scale_radps = sc;
		char label[64];
		std::snprintf(label, sizeof label, "network input x2/%.1f rad/s (default /0.5)", static_cast<double>(sc));
		printChoice(label, run(o));
	}
	RunOptions off;
	off.faults = true;
	off.k6 = 0.f;
	const RunResult r = run(off);
	printChoice("network off (k6 = 0), observer only", r);
	EXPECT_LT(chosen, 1.f);
}

TEST(OpenChoices, LoopRateAndFilterCutoff)
{
	for (int steps : {10, 4, 2, 1}) {
		RunOptions o;
		o.faults = true;
		o.plant_steps_per_control = steps;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "loop rate %d Hz (forward Euler)", 1000 / steps);
		printChoice(label, r);
		EXPECT_TRUE(r.finite);
		EXPECT_LT(worst(r), 1.f) << label;
	}
	for (float hz : {5.f, 10.f, 20.f, 40.f}) {
		RunOptions o;
		o.faults = true;
		o.lpf_hz = hz;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "Butterworth cutoff %.0f Hz", static_cast<double>(hz));
		printChoice(label, r);
		EXPECT_LT(worst(r), 1.f) << label;  // the choice rests on the cutoff not mattering
	}
}

TEST(OpenChoices, FaultSeverity)
{
	const float sizes[][2] = {{0.7f, 1.f}, {0.5f, 2.f}, {0.3f, 3.f}, {0.2f, 4.f}};
	for (ControllerType c : {ControllerType::Pidftppc, ControllerType::PidftppcLiteral, ControllerType::Bsc,
				 ControllerType::Cascade}) {
		for (const auto &sz : sizes) {
			RunOptions o;
			o.controller = c;
			o.faults = true;
			o.fault_effectiveness = sz[0];
			o.fault_bias_deg = sz[1];
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "%s, faults %.1f / %.0f deg", controllerName(c),
				      static_cast<double>(sz[0]), static_cast<double>(sz[1]));
			printChoice(label, r);
			EXPECT_TRUE(r.finite) << label;
			// Within authority (0.7 / 1 and 0.5 / 2 deg) pidftppc stays inside its bounds;
			// the comparison laws leave them at every size (DESIGN.md section 5 table).
			if (c == ControllerType::Pidftppc && sz[0] >= 0.5f) { EXPECT_LT(worst(r), 1.f) << label; }
			if (c == ControllerType::Bsc || c == ControllerType::Cascade) { EXPECT_GT(worst(r), 1.f) << label; }
		}
	}
}

// A 20 deg bank command at 5 s (through the shaper at its default omega), no fault:
// pidftppc (with and without the feed-forward) and bsc stay inside the prescribed bounds.
TEST(ClosedLoop, BankStepTracking)
{
	for (int c = 0; c < static_cast<int>(ControllerType::Count); c++) {
		for (bool ff : {false, true}) {
			RunOptions o;
			o.controller = static_cast<ControllerType>(c);
			o.feedforward = ff;
			o.duration_s = 10.f;
			o.bank_step_time_s = 5.f;
			o.bank_step_deg = 20.f;
			if (ff && (o.controller != ControllerType::Pidftppc && o.controller != ControllerType::PidftppcLiteral)) {
				continue;  // the option belongs to the pidftppc forms
			}
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "%s%s, 20 deg bank step", controllerName(o.controller), ff ? " + ff" : "");
			print(label, r);
			ASSERT_TRUE(r.finite);
			if (o.controller == ControllerType::Pidftppc || o.controller == ControllerType::Bsc) {
				for (int i = 0; i < 3; i++) { EXPECT_LT(r.max_ratio[i], 1.f) << label << " axis " << i; }
			}
		}
	}
}
// Reference shaper speed: a 20 deg bank step at 5 s, worst ratio from the step on.
TEST(OpenChoices, ReferenceShaperOmega)
{
	float at_default = 0.f, fast_no_ff = 0.f;
	for (float omega : {2.f, 4.f, 8.f}) {
		for (bool ff : {false, true}) {
			RunOptions o;
			o.feedforward = ff;
			o.duration_s = 10.f;
			o.bank_step_time_s = 5.f;
			o.bank_step_deg = 20.f;
			o.ref_omega_radps = omega;
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "pidftppc%s, bank step, shaper %.0f rad/s", ff ? " + ff" : "",
				      static_cast<double>(omega));
			printChoice(label, r);
			if (!ff && omega == StackParams{}.ref_omega_radps) { at_default = worst(r); }
			if (!ff && omega == 8.f) { fast_no_ff = worst(r); }
		}
	}
	EXPECT_LT(at_default, 0.5f);
	EXPECT_GT(fast_no_ff, 1.f);  // why the default is not faster: the paper's law leaves the bound
}

// The paper's three faults in a level 30 deg turn (faults at 15/25/35 s). In the turn the
// rudder trims at about -2.8 deg, so the rudder fault (0.5 u0 + 2 deg) is a 3.4 deg step of
// the surface that carries most of the bank pseudo-control: the observer at the paper's
// k4 = 1.5 /s is too slow to keep the 0.34 deg bank bound. ftc-hil's turn_faults scenario
// shows the same in the JSBSim plant (first exit 35.1 s there too).
TEST(OpenChoices, ObserverGainInATurn)
{
	float paper = 0.f, fast = 0.f;
	for (float k4 : {1.5f, 5.f, 15.f}) {
		RunOptions o;
		o.faults = true;
		o.duration_s = 45.f;
		o.turn_bank_deg = 30.f;
		o.k4 = k4;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "pidftppc, 30 deg turn, faults, k4 %.1f", static_cast<double>(k4));
		printChoice(label, r);
		EXPECT_TRUE(r.finite);
		if (k4 == 1.5f) { paper = worst(r); }
		if (k4 == 15.f) { fast = worst(r); }
	}
	for (float bank : {10.f, -30.f}) {
		RunOptions o;
		o.faults = true;
		o.duration_s = 45.f;
		o.turn_bank_deg = bank;
		const RunResult r = run(o);
		char label[64];
		std::snprintf(label, sizeof label, "pidftppc, %.0f deg turn, faults, k4 1.5", static_cast<double>(bank));
		printChoice(label, r);
	}
	for (float k4 : {1.5f, 15.f}) {
		for (float eff : {0.5f, 0.3f}) {
			RunOptions o;  // straight flight, the paper's profile
			o.faults = true;
			o.k4 = k4;
			o.fault_effectiveness = eff;
			o.fault_bias_deg = eff < 0.4f ? 3.f : 2.f;
			const RunResult r = run(o);
			char label[64];
			std::snprintf(label, sizeof label, "pidftppc, straight, faults %.1f / %.0f deg, k4 %.1f",
				      static_cast<double>(eff), static_cast<double>(o.fault_bias_deg), static_cast<double>(k4));
			printChoice(label, r);
			if (eff == 0.5f) { EXPECT_LT(worst(r), 1.f) << label; }
		}
	}
	RunOptions b;
	b.controller = ControllerType::Bsc;
	b.faults = true;
	b.duration_s = 45.f;
	b.turn_bank_deg = 30.f;
	printChoice("bsc, 30 deg turn, faults", run(b));
	EXPECT_GT(paper, 1.f);
	EXPECT_LT(fast, 1.f);
}

// Recovery after the bound (FTC_RECOV_RATE, DESIGN.md): inside 0.9 of the bound it changes
// nothing; past it, the controller keeps a barrier and the excursion stays small.
TEST(OpenChoices, RecoveryAfterTheBound)
{
	struct Case { const char *name; float bank_deg; float eff; float bias_deg; };
	const Case cases[] = {{"straight, faults 0.5 / 2 deg", 0.f, 0.5f, 2.f},
			      {"30 deg turn, faults 0.5 / 2 deg", 30.f, 0.5f, 2.f},
			      {"straight, faults 0.3 / 3 deg", 0.f, 0.3f, 3.f}};
	for (const Case &c : cases) {
		float by_rate[4] = {};
		const float rates[4] = {0.f, 0.5f, 1.f, 2.f};
		for (int k = 0; k < 4; k++) {
			RunOptions o;
			o.faults = true;
			o.duration_s = c.bank_deg != 0.f ? 45.f : 60.f;
			o.turn_bank_deg = c.bank_deg;
			o.fault_effectiveness = c.eff;
			o.fault_bias_deg = c.bias_deg;
			o.recovery_rate_per_s = rates[k];
			const RunResult r = run(o);
			char label[80];
			std::snprintf(label, sizeof label, "pidftppc, %s, recovery %.1f /s", c.name, static_cast<double>(rates[k]));
			printChoice(label, r);
			ASSERT_TRUE(r.finite);
			by_rate[k] = worst(r);
		}
		if (by_rate[0] < 0.9f) {
			for (int k = 1; k < 4; k++) { EXPECT_EQ(by_rate[k], by_rate[0]) << c.name; }  // never engaged
		} else {
			EXPECT_LT(by_rate[2], 0.6f * by_rate[0]) << c.name;
		}
	}
}

// docs/control-law.md 1 (open): chi', gamma' from the measured acceleration (the core's way) or
// from the model-based eq. 12. The plant's flight path here follows eq. 12 (alpha and beta
// excursions bend it); the stack is handed either the true acceleration (exact or with
// noise) or the acceleration eq. 12 implies with what a controller would know: the nominal
// lift and side force, and thrust known exactly, not at all, or with the lift 10 % off.
TEST(OpenChoices, PathRatesMeasuredVsModel)
{
	struct Est { const char *name; PathEstimate est; float noise; };
	const Est ests[] = {{"measured, exact", PathEstimate::Measured, 0.f},
			    {"measured, noise 0.05 m/s^2", PathEstimate::MeasuredNoisy, 0.05f},
			    {"measured, noise 0.5 m/s^2", PathEstimate::MeasuredNoisy, 0.5f},
			    {"eq. 12, thrust known", PathEstimate::Eq12, 0.f},
			    {"eq. 12, thrust 0", PathEstimate::Eq12NoThrust, 0.f},
			    {"eq. 12, lift 10 % high", PathEstimate::Eq12Lift10, 0.f},
			    {"none (d1 = d2 = 0)", PathEstimate::Zero, 0.f}};
	struct Case { const char *name; float turn_deg; float k4; bool faults; float bank_step_deg; };
	const Case cases[] = {{"straight, paper faults", 0.f, 1.5f, true, 0.f},
			      {"30 deg turn, faults, k4 15", 30.f, 15.f, true, 0.f},
			      {"20 deg bank step, no fault", 0.f, 1.5f, false, 20.f}};
	RunResult results[3][7];
	for (const Case &c : cases) {
		for (const Est &e : ests) {
			RunOptions o;
			o.path_forces = true;
			o.path_estimate = e.est;
			o.accel_noise_mps2 = e.noise;
			o.faults = c.faults;
			o.k4 = c.k4;
			o.turn_bank_deg = c.turn_deg;
			o.duration_s = c.turn_deg != 0.f ? 45.f : (c.faults ? 60.f : 10.f);
			if (c.bank_step_deg != 0.f) {
				o.bank_step_time_s = 5.f;
				o.bank_step_deg = c.bank_step_deg;
			}
			const RunResult r = run(o);
			std::printf("[open choice] path rates, %-27s %-27s d1 err rms %.4f max %.4f, d2 err rms %.4f max %.4f rad/s;"
				    " worst |err|/bound after the event mu %.3f alpha %.3f beta %.3f; gamma at end %.2f deg\n", c.name, e.name,
				    static_cast<double>(r.chi_dot_err_rms), static_cast<double>(r.chi_dot_err_max),
				    static_cast<double>(r.gamma_dot_err_rms), static_cast<double>(r.gamma_dot_err_max),
				    static_cast<double>(r.max_ratio_after[0]), static_cast<double>(r.max_ratio_after[1]),
				    static_cast<double>(r.max_ratio_after[2]), static_cast<double>(r.gamma_end_deg));
			EXPECT_TRUE(r.finite);
			results[&c - cases][&e - ests] = r;
		}
	}
	for (int c = 0; c < 3; c++) {
		const RunResult *r = results[c];
		// Tracking of d1, d2: exact both ways when everything is known; the measured route with
		// estimator-grade noise (0.05 m/s^2) beats eq. 12 without thrust on gamma', and eq. 12
		// with a 10 % lift error is off by about 0.1 g / V = 0.04 rad/s.
		EXPECT_LT(r[0].gamma_dot_err_max, 1e-4f) << cases[c].name;
		EXPECT_LT(r[3].gamma_dot_err_max, 1e-4f) << cases[c].name;
		EXPECT_LT(r[1].gamma_dot_err_rms, 0.6f * r[4].gamma_dot_err_rms) << cases[c].name;
		EXPECT_GT(r[5].gamma_dot_err_rms, 0.03f) << cases[c].name;
		EXPECT_LT(r[2].gamma_dot_err_rms, 0.5f * r[5].gamma_dot_err_rms) << cases[c].name;
		// In the closed loop the choice hardly matters: the observer absorbs a d1/d2 error as
		// a slow disturbance of x1' (every estimate within 0.03 of the exact one).
		for (int e = 1; e < 6; e++) {
			EXPECT_NEAR(worst(r[e]), worst(r[0]), 0.03f) << cases[c].name << " " << ests[e].name;
		}
	}
	// Leaving d1, d2 out altogether does show: in a bank chi' = g tan(mu) / V is large and
	// enters beta' through f1 (the sideslip error of the bank step grows several-fold).
	EXPECT_GT(results[2][6].max_ratio_after[2], 3.f * results[2][0].max_ratio_after[2]);
	EXPECT_GT(results[1][6].max_ratio_after[2], results[1][0].max_ratio_after[2] + 0.03f);
}
