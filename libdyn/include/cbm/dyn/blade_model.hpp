#pragma once
// The blade as the dynamics sees it: spanwise stations of 6x6 stiffness and mass (VABS order, about
// the beam reference axis), the axis geometry, the root joint and an optional tip mass. Plain values;
// no solver state. Units: SI in the examples, any consistent system works.
#include <optional>
#include <string>
#include <vector>

#include "cbm/core/types.hpp"

namespace cbm::dyn {

/// One spanwise station. Matrices about the reference axis point of the section, VABS ordering:
/// strains (eps11, 2eps12, 2eps13, kappa1, kappa2, kappa3), loads (F1, F2, F3, M1, M2, M3).
struct Station {
  double r = 0.0;                         // normalised arc length along the axis, 0 root .. 1 tip [-]
  Matrix6d stiffness = Matrix6d::Zero();  // Timoshenko 6x6 [N, N m, N m^2]
  Matrix6d mass = Matrix6d::Zero();       // 6x6 mass per length [kg/m, kg, kg m]
  double twist_deg = 0.0;                 // built-in twist of the section axes about x1, nose up [deg]
};

enum class RootType { Clamped, Articulated };

/// Hinge axes are the rotating-frame axes at the hinge: flap about y (in plane, normal to the
/// radial direction), lag about z (rotor axis), pitch about x (radial).
struct RootJoint {
  RootType type = RootType::Clamped;
  double flap_hinge = 0.0;  // distance of the flap hinge from the rotation axis [m]
  double lag_hinge = 0.0;   // distance of the lag hinge from the rotation axis [m]
  /// Articulated: false for a flap hinge only (the lag rotation stays locked), as the classical
  /// flapping-blade cases and many model rotors have it.
  bool lag_released = true;
  double flap_spring = 0.0;  // [N m/rad]
  double lag_spring = 0.0;   // [N m/rad]
  /// Torsional stiffness of the pitch link about the pitch axis [N m/rad]; empty: pitch locked.
  /// The pitch bearing sits outboard of the hinges (articulated) or at the blade root (clamped: a
  /// hingeless rotor's pitch bearing); its hub end is where the control pitch is applied.
  std::optional<double> pitch_link_stiffness;
  double lag_damper = 0.0;  // rotational dashpot about the lag hinge [N m s/rad]
};

/// A concentrated mass at the tip section.
struct TipMass {
  double mass = 0.0;                    // [kg]
  Vector2d offset = Vector2d::Zero();   // (x2, x3) of its centre in the tip section frame [m]
  Vector3d inertia = Vector3d::Zero();  // about its centre, section axes (x1, x2, x3) [kg m^2]
};

/// Mass the sections do not carry (balance and tip weights, fairings, root hardware): a distribution
/// over r/R in [r0, r1) [kg/m], or a lump at r0 = r1 [kg], at (x2, x3) in the section frame [m]. r is
/// the radius over R of the point of the axis: (hub_radius + s) / R at arc length s. Its torsional
/// inertia about its own mass centre is taken as chordwise spread (balance weights, leading- and
/// trailing-edge masses): it adds to the section's polar and lag-rotation inertia (M44 and M66), not
/// to the flapwise one (M55), so the section's mass matrix stays that of a planar section.
struct NonstructuralMass {
  double r0 = 0.0, r1 = 0.0;       // [-]
  double mass = 0.0;               // [kg/m] distributed, [kg] lumped
  double x2 = 0.0, x3 = 0.0;       // [m]
  double torsional_inertia = 0.0;  // about its own mass centre: [kg m^2/m] distributed, [kg m^2] lumped
  /// True for a lump (r0 = r1): mass [kg] and torsional_inertia [kg m^2] are then totals, not per length.
  bool lumped() const { return r1 == r0; }
};

struct BladeModel {
  std::string name;
  std::vector<Station> stations;  // r strictly increasing from 0 to 1
  /// Beam axis points in the blade frame (x radial, y toward the leading edge, z up) [m], joined by
  /// straight segments; empty: straight radial axis from hub_radius to radius.
  std::vector<Vector3d> reference_axis;
  double hub_radius = 0.0;   // rotation axis to the blade root [m]
  double radius = 1.0;       // rotation axis to the blade tip [m]
  double precone_deg = 0.0;  // blade axis tilted up out of the rotor plane, about the root [deg]
  RootJoint root;
  std::optional<TipMass> tip_mass;
  std::vector<NonstructuralMass> nonstructural;
  /// Collective pitch built into the blade outboard of the pitch bearing [deg]: the sections there
  /// are turned about the axis by it, and the pitch link is unstretched at it. The aeroelastic
  /// analysis linearises about the collective this way, so that a flap or lag hinge inboard of the
  /// bearing stays a rotation about the hub's axes (rotation-vector hinge components would tilt with
  /// the pitch). Zero for the in-vacuo modes and the fan plot.
  double collective_deg = 0.0;
};

/// Checks what the FE model relies on; throws cbm::InputError naming `source` and the item.
void validate(const BladeModel& blade, const std::string& source);

/// Linear interpolation of the station data at normalised arc length r in [0, 1].
Station interpolate(const BladeModel& blade, double r);

/// The 6x6 section mass matrix (VABS order, section axes) of a line mass m per length [kg/m] at
/// (x2, x3) [m]: what a distributed non-structural mass adds to the stations' mass.
Matrix6d point_mass_matrix(double m, double x2, double x3);

/// The 6x6 section mass matrix of a distributed non-structural mass: its line mass at (x2, x3) plus
/// its torsional inertia in M44 and M66 (see NonstructuralMass).
Matrix6d nonstructural_mass_matrix(const NonstructuralMass& n);

/// Total mass of the blade: sections and non-structural mass along the axis, tip mass [kg].
double blade_mass(const BladeModel& blade, int samples = 4000);

}  // namespace cbm::dyn
