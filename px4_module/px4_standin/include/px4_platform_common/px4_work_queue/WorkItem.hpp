// STAND-IN (compile check only) of PX4
// platforms/common/include/px4_platform_common/px4_work_queue/WorkItem.hpp and WorkQueueManager.hpp
#pragma once
#include <stdint.h>

namespace px4
{
struct wq_config_t {
	const char *name;
	uint16_t stacksize;
	int8_t relative_priority;
};
namespace wq_configurations
{
// WorkQueueManager.hpp: {"wq:nav_and_controllers", CONFIG_WQ_NAV_AND_CONTROLLERS_STACKSIZE, ...}
extern const wq_config_t nav_and_controllers;
} // namespace wq_configurations

class WorkItem
{
public:
	WorkItem() = delete;
	inline void ScheduleNow();
	virtual void print_run_status();
protected:
	explicit WorkItem(const char *name, const wq_config_t &config);
	virtual ~WorkItem();
	void ScheduleClear();
private:
	virtual void Run() = 0;
};
} // namespace px4
