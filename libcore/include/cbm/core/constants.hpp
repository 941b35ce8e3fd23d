#pragma once
// Named physical and unit constants, one place for every library (STYLE.md section 4).
#include <numbers>

namespace cbm {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree [rad]
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;  // [deg/rad]
inline constexpr double kStandardGravity = 9.80665;        // standard acceleration of gravity, 1 g [m/s^2]

}  // namespace cbm
