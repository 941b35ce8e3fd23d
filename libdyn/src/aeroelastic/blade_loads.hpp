#pragma once
// Blade loads by force summation: at any instant, the aerodynamic loads of the lifting-line stations
// plus the inertial (d'Alembert) loads of the beam's mass points and tip mass in the rotating frame
// (translation, rotation, Coriolis and centrifugal terms of the deflected, moving sections), summed
// from the tip inward. Force summation is exact for the modal motion whatever the number of modes
// (the deflection method would need many modes for root loads), which is why comprehensive analyses
// use it for hub loads (Johnson, Rotorcraft Aeromechanics, ch. 16).
#include <span>
#include <vector>

#include "../inertia.hpp"
#include "blade_aero.hpp"

namespace cbm::dyn::detail {

struct BladeLoads {
  /// What the blade exerts on the hub: force [N] and moment about the hub centre [N m], rotating frame.
  Vector6d root = Vector6d::Zero();
  /// At each cut (element boundary, root to tip): (F1, F2, F3, M1, M2, M3) in the deflected section
  /// frame, VABS order: what the outboard part exerts on the inboard part (F1 > 0 tension) [N, N m].
  std::vector<Vector6d> cuts;
  /// The same at each arc length asked for (`at` of blade_loads), anywhere on the blade.
  std::vector<Vector6d> at;
};

/// Cuts at every element boundary from the root (s = 0) to the last interior boundary [m].
std::vector<double> cut_positions(const BeamSystem& sys);

/// Loads at one instant; `eta2` = d^2 eta / dpsi^2; `aero` the station loads of the same instant
/// (station_results); `at` arc lengths [m] from the root (0 <= s <= length) where section loads are
/// wanted besides the cuts: the deflected axis point and section axes there from the element's shape
/// functions.
BladeLoads blade_loads(const BladeAero& b, const InstantState& s, const Eigen::VectorXd& eta2,
                       const std::vector<StationLoads>& aero, std::span<const double> at = {});

/// A section's state in the rotating frame at an instant.
struct PointState {
  Vector3d x, v, a;  // axis point, its velocity and acceleration relative to the rotating frame
  Matrix3d R;        // section rotation
  Vector3d w, dw;    // angular velocity and acceleration relative to the rotating frame
};

/// A mass point (or lumped body) of the beam placed at an instant: its arc length for the cuts [m],
/// state, undeformed inertia (rotating-frame components) and quadrature weight [m; 1 for a body].
struct PlacedMass {
  double s = 0.0;
  PointState state;
  Inertia in;
  double weight = 1.0;
};

/// The inertial root load of one instant (inertial_root_load) for any hub motion: the mass points
/// placed once, which is the costly part (rotations, interpolation), then only the d'Alembert loads
/// of each frame motion (the Jacobian's differences in the hub's motion).
class InertialRootLoad {
 public:
  InertialRootLoad(const BladeAero& b, const InstantState& st, const Eigen::VectorXd& eta2);
  Vector6d operator()(const std::optional<HubMotion>& motion) const;

 private:
  std::vector<PlacedMass> masses_;
  Vector3d g_;          // gravity, rotating frame [m/s^2]
  double omega_, psi_;  // [rad/s], [rad]
};

/// The root load (what the blade exerts on the hub, rotating frame, about the hub centre) of the
/// inertial loads and the weight alone: blade_loads(...).root less the aerodynamic part, which
/// InstantResult::aero carries (the harmonic balance's hub loads on a coupled airframe).
Vector6d inertial_root_load(const BladeAero& b, const InstantState& s, const Eigen::VectorXd& eta2);

}  // namespace cbm::dyn::detail
