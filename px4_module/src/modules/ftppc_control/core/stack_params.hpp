// Every user-settable value of the control stack, in the units of its parameter row
// (angles the user types are in degrees, as PX4 parameters are). Defaults are the
// paper's section 4 values and docs/airframe.md's airframe; the table in
// stack_params.cpp names each field once (FTC_ prefix, <= 16 chars).
#pragma once

#include <cstdint>

#include "math3.hpp"

namespace ftppc {

// Airframe numbers for the model terms f2 and g2 (docs/airframe.md). No mass: the law
// takes chi' and gamma' from the measured acceleration, not from the forces (eq. 12).
struct AirframeParams {
	float jx_kgm2{0.8244f}, jy_kgm2{1.135f}, jz_kgm2{1.759f}, jxz_kgm2{0.1204f};
	float wing_area_m2{0.55f}, span_m{2.8956f}, chord_m{0.18994f};
	// Rolling moment (Cl_), pitching (Cm_), yawing (Cn_); p, r by b/(2V), q by c/(2V).
	float cl0{0.f}, clb{-0.12f}, clp{-0.26f}, clr{0.14f}, clda{0.08f}, cldr{0.105f};
	float cm0{-0.02338f}, cma{-0.38f}, cmq{-3.6f}, cmde{-0.5f};
	float cn0{0.f}, cnb{0.25f}, cnp{0.022f}, cnr{-0.35f}, cnda{0.06f}, cndr{-0.032f};
};

// Prescribed performance function per axis (mu, alpha, beta); eps in degrees.
struct PpfParams {
	Vec3f eta_per_s{0.2f, 0.2f, 0.2f};
	Vec3f kl{0.6f, 0.6f, 0.6f};
	Vec3f ku{0.6f, 0.6f, 0.6f};
	Vec3f eps0_deg{1.72f, 4.58f, 1.72f};
	Vec3f epsinf_deg{0.57f, 2.29f, 0.29f};
	float clamp_delta{0.01f};  // v is clamped to (-kl(1-delta), ku(1-delta))
};

struct PidftppcParams {
	float k1{20.f}, k2{11.6f}, k3{2.f}, k4{1.5f}, k5{3.2f}, k6{10.f}, k7{0.4f};
	Vec3f k8{20.f, 20.f, 20.f};
	int32_t feedforward{0};       // 1: feed forward the nominal part of F (docs/control-law.md 4.6)
	int32_t observer{1};          // 0: D^ = 0 in the law (diagnosis: with k6 = 0 nothing learned acts,
	                              // and eq. 34 predicts e' = -k8 e exactly; DESIGN.md 4)
	int32_t nn_nodes{25};         // RBF centres on the diagonal of the input cube
	float nn_width{1.f};          // Gaussian width w_j (inputs are scaled to about [-1, 1])
	float nn_sdot_scale{20.f};    // s' is divided by this before it enters the network
	float nn_rate_scale_radps{0.5f};
	float lpf_cutoff_hz{10.f};    // Butterworth on u0 before it enters the network
	float antiwindup_share{0.05f};// hold Int(s_i) if a saturated surface carries > this of axis i
	float recovery_rate_per_s{1.f};// > 0: the controller's own envelope widens to keep the error
	                               // at 0.9 of it, then shrinks back to eps(t) at this rate
	                               // (pidftppc only; the literal form never recovers)
};

struct BscParams {
	float k1{20.f}, k2{20.f};
	float soft_k{5.f};            // K1 = K2 of the bsc_soft configuration
	float tau_s{0.02f};           // first-order filter giving x2c'
};

// PX4-style cascade: attitude P -> body-rate PI + FF, allocation by the model's
// effectiveness at trim airspeed, airspeed scaling (V_trim / V)^2.
struct CascadeParams {
	Vec3f att_tc_s{0.25f, 0.25f, 0.25f};  // attitude loop time constants (mu, alpha, beta)
	Vec3f rate_p{15.f, 15.f, 15.f};        // rate error -> angular acceleration, 1/s
	Vec3f rate_i{10.f, 10.f, 10.f};        // 1/s^2
	Vec3f rate_ff{11.5f, 0.5f, 6.9f};      // rate set-point feed-forward (cancels damping), 1/s
	float int_max_radps2{20.f};            // integrator limit (angular acceleration)
	float rate_max_radps{1.5f};
	float trim_airspeed_mps{25.f};
	Vec3f trim_deg{0.f, -6.752f, 0.f};     // surface trims (aileron, elevator, rudder)
};

struct AirspeedHoldParams {
	float p_per_mps{0.05f};
	float i_per_mps_s{0.02f};
	float trim_throttle{0.334f};
	float int_max{0.3f};
};

struct StackParams {
	int32_t controller{0};                 // ControllerType value
	float surface_limit_deg{25.f};
	float ref_omega_radps{4.f};            // critically damped reference shaper (DESIGN.md 5)
	PpfParams ppf;
	PidftppcParams pid;
	BscParams bsc;
	CascadeParams cascade;
	AirspeedHoldParams speed;
	AirframeParams airframe;
};

}  // namespace ftppc
