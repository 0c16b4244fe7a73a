// Output-stage fault injection shared by both shells (control_stack.hpp).
#include "control_stack.hpp"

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
	if (!wholeIn(type, 0, 255, type_i) || !wholeIn(instance, 0, 3, instance_i)) {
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

void SurfaceFaultStage::set(int surface, SurfaceFault type, float effectiveness, float bias_rad)
{
	if (surface < 0 || surface > 2) { return; }
	SurfaceFaultState &st = _state[surface];
	st.type = type;
	st.effectiveness = std::isfinite(effectiveness) ? clampf(effectiveness, 0.f, 1.f) : 1.f;
	st.bias_rad = std::isfinite(bias_rad) ? bias_rad : 0.f;
	// Stuck holds what the surface was doing when the fault arrived.
	st.stuck_rad = _last_applied(surface);
}

void SurfaceFaultStage::setFromParams(int surface, SurfaceFault type, const FaultParams &p)
{
	if (surface < 0 || surface > 2) { return; }
	if (type == SurfaceFault::Wrong) {
		set(surface, type, p.effectiveness(surface), p.bias_deg(surface) * kDegToRad);
	} else {
		set(surface, type, 1.f, 0.f);
	}
}

void SurfaceFaultStage::apply(const Vec3f &commanded_rad, float limit_rad, Vec3f &applied_rad)
{
	for (int i = 0; i < 3; i++) {
		const SurfaceFaultState &st = _state[i];
		float u = std::isfinite(commanded_rad(i)) ? commanded_rad(i) : 0.f;
		switch (st.type) {
		case SurfaceFault::Wrong: u = st.effectiveness * u + st.bias_rad; break;
		case SurfaceFault::Stuck: u = st.stuck_rad; break;
		case SurfaceFault::Off: u = 0.f; break;
		case SurfaceFault::Ok: break;
		}
		applied_rad(i) = clampf(u, -limit_rad, limit_rad);
	}
	_last_applied = applied_rad;
}

const SurfaceFaultState &SurfaceFaultStage::state(int surface) const
{
	return _state[surface < 0 ? 0 : (surface > 2 ? 2 : surface)];
}

}  // namespace ftppc
