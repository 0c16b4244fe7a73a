// STAND-IN (compile check only) of PX4 src/lib/mathlib/mathlib.h -> math/Limits.hpp
#pragma once
namespace math
{
template<typename _Tp>
constexpr _Tp constrain(_Tp val, _Tp min_val, _Tp max_val)
{
	return (val < min_val) ? min_val : ((val > max_val) ? max_val : val);
}
template<typename T>
constexpr T radians(T degrees) { return degrees * (static_cast<T>(3.14159265358979323846) / static_cast<T>(180)); }
} // namespace math
