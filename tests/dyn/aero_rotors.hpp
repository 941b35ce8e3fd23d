#pragma once
// Test rotors for the aeroelastic analysis.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "blades.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/rotor_model.hpp"

namespace cbm::dyn::test {

using aero::InflowKind;
using aero::LinearModel;
using aero::Naca0012Model;

/// A rotor with its aerodynamics, as the rotor layer reads them from one file.
struct AeroRotor : RotorModel {
  AeroelasticInputs in;
};

inline FlightResult analyse_flight(const AeroRotor& r, const FlightSpec& f, const AeroelasticOptions& o = {}) {
  return dyn::analyse_flight(r, r.in, f, o);
}
inline HoverResult analyse_hover(const AeroRotor& r, const HoverSpec& h, const AeroelasticOptions& o = {}) {
  return dyn::analyse_hover(r, r.in, h, o);
}
inline double solidity(const AeroRotor& r) { return dyn::solidity(r, r.in.aero); }

/// Forward flight at mu with the controls given (trim none): theta0, theta1c 1 deg, theta1s, the
/// shaft at -4 deg [deg].
inline FlightSpec given_controls(double mu, double theta0_deg, double theta1s_deg) {
  FlightSpec f;
  f.mu = mu;
  f.shaft_deg = -4;
  f.trim.type = TrimType::None;
  f.trim.theta0_deg = theta0_deg, f.trim.theta1c_deg = 1.0, f.trim.theta1s_deg = theta1s_deg;
  f.trim.controls_given = true;
  return f;
}

/// Largest |a - b| over the harmonics of the six hub-load components [N, N m].
inline double hub_difference(const FlightResult& a, const FlightResult& b) {
  double d = 0.0;
  for (std::size_t c = 0; c < 6; ++c)
    for (std::size_t n = 0; n < a.hub_fixed.c[c].cos.size(); ++n)
      d = std::max({d, std::abs(a.hub_fixed.c[c].cos[n] - b.hub_fixed.c[c].cos[n]),
                    std::abs(a.hub_fixed.c[c].sin[n] - b.hub_fixed.c[c].sin[n])});
  return d;
}

/// Largest |a - b| of the three trimmed controls theta0, theta1c, theta1s [deg].
inline double control_difference(const FlightResult& a, const FlightResult& b) {
  return std::max(
      {std::abs(a.theta0_deg - b.theta0_deg), std::abs(a.theta1c_deg - b.theta1c_deg), std::abs(a.theta1s_deg - b.theta1s_deg)});
}

/// Every blade listed in blade_differences with nominal values (all scales 1, no pitch offset): every
/// blade solved, the blades still identical.
inline void list_every_blade(AeroRotor& r) {
  for (int k = 1; k <= r.blades; ++k) r.differences.push_back({k, 1.0, 1.0, 0.0, {}});
}

/// Rigid uniform blade, flap hinge on the shaft (e = 0) and no lag hinge, rigid controls: the
/// classical flapping blade (VALIDATION.md D1). Lock number gamma = rho a c R^4 / I_beta with
/// I_beta = m R^3 / 3; linear lift slope a, no drag, uniform prescribed inflow lambda_i.
inline AeroRotor flapping_rotor(double gamma, double twist_deg, double lambda_i, int blades = 4, double pitch_axis = 0.25) {
  const double R = 5.0, rpm = 300.0, m = 10.0, rho = 1.225, a = 5.73;
  const double Omega = rpm * 2 * std::numbers::pi / 60;
  AeroRotor r;
  r.name = "flapping";
  r.blades = blades;
  r.nominal_rpm = rpm;
  r.blade = rigid_articulated(0.0, R, Omega, m);
  r.blade.root.lag_released = false;
  const double Ib = m * R * R * R / 3.0;
  const double chord = gamma * Ib / (rho * a * std::pow(R, 4));
  aero::RotorAero& in = r.in.aero;
  in.lifting_line.chord_m = {{0.0, 1.0}, {chord, chord}};
  in.lifting_line.twist_deg = {{0.0, 1.0}, {0.0, twist_deg}};
  in.lifting_line.pitch_axis = {{0.0}, {pitch_axis}};
  in.lifting_line.airfoils.r = {0.0};
  in.lifting_line.airfoils.models = {LinearModel{a, 0.0, false}};
  in.lifting_line.compressibility = false;
  in.air.density = rho;
  in.inflow.kind = InflowKind::Prescribed;
  in.inflow.lambda_i = lambda_i;
  return r;
}

/// The same rigid blade with coincident flap hinge at e R (lag locked), momentum inflow.
inline AeroRotor offset_rotor(double gamma, double twist_deg, double e, InflowKind inflow, int blades = 4) {
  AeroRotor r = flapping_rotor(gamma, twist_deg, 0.0, blades);
  const double R = r.blade.radius;
  const double Omega = r.nominal_rpm * 2 * std::numbers::pi / 60;
  r.blade = rigid_articulated(e, R, Omega, 10.0);
  r.blade.root.lag_released = false;
  r.in.aero.lifting_line.root_cutout = e;
  r.in.aero.inflow.kind = inflow;
  return r;
}

/// A rigid blade clamped at the root (hingeless, rigid controls): the structure takes no part.
inline AeroRotor clamped_rigid_rotor(double chord, int blades = 4) {
  AeroRotor r = flapping_rotor(8.0, 0.0, 0.0, blades);
  const double R = r.blade.radius;
  const double Omega = r.nominal_rpm * 2 * std::numbers::pi / 60;
  r.blade = rigid_articulated(0.0, R, Omega, 10.0);
  r.blade.root.type = RootType::Clamped;
  r.in.aero.lifting_line.chord_m = {{0.0, 1.0}, {chord, chord}};
  return r;
}

/// An elastic articulated four-bladed rotor of UH-60A-like proportions (uniform blade: R = 8 m,
/// c = 0.53 m, m = 10 kg/m with the mass centre 2 cm ahead of the axis and polar inertia 0.2 kg m,
/// EI_flap 2e5, EI_lag 4e6, GJ 1.5e5 N m^2), coincident hinges at 0.05R, pitch link 8e4 N m/rad, lag
/// damper 5e3 N m s/rad, -12 deg linear twist, NACA 0012 built-in, uniform inflow. Test rotor only.
inline AeroRotor elastic_rotor(InflowKind inflow = InflowKind::Uniform, int blades = 4) {
  Uniform u;
  u.length = 8.0 * 0.95;
  u.m = 10.0;
  u.EI_flap = 2e5;
  u.EI_lag = 4e6;
  u.GJ = 1.5e5;
  u.EA = 5e8;
  u.GA = 1e8;
  u.x2c = 0.02;
  u.i22 = 0.05;
  u.i33 = 0.15;
  AeroRotor r;
  r.name = "elastic";
  r.blades = blades;
  r.nominal_rpm = 258.0;
  r.blade = uniform_blade(u, 0.4);
  r.blade.root.type = RootType::Articulated;
  r.blade.root.flap_hinge = r.blade.root.lag_hinge = 0.4;
  r.blade.root.pitch_link_stiffness = 8e4;
  r.blade.root.lag_damper = 5e3;
  aero::RotorAero& in = r.in.aero;
  in.lifting_line.chord_m = {{0.0, 1.0}, {0.53, 0.53}};
  in.lifting_line.twist_deg = {{0.0, 1.0}, {9.0, -3.0}};
  in.lifting_line.root_cutout = 0.15;
  in.lifting_line.airfoils.r = {0.0};
  in.lifting_line.airfoils.models = {Naca0012Model{true}};
  in.air.density = 1.225;
  in.inflow.kind = inflow;
  return r;
}

}  // namespace cbm::dyn::test
