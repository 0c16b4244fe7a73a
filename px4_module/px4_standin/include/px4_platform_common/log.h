// STAND-IN (compile check only) of PX4 platforms/common/include/px4_platform_common/log.h
// PX4's PX4_INFO/WARN/ERR are printf-style macros (px4_log_modulename); the format
// attribute keeps -Wformat checking as strict as PX4's.
#pragma once
extern "C" void px4_log_modulename(int level, const char *module_name, const char *fmt, ...)
__attribute__((format(printf, 3, 4)));
#define PX4_INFO(FMT, ...) px4_log_modulename(1, MODULE_NAME, FMT, ##__VA_ARGS__)
#define PX4_WARN(FMT, ...) px4_log_modulename(2, MODULE_NAME, FMT, ##__VA_ARGS__)
#define PX4_ERR(FMT, ...) px4_log_modulename(3, MODULE_NAME, FMT, ##__VA_ARGS__)
