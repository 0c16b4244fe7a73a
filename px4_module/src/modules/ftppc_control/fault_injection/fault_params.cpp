// The FTC_FLT_* rows: defaults are read from FaultParams{}, so the struct is the one
// source of the fault sizes.
#include "fault_params.hpp"

#include <cmath>
#include <cstring>

namespace ftppc {
namespace {

constexpr FaultParams kDefaults{};

struct Row {
	ParamInfo info;
	float *(*ref)(FaultParams &);
};

#define FTC_FLT(NAME, DESC, FIELD, MIN, MAX, UNIT) \
	{{NAME, DESC, ParamType::Float, kDefaults.FIELD, MIN, MAX, UNIT}, \
	 [](FaultParams &p) -> float * { return &p.FIELD; }}

const Row kRows[] = {
	FTC_FLT("FTC_FLT_A_EFF", "Injected WRONG fault: aileron effectiveness", effectiveness.x, 0.f, 1.f, ""),
	FTC_FLT("FTC_FLT_A_BIAS", "Injected WRONG fault: aileron bias", bias_deg.x, -45.f, 45.f, "deg"),
	FTC_FLT("FTC_FLT_E_EFF", "Injected WRONG fault: elevator effectiveness", effectiveness.y, 0.f, 1.f, ""),
	FTC_FLT("FTC_FLT_E_BIAS", "Injected WRONG fault: elevator bias", bias_deg.y, -45.f, 45.f, "deg"),
	FTC_FLT("FTC_FLT_R_EFF", "Injected WRONG fault: rudder effectiveness", effectiveness.z, 0.f, 1.f, ""),
	FTC_FLT("FTC_FLT_R_BIAS", "Injected WRONG fault: rudder bias", bias_deg.z, -45.f, 45.f, "deg"),
};

#undef FTC_FLT

constexpr size_t kRowCount = sizeof(kRows) / sizeof(kRows[0]);

}  // namespace

size_t faultParamCount() { return kRowCount; }

const ParamInfo &faultParamInfo(size_t index)
{
	return kRows[index < kRowCount ? index : 0].info;
}

int faultParamIndex(const char *name)
{
	if (name == nullptr) { return -1; }
	for (size_t i = 0; i < kRowCount; i++) {
		if (std::strcmp(kRows[i].info.name, name) == 0) { return static_cast<int>(i); }
	}
	return -1;
}

float getFaultParam(const FaultParams &p, size_t index)
{
	if (index >= kRowCount) { return 0.f; }
	// The accessor only forms an address; nothing is written through it here.
	return *kRows[index].ref(const_cast<FaultParams &>(p));
}

bool setFaultParam(FaultParams &p, size_t index, float value)
{
	if (index >= kRowCount || !std::isfinite(value)) { return false; }
	const ParamInfo &info = kRows[index].info;
	if (value < info.min_value || value > info.max_value) { return false; }
	*kRows[index].ref(p) = value;
	return true;
}

}  // namespace ftppc
