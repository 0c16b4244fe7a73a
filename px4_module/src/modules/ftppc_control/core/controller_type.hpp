// The attitude controllers the stack can fly (FTC_CTRL) and their names, as the shells,
// the logs and the harness spell them. A flight build (FTPPC_BASELINES 0) has pidftppc alone.
#pragma once

#include <cstdint>

#include "build_options.hpp"

namespace ftppc {

enum class ControllerType : int32_t {
	Pidftppc = 0,         // the paper's law with docs/control-law.md section 4 corrections
#if FTPPC_BASELINES
	PidftppcLiteral = 1,  // the law exactly as the paper writes it (reference only)
	Bsc = 2,              // backstepping, K1 = K2 = 20 (paper's comparison, fair gains)
	BscSoft = 3,          // backstepping, K = 5
	Cascade = 4,          // PX4-style attitude P -> rate PI + FF with airspeed scaling
	Count = 5
#else
	Count = 1
#endif
};

const char *controllerName(ControllerType t);              // "pidftppc", "bsc", ...
bool controllerFromName(const char *name, ControllerType &out);

}  // namespace ftppc
