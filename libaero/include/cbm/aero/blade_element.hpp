#pragma once
// Blade-element (lifting-line) aerodynamics of one spanwise station of the deflected, moving blade.
//
// Kinematics (rotating frame: X radial, Y toward the leading edge, Z up the shaft, rotation +Omega
// about Z; FORMATS.md section 7): the station's axis point x = X0 + u and its section axes R(psi) A0
// come from the beam DOFs (u, psi = rotation vector) interpolated at the station; velocities relative
// to the rotating frame du/dt and omega = T(psi) dpsi/dt. The air moves with (V cos a_s, 0, V sin a_s)
// in the hub frame plus the induced velocity lambda_i Omega R down the shaft. The relative wind W =
// air - (velocity of the point) is taken at the three-quarter-chord point (so pitch and torsion rates
// change the angle of attack, as thin-airfoil quasi-steady theory has it), split into the section
// plane (w2 along the chord toward the leading edge, w3 normal to it) and the radial component w1:
//   alpha = atan2(w3, -w2) on the whole circle (reverse flow included), U = sqrt(w2^2 + w3^2),
//   Mach = U / a (yawed-flow independence: only the velocity normal to the blade axis counts).
// Lift (F_tiploss q c cl) perpendicular to the in-plane wind, drag q c cd along the wind including its
// radial part (radial drag of yawed flow, q = rho U^2 / 2, drag on U W), moment q c^2 cm about the
// quarter chord; forces act at the quarter chord (the aerodynamic centre).
#include <array>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "cbm/core/types.hpp"
#include "cbm/aero/rotor_aero.hpp"

namespace cbm::aero {

/// Where a lifting-line station sits and how its section is turned, undeformed (the rotating frame of
/// FORMATS.md section 7). The structure that carries it adds where it is on its mesh.
struct SectionGeometry {
  double r = 0.0;                      // (hub_radius + s) / R [-]
  Vector3d X0 = Vector3d::Zero();      // undeformed axis point, rotating frame [m]
  Matrix3d A0 = Matrix3d::Identity();  // undeformed aerodynamic axes (e1 axis, e2 chord toward LE)
  double chord = 0.0;                  // [m]
  double x2_ac = 0.0;                  // aerodynamic centre along e2 from the axis [m]
  double x2_34 = 0.0;                  // three-quarter-chord point along e2 from the axis [m]
  double twist = 0.0;                  // aerodynamic twist [rad] (already in A0; kept for outputs)
};

/// Interpolated beam state at a station (rotating-frame components).
struct StationKinematics {
  Vector3d u = Vector3d::Zero();     // displacement [m]
  Vector3d psi = Vector3d::Zero();   // rotation vector [rad]
  Vector3d du = Vector3d::Zero();    // velocity [m/s]
  Vector3d dpsi = Vector3d::Zero();  // rate of the rotation vector [rad/s]
};

/// What the whole rotor shares at one instant.
struct AeroEnvironment {
  double omega = 0.0;             // rotor speed [rad/s]
  double radius = 1.0;            // R [m]
  double density = 1.225;         // [kg/m^3]
  double speed_of_sound = 340.3;  // [m/s]
  double V = 0.0;                 // flight speed [m/s] (unless held_mu is set)
  double shaft = 0.0;             // alpha_s [rad]
  int blades = 1;
  TipLoss tip_loss = TipLoss::None;
  const AirfoilDistribution* airfoils = nullptr;
  /// Set: the advance ratio is held and the speed follows the shaft angle, V = mu Omega R / cos(alpha_s)
  /// (a propulsive trim at a given mu, FORMATS.md section 7).
  std::optional<double> held_mu;
};

/// The flight speed at a shaft angle [m/s]: V, or mu Omega R / cos(alpha_s) with mu held.
inline double flight_speed(const AeroEnvironment& env, double shaft) {
  return env.held_mu ? *env.held_mu * env.omega * env.radius / std::cos(shaft) : env.V;
}

/// Where the aerodynamic centre is: radius over R and azimuth offset from the blade's azimuth, for
/// the inflow lookup.
struct StationPosition {
  double rb = 0.0;    // distance from the shaft over R [-]
  double dpsi = 0.0;  // azimuth of the point minus the blade azimuth [rad]
};
/// The position of the station's deflected aerodynamic centre (X0 + u + R(psi) x2_ac e2) at one instant: its
/// distance from the shaft over `radius` (R [m]) and its azimuth atan2(y, x) in the rotating frame [rad].
StationPosition station_position(const SectionGeometry& st, const StationKinematics& k, double radius);

struct StationLoads {
  Vector3d force = Vector3d::Zero();       // aerodynamic force per length, rotating frame [N/m]
  Vector3d moment = Vector3d::Zero();      // moment per length about the axis point [N m/m]
  Vector3d moment_gen = Vector3d::Zero();  // generalised moment on the rotation-vector DOFs T' m [N m/m]
  Vector3d hub_moment = Vector3d::Zero();  // moment per length about the hub centre [N m/m]
  double alpha = 0.0;                      // angle of attack [rad]
  double mach = 0.0;                       // [-]
  AirfoilCoefficients coef;                // cl, cd, cm at (alpha, Mach)
  double tip_loss = 1.0;                   // Prandtl factor applied to the lift [-]
  double dynamic_pressure = 0.0;           // rho U^2 / 2 [Pa]
};

/// The wind a station sees at one instant and what its coefficients are looked up at.
struct SectionFlow {
  Matrix3d E = Matrix3d::Identity();    // deflected aerodynamic axes (e1 axis, e2 chord toward LE, e3 up)
  Matrix3d T = Matrix3d::Identity();    // tangent of the rotation vector (generalised moments)
  Vector3d x = Vector3d::Zero();        // deflected axis point, rotating frame [m]
  double w1 = 0.0, w2 = 0.0, w3 = 0.0;  // relative wind at the three-quarter chord along e1, e2, e3 [m/s]
  double speed = 0.0;                   // U = |(w2, w3)|, the speed normal to the blade axis [m/s]
  double alpha = 0.0;                   // angle of attack at the three-quarter chord [rad]
  double mach = 0.0;                    // U / speed of sound [-]
  /// q = Omega_e1 c / U: the section's rotation about its own axis relative to the (non-rotating) air
  /// (pitch and torsion rates, and the part of the rotor's rotation a coned or swept section turns
  /// about its axis), nose up [-]; what the unsteady airfoil models take as the pitch rate.
  double pitch_rate = 0.0;
  double tip_loss = 1.0;          // Prandtl factor applied to the lift [-]
  double dynamic_pressure = 0.0;  // rho U^2 / 2 [Pa]
};

/// The flow of a station at blade azimuth psi_blade [rad] with induced inflow ratio lambda_i.
SectionFlow section_flow(const SectionGeometry& st, const StationKinematics& k, double lambda_i, double psi_blade,
                         const AeroEnvironment& env);

/// The loads of a station in that flow with the section coefficients `coef` (the static table's at
/// (alpha, Mach), or an unsteady model's).
StationLoads station_loads(const SectionGeometry& st, const SectionFlow& flow, const AirfoilCoefficients& coef,
                           const AeroEnvironment& env);

/// Loads of a station at blade azimuth psi_blade [rad] with induced inflow ratio lambda_i, with the
/// static coefficients (quasi-steady).
StationLoads station_loads(const SectionGeometry& st, const StationKinematics& k, double lambda_i, double psi_blade,
                           const AeroEnvironment& env);

}  // namespace cbm::aero
