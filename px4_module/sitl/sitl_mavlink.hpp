// The generated MAVLink C headers of the project dialect (px4_module/mavlink/ftppc.xml,
// common.xml included), generated at build time into <build>/mavlink/c and put on the
// include path as a SYSTEM directory: they do not build warning-free under -Wall.
#pragma once

#include <ftppc/mavlink.h>

namespace ftppc_sitl {

// This autopilot's MAVLink address (PX4 SITL instance 0 uses the same).
constexpr uint8_t kSystemId = 1;
constexpr uint8_t kComponentId = MAV_COMP_ID_AUTOPILOT1;

// Channels: each has its own sequence counter for packing.
constexpr uint8_t kSimChannel = MAVLINK_COMM_0;
constexpr uint8_t kGcsChannel = MAVLINK_COMM_1;

}  // namespace ftppc_sitl
