// The parameter table: one row per StackParams field. Names follow PX4 (<= 16 chars,
// FTC_ prefix), descriptions <= 70 chars; defaults are read from StackParams{} so the
// struct stays the single source of the paper's values.
#include <cstring>

#include "param_table.hpp"

namespace ftppc {
namespace {

constexpr StackParams kDefaults{};

struct Row {
	ParamInfo info;
	float *(*float_ref)(StackParams &);
	int32_t *(*int_ref)(StackParams &);
};

#define FTC_PF(NAME, DESC, FIELD, MIN, MAX, UNIT) \
	{{NAME, DESC, ParamType::Float, kDefaults.FIELD, MIN, MAX, UNIT}, \
	 [](StackParams &p) -> float * { return &p.FIELD; }, nullptr}
#define FTC_PI(NAME, DESC, FIELD, MIN, MAX, UNIT) \
	{{NAME, DESC, ParamType::Int32, static_cast<float>(kDefaults.FIELD), MIN, MAX, UNIT}, \
	 nullptr, [](StackParams &p) -> int32_t * { return &p.FIELD; }}

const Row kRows[] = {
	FTC_PI("FTC_CTRL", "Controller: 0 pidftppc 1 literal 2 bsc 3 bsc_soft 4 cascade", controller, 0.f, 4.f, ""),
	FTC_PF("FTC_SURF_LIM", "Surface deflection limit (aileron, elevator, rudder)", surface_limit_deg, 1.f, 45.f, "deg"),
	FTC_PF("FTC_REF_OMEGA", "Reference shaper natural frequency (critically damped)", ref_omega_radps, 0.5f, 50.f, "rad/s"),

	FTC_PF("FTC_K1", "PID-type filter k1 (double pole of s)", pid.k1, 0.01f, 200.f, "1/s"),
	FTC_PF("FTC_K2", "PID-type filter gain k2", pid.k2, 0.01f, 200.f, ""),
	FTC_PF("FTC_K3", "Predictor gain k3", pid.k3, 0.f, 200.f, "1/s"),
	FTC_PF("FTC_K4", "Disturbance observer gain k4", pid.k4, 0.f, 200.f, "1/s"),
	FTC_PF("FTC_K5", "Prediction-error weight k5 (observer and adaptive law)", pid.k5, 0.f, 200.f, ""),
	FTC_PF("FTC_K6", "Adaptive law rate k6", pid.k6, 0.f, 1000.f, ""),
	FTC_PF("FTC_K7", "Adaptive law sigma modification k7", pid.k7, 0.f, 100.f, ""),
	FTC_PF("FTC_K8_MU", "Filtered-error decay rate k8, bank axis", pid.k8.x, 0.01f, 500.f, "1/s"),
	FTC_PF("FTC_K8_AL", "Filtered-error decay rate k8, angle-of-attack axis", pid.k8.y, 0.01f, 500.f, "1/s"),
	FTC_PF("FTC_K8_BE", "Filtered-error decay rate k8, sideslip axis", pid.k8.z, 0.01f, 500.f, "1/s"),
	FTC_PI("FTC_FF_EN", "Feed forward the nominal model part of F (0 off, 1 on)", pid.feedforward, 0.f, 1.f, ""),
	FTC_PI("FTC_DOB_EN", "Disturbance observer D^ in the law (0 off: diagnosis only)", pid.observer, 0.f, 1.f, ""),
	FTC_PI("FTC_NN_NODES", "RBF network nodes (centres on the input-cube diagonal)", pid.nn_nodes, 1.f, 49.f, ""),
	FTC_PF("FTC_NN_WIDTH", "RBF Gaussian width (scaled inputs)", pid.nn_width, 0.05f, 20.f, ""),
	FTC_PF("FTC_NN_SDOT_SC", "RBF input scale of s' (s' is divided by it)", pid.nn_sdot_scale, 0.01f, 1000.f, "1/s"),
	FTC_PF("FTC_NN_RATE_SC", "RBF input scale of body rates", pid.nn_rate_scale_radps, 0.01f, 10.f, "rad/s"),
	FTC_PF("FTC_LPF_HZ", "Butterworth cutoff of u0 before the network", pid.lpf_cutoff_hz, 0.1f, 100.f, "Hz"),
	FTC_PF("FTC_RECOV_RATE", "Bound recovery: controller envelope shrink rate (0 off)", pid.recovery_rate_per_s, 0.f, 10.f, "1/s"),
	FTC_PF("FTC_AW_SHARE", "Anti-windup: hold Int(s_i) above this saturated share", pid.antiwindup_share, 0.f, 1.f, ""),

	FTC_PF("FTC_ETA_MU", "Prescribed bound decay rate eta, bank", ppf.eta_per_s.x, 0.f, 10.f, "1/s"),
	FTC_PF("FTC_ETA_AL", "Prescribed bound decay rate eta, angle of attack", ppf.eta_per_s.y, 0.f, 10.f, "1/s"),
	FTC_PF("FTC_ETA_BE", "Prescribed bound decay rate eta, sideslip", ppf.eta_per_s.z, 0.f, 10.f, "1/s"),
	FTC_PF("FTC_KL_MU", "Lower bound factor kl, bank", ppf.kl.x, 0.01f, 10.f, ""),
	FTC_PF("FTC_KL_AL", "Lower bound factor kl, angle of attack", ppf.kl.y, 0.01f, 10.f, ""),
	FTC_PF("FTC_KL_BE", "Lower bound factor kl, sideslip", ppf.kl.z, 0.01f, 10.f, ""),
	FTC_PF("FTC_KU_MU", "Upper bound factor ku, bank", ppf.ku.x, 0.01f, 10.f, ""),
	FTC_PF("FTC_KU_AL", "Upper bound factor ku, angle of attack", ppf.ku.y, 0.01f, 10.f, ""),
	FTC_PF("FTC_KU_BE", "Upper bound factor ku, sideslip", ppf.ku.z, 0.01f, 10.f, ""),
	FTC_PF("FTC_EPS0_MU", "Prescribed performance function start eps0, bank", ppf.eps0_deg.x, 0.01f, 90.f, "deg"),
	FTC_PF("FTC_EPS0_AL", "Prescribed performance function start eps0, alpha", ppf.eps0_deg.y, 0.01f, 90.f, "deg"),
	FTC_PF("FTC_EPS0_BE", "Prescribed performance function start eps0, sideslip", ppf.eps0_deg.z, 0.01f, 90.f, "deg"),
	FTC_PF("FTC_EPSI_MU", "Prescribed performance function final epsinf, bank", ppf.epsinf_deg.x, 0.01f, 90.f, "deg"),
	FTC_PF("FTC_EPSI_AL", "Prescribed performance function final epsinf, alpha", ppf.epsinf_deg.y, 0.01f, 90.f, "deg"),
	FTC_PF("FTC_EPSI_BE", "Prescribed performance function final epsinf, sideslip", ppf.epsinf_deg.z, 0.01f, 90.f, "deg"),
	FTC_PF("FTC_PPF_DELTA", "Transform clamp margin: v kept within (1 - delta) of bound", ppf.clamp_delta, 1e-5f, 0.5f, ""),

	FTC_PF("FTC_BSC_K1", "Backstepping attitude gain K1", bsc.k1, 0.01f, 500.f, "1/s"),
	FTC_PF("FTC_BSC_K2", "Backstepping rate gain K2", bsc.k2, 0.01f, 500.f, "1/s"),
	FTC_PF("FTC_BSC_SOFT_K", "Backstepping gains K1 = K2 of the bsc_soft controller", bsc.soft_k, 0.01f, 500.f, "1/s"),
	FTC_PF("FTC_BSC_TAU", "Backstepping filter time constant for x2c'", bsc.tau_s, 0.001f, 1.f, "s"),

	FTC_PF("FTC_CAS_TC_MU", "Cascade attitude time constant, bank", cascade.att_tc_s.x, 0.01f, 10.f, "s"),
	FTC_PF("FTC_CAS_TC_AL", "Cascade attitude time constant, angle of attack", cascade.att_tc_s.y, 0.01f, 10.f, "s"),
	FTC_PF("FTC_CAS_TC_BE", "Cascade attitude time constant, sideslip", cascade.att_tc_s.z, 0.01f, 10.f, "s"),
	FTC_PF("FTC_CAS_P_P", "Cascade roll-rate proportional gain", cascade.rate_p.x, 0.f, 500.f, "1/s"),
	FTC_PF("FTC_CAS_Q_P", "Cascade pitch-rate proportional gain", cascade.rate_p.y, 0.f, 500.f, "1/s"),
	FTC_PF("FTC_CAS_R_P", "Cascade yaw-rate proportional gain", cascade.rate_p.z, 0.f, 500.f, "1/s"),
	FTC_PF("FTC_CAS_P_I", "Cascade roll-rate integral gain", cascade.rate_i.x, 0.f, 500.f, "1/s^2"),
	FTC_PF("FTC_CAS_Q_I", "Cascade pitch-rate integral gain", cascade.rate_i.y, 0.f, 500.f, "1/s^2"),
	FTC_PF("FTC_CAS_R_I", "Cascade yaw-rate integral gain", cascade.rate_i.z, 0.f, 500.f, "1/s^2"),
	FTC_PF("FTC_CAS_P_FF", "Cascade roll-rate feed-forward", cascade.rate_ff.x, 0.f, 500.f, "1/s"),
	FTC_PF("FTC_CAS_Q_FF", "Cascade pitch-rate feed-forward", cascade.rate_ff.y, 0.f, 500.f, "1/s"),
	FTC_PF("FTC_CAS_R_FF", "Cascade yaw-rate feed-forward", cascade.rate_ff.z, 0.f, 500.f, "1/s"),
	FTC_PF("FTC_CAS_IMAX", "Cascade rate integrator limit", cascade.int_max_radps2, 0.f, 1000.f, "rad/s^2"),
	FTC_PF("FTC_CAS_RMAX", "Cascade body-rate set-point limit", cascade.rate_max_radps, 0.01f, 10.f, "rad/s"),
	FTC_PF("FTC_CAS_VTRIM", "Cascade trim airspeed for scaling and allocation", cascade.trim_airspeed_mps, 1.f, 100.f, "m/s"),
	FTC_PF("FTC_TRIM_A", "Aileron trim (cascade)", cascade.trim_deg.x, -45.f, 45.f, "deg"),
	FTC_PF("FTC_TRIM_E", "Elevator trim (cascade)", cascade.trim_deg.y, -45.f, 45.f, "deg"),
	FTC_PF("FTC_TRIM_R", "Rudder trim (cascade)", cascade.trim_deg.z, -45.f, 45.f, "deg"),

	FTC_PF("FTC_SPD_P", "Airspeed hold proportional gain (throttle per m/s)", speed.p_per_mps, 0.f, 10.f, "1/(m/s)"),
	FTC_PF("FTC_SPD_I", "Airspeed hold integral gain", speed.i_per_mps_s, 0.f, 10.f, "1/m"),
	FTC_PF("FTC_THR_TRIM", "Trim throttle (airspeed hold feed-forward)", speed.trim_throttle, 0.f, 1.f, ""),
	FTC_PF("FTC_THR_IMAX", "Airspeed hold integrator limit (throttle)", speed.int_max, 0.f, 1.f, ""),

	FTC_PF("FTC_AF_JX", "Airframe roll inertia Jx", airframe.jx_kgm2, 1e-4f, 1000.f, "kg m^2"),
	FTC_PF("FTC_AF_JY", "Airframe pitch inertia Jy", airframe.jy_kgm2, 1e-4f, 1000.f, "kg m^2"),
	FTC_PF("FTC_AF_JZ", "Airframe yaw inertia Jz", airframe.jz_kgm2, 1e-4f, 1000.f, "kg m^2"),
	FTC_PF("FTC_AF_JXZ", "Airframe product of inertia Jxz (integral of xz dm)", airframe.jxz_kgm2, -1000.f, 1000.f, "kg m^2"),
	FTC_PF("FTC_AF_S", "Wing area", airframe.wing_area_m2, 1e-3f, 100.f, "m^2"),
	FTC_PF("FTC_AF_B", "Wing span", airframe.span_m, 1e-2f, 100.f, "m"),
	FTC_PF("FTC_AF_C", "Mean aerodynamic chord", airframe.chord_m, 1e-3f, 20.f, "m"),
	FTC_PF("FTC_AF_CLL0", "Rolling moment coefficient Cl0", airframe.cl0, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CLLB", "Rolling moment derivative Cl_beta", airframe.clb, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CLLP", "Roll damping Cl_p (p by b/2V)", airframe.clp, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CLLR", "Rolling moment Cl_r (r by b/2V)", airframe.clr, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CLLDA", "Rolling moment per aileron Cl_da", airframe.clda, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CLLDR", "Rolling moment per rudder Cl_dr", airframe.cldr, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CM0", "Pitching moment coefficient Cm0", airframe.cm0, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CMA", "Pitching moment derivative Cm_alpha", airframe.cma, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CMQ", "Pitch damping Cm_q (q by c/2V)", airframe.cmq, -100.f, 100.f, ""),
	FTC_PF("FTC_AF_CMDE", "Pitching moment per elevator Cm_de", airframe.cmde, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CN0", "Yawing moment coefficient Cn0", airframe.cn0, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CNB", "Yawing moment derivative Cn_beta", airframe.cnb, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CNP", "Yawing moment Cn_p (p by b/2V)", airframe.cnp, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CNR", "Yaw damping Cn_r (r by b/2V)", airframe.cnr, -10.f, 10.f, ""),
	FTC_PF("FTC_AF_CNDA", "Yawing moment per aileron Cn_da", airframe.cnda, -10.f, 10.f, "1/rad"),
	FTC_PF("FTC_AF_CNDR", "Yawing moment per rudder Cn_dr", airframe.cndr, -10.f, 10.f, "1/rad"),

};

#undef FTC_PF
#undef FTC_PI

constexpr size_t kRowCount = sizeof(kRows) / sizeof(kRows[0]);

}  // namespace

size_t paramCount() { return kRowCount; }

const ParamInfo &paramInfo(size_t index)
{
	return kRows[index < kRowCount ? index : 0].info;
}

int paramIndex(const char *name)
{
	if (name == nullptr) { return -1; }
	for (size_t i = 0; i < kRowCount; i++) {
		if (std::strcmp(kRows[i].info.name, name) == 0) { return static_cast<int>(i); }
	}
	return -1;
}

float getParam(const StackParams &p, size_t index)
{
	if (index >= kRowCount) { return 0.f; }
	// The accessors only form an address; nothing is written through it here.
	StackParams &mp = const_cast<StackParams &>(p);
	if (kRows[index].float_ref != nullptr) { return *kRows[index].float_ref(mp); }
	return static_cast<float>(*kRows[index].int_ref(mp));
}

bool setParam(StackParams &p, size_t index, float value)
{
	if (index >= kRowCount || !std::isfinite(value)) { return false; }
	const ParamInfo &info = kRows[index].info;
	if (value < info.min_value || value > info.max_value) { return false; }
	if (kRows[index].float_ref != nullptr) {
		*kRows[index].float_ref(p) = value;
	} else {
		const float rounded = std::nearbyint(value);
		if (std::fabs(rounded - value) > 0.f) { return false; }  // whole numbers only, not rounded
		*kRows[index].int_ref(p) = static_cast<int32_t>(rounded);
	}
	return true;
}

}  // namespace ftppc
