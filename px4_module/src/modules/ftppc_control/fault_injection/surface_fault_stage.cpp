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

#include "surface_fault_stage.hpp"

#include <cmath>

namespace ftppc
{

const char *surfaceFaultName(SurfaceFault type)
{
	switch (type) {
	case SurfaceFault::Ok: return "ok";

	case SurfaceFault::Off: return "off";

	case SurfaceFault::Stuck: return "stuck";

	case SurfaceFault::Wrong: return "wrong";
	}

	return "?";
}

bool surfaceFaultFromFailureType(uint8_t failure_type, SurfaceFault &out)
{
	switch (failure_type) {
	case static_cast<uint8_t>(SurfaceFault::Ok): out = SurfaceFault::Ok; return true;

	case static_cast<uint8_t>(SurfaceFault::Off): out = SurfaceFault::Off; return true;

	case static_cast<uint8_t>(SurfaceFault::Stuck): out = SurfaceFault::Stuck; return true;

	case static_cast<uint8_t>(SurfaceFault::Wrong): out = SurfaceFault::Wrong; return true;

	default: return false;
	}
}

void SurfaceFaultStage::set(int surface, SurfaceFault type, float effectiveness, float bias_rad)
{
	if (surface < 0 || surface >= kSurfaceCount) { return; }

	SurfaceFaultState &st = _state[surface];
	st.type = type;
	st.effectiveness = std::isfinite(effectiveness) ? clampf(effectiveness, 0.f, 1.f) : 1.f;
	st.bias_rad = std::isfinite(bias_rad) ? bias_rad : 0.f;
	// Stuck holds what the surface was doing when the fault arrived.
	st.stuck_rad = _last_applied(surface);
}

void SurfaceFaultStage::setFromParams(int surface, SurfaceFault type, const FaultParams &p)
{
	if (surface < 0 || surface >= kSurfaceCount) { return; }

	if (type == SurfaceFault::Wrong) {
		set(surface, type, p.effectiveness(surface), p.bias_deg(surface) * kDegToRad);

	} else {
		set(surface, type, 1.f, 0.f);
	}
}

void SurfaceFaultStage::inject(const FailureRequest &request, const FaultParams &p)
{
	for (int s = 0; s < kSurfaceCount; s++) {
		if (request.mask & (1u << s)) {
			setFromParams(s, request.type, p);
		}
	}
}

void SurfaceFaultStage::apply(const Vec3f &commanded_rad, float limit_rad, Vec3f &applied_rad)
{
	for (int i = 0; i < kSurfaceCount; i++) {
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
	return _state[surface < 0 ? 0 : (surface >= kSurfaceCount ? kSurfaceCount - 1 : surface)];
}

}  // namespace ftppc
