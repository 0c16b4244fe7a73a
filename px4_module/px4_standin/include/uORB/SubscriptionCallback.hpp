// STAND-IN (compile check only) of PX4 platforms/common/uORB/SubscriptionCallback.hpp
#pragma once
#include <px4_platform_common/px4_work_queue/WorkItem.hpp>
#include <uORB/SubscriptionInterval.hpp>
namespace uORB
{
class SubscriptionCallback : public SubscriptionInterval
{
public:
	SubscriptionCallback(const orb_metadata *meta, uint32_t interval_us = 0, uint8_t instance = 0);
	virtual ~SubscriptionCallback();
	bool registerCallback();
	void unregisterCallback();
};
class SubscriptionCallbackWorkItem : public SubscriptionCallback
{
public:
	SubscriptionCallbackWorkItem(px4::WorkItem *work_item, const orb_metadata *meta, uint8_t instance = 0);
	virtual ~SubscriptionCallbackWorkItem() = default;
};
} // namespace uORB
