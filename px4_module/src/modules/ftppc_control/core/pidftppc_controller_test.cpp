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

#include <gtest/gtest.h>

#include <cmath>

#include "control_stack.hpp"
#include "reduced_plant.hpp"

using namespace ftppc;
using ftppc::test::ReducedPlant;

namespace
{

// The reduced plant with the flight path turning at a held chi', gamma'.
ReducedPlant windPlant()
{
	ReducedPlant p;
	p.chi_dot_held_radps = 0.05f;
	p.gamma_dot_held_radps = 0.02f;
	return p;
}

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
		ReducedPlant p = windPlant();
		p.x1 = x1d + Vec3f{0.004f, -0.01f, 0.003f} * static_cast<float>(c + 1) * 0.5f;
		p.x2 = Vec3f{0.05f, -0.02f, 0.03f} * static_cast<float>(c);
		p.gamma = 0.03f * static_cast<float>(c);
		const float t = 0.5f + static_cast<float>(c);
		const float h = 2e-3f;
		ReducedPlant pm = p, pp = p;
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
#if FTPPC_BASELINES
	// The literal form starts with Int(s) = 0: a large e(0) and a saturated first command.
	p.controller = static_cast<int32_t>(ControllerType::PidftppcLiteral);
	stack.setParams(p);
	stack.update(m, sp, 0.004f, out);
	EXPECT_GT(stack.status().e.norm(), 50.f);
	EXPECT_TRUE(out.saturated[0] || out.saturated[1] || out.saturated[2]);
#endif
}
