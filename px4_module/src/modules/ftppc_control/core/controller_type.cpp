#include "controller_type.hpp"

#include <cstring>

namespace ftppc {
namespace {

#if FTPPC_BASELINES
const char *const kNames[] = {"pidftppc", "pidftppc_literal", "bsc", "bsc_soft", "cascade"};
#else
const char *const kNames[] = {"pidftppc"};
#endif
static_assert(sizeof(kNames) / sizeof(kNames[0]) == static_cast<int>(ControllerType::Count), "one name per type");

}  // namespace

const char *controllerName(ControllerType t)
{
	const int i = static_cast<int>(t);
	return (i >= 0 && i < static_cast<int>(ControllerType::Count)) ? kNames[i] : "unknown";
}

bool controllerFromName(const char *name, ControllerType &out)
{
	if (name == nullptr) { return false; }
	for (int i = 0; i < static_cast<int>(ControllerType::Count); i++) {
		if (std::strcmp(name, kNames[i]) == 0) {
			out = static_cast<ControllerType>(i);
			return true;
		}
	}
	return false;
}

}  // namespace ftppc
