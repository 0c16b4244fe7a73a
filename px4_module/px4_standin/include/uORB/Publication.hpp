// STAND-IN (compile check only) of PX4 platforms/common/uORB/Publication.hpp
#pragma once
#include <uORB/uORB.h>
namespace uORB
{
template<typename T>
class Publication
{
public:
	Publication(const orb_metadata *meta);
	bool advertise();
	bool publish(const T &data);
};
} // namespace uORB
