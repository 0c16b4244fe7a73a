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
