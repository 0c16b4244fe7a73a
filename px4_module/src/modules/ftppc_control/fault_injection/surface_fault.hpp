// The control-surface failure types, numbered as MAVLink's FAILURE_TYPE (and PX4's
// failure_injection topic), so a decoded command and an applied fault share one value.
#pragma once

#include <cstdint>

namespace ftppc {

enum class SurfaceFault : uint8_t { Ok = 0, Off = 1, Stuck = 2, Wrong = 4 };

// Surfaces by index: 0 aileron, 1 elevator, 2 rudder (MAVLink servo instance minus 1).
constexpr int kSurfaceCount = 3;

const char *surfaceFaultName(SurfaceFault type);  // "ok", "off", "stuck", "wrong"

// A FAILURE_TYPE (MAVLink, PX4's failure_injection topic) as a surface fault; false for a
// type the surfaces do not implement (GARBAGE, SLOW, DELAYED, INTERMITTENT, unknown).
bool surfaceFaultFromFailureType(uint8_t failure_type, SurfaceFault &out);

}  // namespace ftppc
