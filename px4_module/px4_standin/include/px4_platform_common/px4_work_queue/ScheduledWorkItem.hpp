// STAND-IN (compile check only) of PX4
// platforms/common/include/px4_platform_common/px4_work_queue/ScheduledWorkItem.hpp
#pragma once
#include <drivers/drv_hrt.h>
#include <px4_platform_common/px4_work_queue/WorkItem.hpp>

namespace px4
{
class ScheduledWorkItem : public WorkItem
{
public:
	void ScheduleDelayed(uint32_t delay_us);
	void ScheduleOnInterval(uint32_t interval_us, uint32_t delay_us = 0);
	void ScheduleClear();
protected:
	ScheduledWorkItem(const char *name, const wq_config_t &config) : WorkItem(name, config) {}
	virtual ~ScheduledWorkItem();
	virtual void print_run_status() override;
private:
	virtual void Run() override = 0;
};
} // namespace px4
