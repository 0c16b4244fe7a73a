// STAND-IN (compile check only) of PX4 platforms/common/include/px4_platform_common/defines.h
#pragma once
#include <cmath>
#define PX4_OK 0
#define PX4_ERROR (-1)
#define PX4_ISFINITE(x) std::isfinite(x)
#define __EXPORT __attribute__((visibility("default")))
