// STAND-IN (compile check only) of PX4 platforms/common/uORB/Subscription.hpp
#pragma once
#include <uORB/uORB.h>
namespace uORB
{
class Subscription
{
public:
	Subscription(const orb_metadata *meta = nullptr, uint8_t instance = 0);
	~Subscription();
	bool updated();
	bool update(void *dst);
	bool copy(void *dst);
};
} // namespace uORB
