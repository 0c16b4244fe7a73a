#include <gtest/gtest.h>

#include <cmath>

#include "control_stack.hpp"

using namespace ftppc;

namespace {

struct WindPlant {
	AirframeModel model;
	Vec3f x1, x2;
	float gamma{0.f};
	float chi_dot{0.05f}, gamma_dot{0.02f};

	FlightState state() const
	{
		FlightState s;
		s.x1_rad = x1;
		s.x2_radps = x2;
		s.gamma_rad = gamma;
		s.chi_dot_radps = chi_dot;
		s.gamma_dot_radps = gamma_dot;
		s.airspeed_mps = 25.f;
		s.air_density_kgpm3 = 1.2682f;
		return s;
	}
	void step(const Vec3f &u, float h)
	{
		// RK4 on (x1, x2, gamma) with chi', gamma' held.
		auto der = [&](const WindPlant &p, Vec3f &d1, Vec3f &d2, float &dg) {
			const FlightState s = p.state();
			d1 = p.model.x1Dot(s);
			d2 = p.model.x2Dot(s, u);
			dg = p.gamma_dot;
		};
		WindPlant k = *this;
		Vec3f a1, b1, a2, b2, a3, b3, a4, b4;
		float g1, g2, g3, g4;
		der(k, a1, b1, g1);
		k.x1 = x1 + a1 * (0.5f * h); k.x2 = x2 + b1 * (0.5f * h); k.gamma = gamma + g1 * 0.5f * h;
		der(k, a2, b2, g2);
		k.x1 = x1 + a2 * (0.5f * h); k.x2 = x2 + b2 * (0.5f * h); k.gamma = gamma + g2 * 0.5f * h;
		der(k, a3, b3, g3);
		k.x1 = x1 + a3 * h; k.x2 = x2 + b3 * h; k.gamma = gamma + g3 * h;
		der(k, a4, b4, g4);
		x1 += (a1 + a2 * 2.f + a3 * 2.f + a4) * (h / 6.f);
		x2 += (b1 + b2 * 2.f + b3 * 2.f + b4) * (h / 6.f);
		gamma += (g1 + 2.f * g2 + 2.f * g3 + g4) * h / 6.f;
	}
};

Vec3f transformedError(const PrescribedPerformance &ppf, const Vec3f &x1, const Vec3f &x1d, float t, PpfEnvelope &env,
		       PpfTransform &tr)
{
	ppf.envelope(t, env);
	ppf.transform(x1 - x1d, env, tr);
	return tr.s;
}

}  // namespace

// The feed-forward term is the whole nominal F: k2 s'' = F_nom + k2 xi g1 g2 u - k2 xi x1d''.
// Checked against a second difference of s along the model's own trajectory (constant x1d).
TEST(Pidftppc, NominalFeedForwardEqualsModelPartOfK2SDoubleDot)
{
	PrescribedPerformance ppf;
	const float k2 = 11.6f;
	const Vec3f x1d{0.05f, 0.09f, 0.f};
	const Vec3f u{0.01f, -0.12f, 0.005f};
	for (int c = 0; c < 4; c++) {
		WindPlant p;
		p.x1 = x1d + Vec3f{0.004f, -0.01f, 0.003f} * static_cast<float>(c + 1) * 0.5f;
		p.x2 = Vec3f{0.05f, -0.02f, 0.03f} * static_cast<float>(c);
		p.gamma = 0.03f * static_cast<float>(c);
		const float t = 0.5f + static_cast<float>(c);
		const float h = 2e-3f;
		WindPlant pm = p, pp = p;
		// Backwards by integrating with -h (the model is smooth; RK4 error ~h^5).
		pm.step(u, -h);
		pp.step(u, h);
		PpfEnvelope env, envm, envp;
		PpfTransform tr, trm, trp;
		const Vec3f s0 = transformedError(ppf, p.x1, x1d, t, env, tr);
		const Vec3f sm = transformedError(ppf, pm.x1, x1d, t - h, envm, trm);
		const Vec3f sp = transformedError(ppf, pp.x1, x1d, t + h, envp, trp);
		const Vec3f s_ddot = (sp - s0 * 2.f + sm) / (h * h);

		ControlInput in;
		in.state = p.state();
		p.model.kinematics(in.state, in.f1, in.g1);
		in.g2 = p.model.g2(in.state);
		in.x1_dot_radps = p.model.x1Dot(in.state);
		in.ref.x1d_rad = x1d;
		in.env = env;
		in.tr = tr;
		in.model = &p.model;
		const Vec3f err = p.x1 - x1d;
		const Vec3f w = in.x1_dot_radps - err.emult(env.eps_dot).edivide(env.eps);
		const Vec3f f_nom = PidftppcController::nominalF(in, env, tr, k2, w);
		const Mat3f b = (AirframeModel::g1(p.x1) * p.model.g2(in.state)).scaleRows(tr.xi * k2);
		const Vec3f predicted = f_nom + b * u;
		for (int i = 0; i < 3; i++) {
			EXPECT_NEAR(predicted(i), k2 * s_ddot(i), 0.01f * std::fabs(k2 * s_ddot(i)) + 0.5f)
				<< "case " << c << " axis " << i;
		}
	}
}

TEST(Pidftppc, InitialValuesGiveZeroFilteredErrorAndNoLearning)
{
	ControlStack stack;
	StackParams p;
	stack.setParams(p);
	Measurement m{};
	stateFromWindAxes(0.f, 0.f, 0.01f, 0.07f, 0.01f, 25.f, Vec3f{}, m.q_body_to_ned, m.vel_ned_mps);
	m.airspeed_mps = 25.f;
	m.air_density_kgpm3 = 1.2682f;
	const Setpoint sp{0.f, 0.0935f, 0.f, 25.f};
	StackOutput out;
	stack.update(m, sp, 0.004f, out);
	for (int i = 0; i < 3; i++) {
		EXPECT_NEAR(stack.status().e(i), 0.f, 1e-3f);
		EXPECT_NEAR(stack.status().d_hat(i), 0.f, 1e-3f);
		EXPECT_EQ(stack.status().nn_out(i), 0.f);
		EXPECT_LE(std::fabs(out.surfaces_rad(i)), stack.surfaceLimitRad());
	}
	EXPECT_EQ(stack.status().time_s, 0.f);
	// The literal form starts with Int(s) = 0: a large e(0) and a saturated first command.
	p.controller = static_cast<int32_t>(ControllerType::PidftppcLiteral);
	stack.setParams(p);
	stack.update(m, sp, 0.004f, out);
	EXPECT_GT(stack.status().e.norm(), 50.f);
	EXPECT_TRUE(out.saturated[0] || out.saturated[1] || out.saturated[2]);
}
