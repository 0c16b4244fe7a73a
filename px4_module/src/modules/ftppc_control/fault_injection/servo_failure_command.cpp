#include "servo_failure_command.hpp"

#include <cmath>

namespace ftppc {

namespace {

// A whole number in [lo, hi] (MAVLink carries these integers in float params).
bool wholeIn(float v, int lo, int hi, int &out)
{
	if (!std::isfinite(v) || v < static_cast<float>(lo) || v > static_cast<float>(hi)) { return false; }
	out = static_cast<int>(std::lround(v));
	return !(std::fabs(v - static_cast<float>(out)) > 0.f);
}

}  // namespace

FailureDecision decodeServoFailure(float unit, float type, float instance, bool injection_enabled,
				   FailureRequest &out)
{
	int unit_i = 0, type_i = 0, instance_i = 0;
	if (!wholeIn(unit, kFailureUnitSystemServo, kFailureUnitSystemServo, unit_i)) {
		return FailureDecision::NotOurs;
	}
	if (!injection_enabled) {
		return FailureDecision::Denied;
	}
	if (!wholeIn(type, 0, 255, type_i) || !wholeIn(instance, 0, kSurfaceCount, instance_i)) {
		return FailureDecision::Unsupported;
	}
	const auto t = static_cast<SurfaceFault>(type_i);
	if (t != SurfaceFault::Ok && t != SurfaceFault::Off && t != SurfaceFault::Stuck && t != SurfaceFault::Wrong) {
		return FailureDecision::Unsupported;
	}
	out.type = t;
	out.mask = instance_i == 0 ? 0x7u : static_cast<uint8_t>(1u << (instance_i - 1));
	return FailureDecision::Accepted;
}

}  // namespace ftppc
