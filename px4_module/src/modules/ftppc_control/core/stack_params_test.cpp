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

#include <cstring>
#include <set>
#include <string>

#include "controller_type.hpp"
#include "param_table.hpp"

using namespace ftppc;

TEST(StackParams, TableNamesAreUniqueShortAndDescribed)
{
	std::set<std::string> names;
	ASSERT_GT(paramCount(), 50u);

	for (size_t i = 0; i < paramCount(); i++) {
		const ParamInfo &p = paramInfo(i);
		const std::string n = p.name;
		EXPECT_LE(n.size(), 16u) << n;
		EXPECT_EQ(n.rfind("FTC_", 0), 0u) << n;
		EXPECT_TRUE(names.insert(n).second) << "duplicate " << n;
		EXPECT_GT(std::strlen(p.description), 5u) << n;
		EXPECT_LE(std::strlen(p.description), 70u) << n;
		EXPECT_LE(p.min_value, p.default_value) << n;
		EXPECT_GE(p.max_value, p.default_value) << n;
		EXPECT_EQ(paramIndex(p.name), static_cast<int>(i));
	}

	EXPECT_EQ(paramIndex("FTC_NOPE"), -1);
	EXPECT_EQ(paramIndex(nullptr), -1);

	for (const char *n : {
		     "FTC_FF_EN", "FTC_K1", "FTC_K8_BE", "FTC_EPS0_AL", "FTC_SURF_LIM", "FTC_SPD_P",
		     "FTC_AF_CLLDR"
	     }) {
		EXPECT_GE(paramIndex(n), 0) << n;
	}

	for (const char *n : {"FTC_CTRL", "FTC_BSC_K1", "FTC_CAS_P_P", "FTC_TRIM_E"}) {
		EXPECT_EQ(paramIndex(n) >= 0, FTPPC_BASELINES == 1) << n;  // a flight build carries none
	}
	EXPECT_EQ(paramIndex("FTC_FLT_A_EFF"), -1);   // the fault-injection part's, added by the shells
	EXPECT_EQ(paramIndex("SYS_FAILURE_EN"), -1);  // PX4's, added by the shells
}

TEST(StackParams, DefaultsArePaperValuesAndRoundTrip)
{
	StackParams p;
	EXPECT_FLOAT_EQ(getParam(p, paramIndex("FTC_K1")), 20.f);
	EXPECT_FLOAT_EQ(getParam(p, paramIndex("FTC_K2")), 11.6f);
	EXPECT_FLOAT_EQ(getParam(p, paramIndex("FTC_K7")), 0.4f);
	EXPECT_FLOAT_EQ(getParam(p, paramIndex("FTC_EPS0_AL")), 4.58f);
	EXPECT_FLOAT_EQ(getParam(p, paramIndex("FTC_EPSI_BE")), 0.29f);
#if FTPPC_BASELINES
	EXPECT_FLOAT_EQ(getParam(p, paramIndex("FTC_BSC_SOFT_K")), 5.f);
	const int ctrl = paramIndex("FTC_CTRL");
	EXPECT_EQ(paramInfo(ctrl).type, ParamType::Int32);
	EXPECT_TRUE(setParam(p, ctrl, 4.f));
	EXPECT_EQ(p.controller, 4);
	EXPECT_FALSE(setParam(p, ctrl, 5.f));
	EXPECT_FALSE(setParam(p, ctrl, 2.5f));
	EXPECT_FALSE(setParam(p, ctrl, 2.0005f));  // refused, not rounded
	EXPECT_EQ(p.controller, 4);
#endif
	const int nodes = paramIndex("FTC_NN_NODES");
	EXPECT_EQ(paramInfo(nodes).type, ParamType::Int32);
	EXPECT_FALSE(setParam(p, nodes, 9.5f));  // whole numbers only, refused rather than rounded
	EXPECT_TRUE(setParam(p, nodes, 9.f));
	EXPECT_EQ(p.pid.nn_nodes, 9);
	const int k8 = paramIndex("FTC_K8_AL");
	EXPECT_TRUE(setParam(p, k8, 33.f));
	EXPECT_FLOAT_EQ(p.pid.k8.y, 33.f);
	EXPECT_FALSE(setParam(p, k8, NAN));
	EXPECT_FALSE(setParam(p, k8, -1.f));
	EXPECT_FALSE(setParam(p, paramCount(), 1.f));
	EXPECT_FLOAT_EQ(p.pid.k8.y, 33.f);
}

// Each row reaches its own field and no other (a row pointing at a neighbour's field, e.g.
// FTC_K8_AL at k8.x, would leave one field unreachable and this fails).
TEST(StackParams, EveryRowWritesOnlyItsOwnField)
{
	for (size_t i = 0; i < paramCount(); i++) {
		const ParamInfo &info = paramInfo(i);
		const float value = info.min_value != info.default_value ? info.min_value : info.max_value;
		ASSERT_NE(value, info.default_value) << info.name;
		StackParams p;
		ASSERT_TRUE(setParam(p, i, value)) << info.name;

		for (size_t j = 0; j < paramCount(); j++) {
			EXPECT_FLOAT_EQ(getParam(p, j), j == i ? value : paramInfo(j).default_value)
					<< "writing " << info.name << " changed " << paramInfo(j).name;
		}
	}
}

TEST(StackParams, ControllerNamesRoundTrip)
{
	for (int i = 0; i < static_cast<int>(ControllerType::Count); i++) {
		ControllerType t;
		ASSERT_TRUE(controllerFromName(controllerName(static_cast<ControllerType>(i)), t));
		EXPECT_EQ(static_cast<int>(t), i);
	}

	ControllerType t;
	EXPECT_FALSE(controllerFromName("pid", t));
	EXPECT_FALSE(controllerFromName(nullptr, t));
#if FTPPC_BASELINES
	EXPECT_STREQ(controllerName(ControllerType::BscSoft), "bsc_soft");
	EXPECT_STREQ(controllerName(ControllerType::PidftppcLiteral), "pidftppc_literal");
#else
	EXPECT_FALSE(controllerFromName("bsc", t));  // a flight build carries pidftppc alone
	EXPECT_STREQ(controllerName(ControllerType::Pidftppc), "pidftppc");
#endif
}
