#pragma once
// The numerical constants of the aeroelastic analysis that are not physics: finite-difference steps,
// rounding margins and guards, each with the reason for its value. Solver settings a user may change
// (Newton tolerances, iteration caps, time steps) are options with defaults instead
// (AeroelasticOptions, PeriodicOptions, TimeMarchOptions, WakeCouplingOptions).
namespace cbm::dyn::detail {

/// Forward-difference step relative to the variable's scale (station kinematics per R or Omega R,
/// inflow states, rotor means): near sqrt(machine epsilon) = 1.5e-8 times the scale, where the
/// truncation error (h) and the round-off (eps / h) of a smooth function balance, a little above it
/// because the functions (table look-ups, atan2) are not smoother than that [-].
inline constexpr double kDifferenceStep = 1e-7;
/// Step of the controls' whole-residual differences [rad]: the residual is a sum over the whole
/// blade, so its round-off is larger than a station's; 1e-6 rad keeps it below 1e-8 of the change.
inline constexpr double kControlStep = 1e-6;
/// Smallest scale a difference step is relative to, for variables that may be zero (inflow states
/// of 1e-2 at least) [-].
inline constexpr double kInflowStepFloor = 1e-2;
/// Scaled step (hub or tip displacement / R, rotation [rad]) of the modal and airframe differences
/// of the inertial loads: the loads are polynomial in the motion (quadratic at most), so any step
/// well above round-off and well below the motion's size does [-].
inline constexpr double kMotionStep = 1e-6;
/// Relative steps of the hub-motion derivatives of the inertial loads: central differences of the
/// modal force (exact for its quadratic dependence on the rates) at 1e-3 of Omega (or Omega^2 R), and
/// one-sided ones of the root load at 1e-3 of that (their O(h) error in w is then 1e-6 of it) [-].
inline constexpr double kRateStep = 1e-3;
inline constexpr double kRootRateStep = 1e-3;
/// Floor of a mode's or an airframe shape's scaled size (the largest displacement / R or rotation per
/// unit coordinate), so that a difference step relative to it stays finite [-].
inline constexpr double kScaleFloor = 1e-12;
/// Arc lengths within this fraction of the blade's length are the same point: rounding of sums of
/// element lengths [-].
inline constexpr double kArcRounding = 1e-12;
/// Margin that keeps a station strictly inside the blade (an output cut at the root or the tip would
/// fall on the element boundary's other side), and a lump just outboard of its node's cut [-].
inline constexpr double kArcMargin = 1e-9;
/// Sufficient decrease of the Newton line search (Armijo; 1e-4 is the textbook value: any decrease
/// that is not negligible) [-].
inline constexpr double kArmijo = 1e-4;

}  // namespace cbm::dyn::detail
