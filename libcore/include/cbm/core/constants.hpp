#pragma once
// Named physical and unit constants, one place for every library (STYLE.md section 4).
#include <numbers>

namespace cbm {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = std::numbers::pi / 180.0;       // one degree [rad]
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;  // [deg/rad]
/// Degrees to radians and back, rounded as deg * pi / 180 and rad * 180 / pi (the form every library
/// used before these were shared, so that results stay the same to the last bit).
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
/// Radians [rad] to degrees [deg]: rad * 180 / pi.
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
inline constexpr double kStandardGravity = 9.80665;  // standard acceleration of gravity, 1 g [m/s^2]

/// A positive floor for a denominator (or a logarithm's argument) that is exactly zero only for
/// degenerate input: two coincident points, a zero-length interval, an empty drawing. 1e-300 lies
/// far below any quantity of the toolkit in SI units (lengths of 1e-9 m, forces of 1e-6 N) and above
/// the smallest normal double (2.2e-308), so x / max(d, kTinyPositive) is finite (and a clamped
/// parameter stays in range) where x / d would be NaN or inf, and equals x / d whenever d is real.
inline constexpr double kTinyPositive = 1e-300;

}  // namespace cbm
