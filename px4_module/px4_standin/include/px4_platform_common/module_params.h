// STAND-IN (compile check only) of PX4 platforms/common/include/px4_platform_common/module_params.h
#pragma once
#include <px4_platform_common/param.h>

class ModuleParams
{
public:
	ModuleParams(ModuleParams *parent);
	virtual ~ModuleParams();
	ModuleParams(const ModuleParams &) = delete;
	ModuleParams &operator=(const ModuleParams &) = delete;
protected:
	virtual void updateParams();
	virtual void updateParamsImpl() {}
};
