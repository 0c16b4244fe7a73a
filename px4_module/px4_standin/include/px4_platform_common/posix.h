// STAND-IN (compile check only) of PX4 platforms/common/include/px4_platform_common/posix.h
// (POSIX wrappers; the shell uses nothing from it beyond what defines.h gives).
#pragma once
#include <px4_platform_common/defines.h>
