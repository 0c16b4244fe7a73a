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
#include <cstring>
#include <string>

#include "fault_params.hpp"

using namespace ftppc;

TEST(FaultParams, RowsNamedDescribedAndInRange)
{
	ASSERT_EQ(faultParamCount(), 6u);

	for (size_t i = 0; i < faultParamCount(); i++) {
		const ParamInfo &p = faultParamInfo(i);
		const std::string n = p.name;
		EXPECT_LE(n.size(), 16u) << n;
		EXPECT_EQ(n.rfind("FTC_FLT_", 0), 0u) << n;
		EXPECT_LE(std::strlen(p.description), 70u) << n;
		EXPECT_LE(p.min_value, p.default_value) << n;
		EXPECT_GE(p.max_value, p.default_value) << n;
		EXPECT_EQ(faultParamIndex(p.name), static_cast<int>(i));
	}

	EXPECT_EQ(faultParamIndex("FTC_K1"), -1);  // the core's, not this table's
	EXPECT_EQ(faultParamIndex(nullptr), -1);
}

TEST(FaultParams, DefaultsAndEveryRowWritesOnlyItsOwnField)
{
	const FaultParams d;
	EXPECT_FLOAT_EQ(getFaultParam(d, faultParamIndex("FTC_FLT_R_EFF")), 0.5f);
	EXPECT_FLOAT_EQ(getFaultParam(d, faultParamIndex("FTC_FLT_R_BIAS")), 2.f);

	for (size_t i = 0; i < faultParamCount(); i++) {
		const ParamInfo &info = faultParamInfo(i);
		EXPECT_FLOAT_EQ(getFaultParam(d, i), info.default_value) << info.name;
		FaultParams p;
		ASSERT_TRUE(setFaultParam(p, i, info.min_value)) << info.name;

		for (size_t j = 0; j < faultParamCount(); j++) {
			EXPECT_FLOAT_EQ(getFaultParam(p, j), j == i ? info.min_value : faultParamInfo(j).default_value)
					<< "writing " << info.name << " changed " << faultParamInfo(j).name;
		}

		EXPECT_FALSE(setFaultParam(p, i, info.max_value + 1.f)) << info.name;
		EXPECT_FALSE(setFaultParam(p, i, NAN)) << info.name;
	}

	FaultParams p;
	EXPECT_FALSE(setFaultParam(p, faultParamCount(), 0.f));
	p.bias_deg.y = -3.f;
	EXPECT_FLOAT_EQ(getFaultParam(p, faultParamIndex("FTC_FLT_E_BIAS")), -3.f);
}
