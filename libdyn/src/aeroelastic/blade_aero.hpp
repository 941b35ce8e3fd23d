#pragma once
// One blade of the rotor at one instant: its modal state -> lifting-line loads -> modal forces, its
// share of the inflow forcing, and the aerodynamic resultants, with the derivatives the harmonic-
// balance Newton needs. All blades are alike; blade k at azimuth psi + 2 pi k / N is blade 0 later.
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aero_names.hpp"
#include "coefficient_source.hpp"
#include "cbm/dyn/beam_system.hpp"
#include "cbm/dyn/blade_model.hpp"
#include "inflow_field.hpp"
#include "modal_model.hpp"

namespace cbm::dyn::detail {

/// The three-node element's quadratic shape functions at xi in [-1, 1] (nodes at -1, 0, 1).
inline std::array<double, 3> quadratic(double xi) { return {0.5 * xi * (xi - 1), 1 - xi * xi, 0.5 * xi * (xi + 1)}; }

/// Controls [rad]: pitch theta0 + theta1c cos psi + theta1s sin psi at the pitch link's hub end, and
/// the shaft angle alpha_s.
struct Controls {
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0, shaft = 0.0;
};
inline double control_pitch(const Controls& c, double psi) {
  return c.theta0 + c.theta1c * std::cos(psi) + c.theta1s * std::sin(psi);
}

/// The lifting-line stations on the beam mesh: `points` Gauss points per beam element over the part of
/// each element outboard of the root cutout.
std::vector<AeroStation> make_stations(const BeamSystem& sys, const BladeModel& blade, const AeroSpec& aero, int points);

/// The interpolation of the model's DOF vectors at the stations (rows u (3), psi (3)).
struct StationModes {
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> G;  // Phi at each station
  std::vector<Vector6d> psi;                                // Psi at each station
  std::vector<Vector6d> steady;                             // q_s at each station
  Eigen::Matrix<double, 6, Eigen::Dynamic> G_tip;           // the same at the tip node
  Vector6d psi_tip = Vector6d::Zero(), steady_tip = Vector6d::Zero();
};
StationModes station_modes(const BeamSystem& sys, const std::vector<AeroStation>& stations, const ModalModel& m);

/// Everything of the rotor and the flight condition that one blade's evaluation needs.
struct BladeAero {
  const BeamSystem* sys = nullptr;
  const ModalModel* modal = nullptr;
  const StationModes* at = nullptr;
  const std::vector<AeroStation>* stations = nullptr;
  const InflowModel* inflow = nullptr;
  /// Added to the inflow model's lambda_i per station and azimuth (the vortex wake's frozen field,
  /// wake_inflow.hpp); null or empty: nothing.
  const InflowField* inflow_field = nullptr;
  AeroEnvironment env;        // V and shaft set per evaluation from Controls::shaft
  double thrust_scale = 1.0;  // rho pi R^2 (Omega R)^2 [N]
  double gravity = 0.0;       // [m/s^2]; 0: no weight
  double pitch_offset = 0.0;  // this blade's pitch offset at the bearing, added to the controls [rad]
};

/// The controls as blade b sees them: its pitch offset added to the collective.
inline Controls blade_controls(const Controls& c, const BladeAero& b) {
  Controls out = c;
  out.theta0 += b.pitch_offset;
  return out;
}

/// Gravity in the rotating frame of a blade at azimuth psi [rad]: vertical in the flight frame, so
/// g (sin a cos psi, -sin a sin psi, -cos a) with a the shaft angle (positive nose up) [m/s^2].
inline Vector3d gravity_rotating(double g, double shaft, double psi) {
  return g * Vector3d(std::sin(shaft) * std::cos(psi), -std::sin(shaft) * std::sin(psi), -std::cos(shaft));
}

/// The motion of the hub beyond the shaft's steady rotation (a manoeuvre, the airframe's vibration),
/// hub-frame components: the hub's angular velocity w [rad/s] and its rate dw [rad/s^2] (body rates,
/// e.g. pitch about y), and the acceleration a of the hub centre [m/s^2] (beyond gravity, which
/// BladeAero::gravity carries). These load the blades through their inertia.
/// With `aero` (the coupled airframe, small vibratory motion) the air sees the motion too: the hub's
/// velocity v [m/s], its angular velocity w and its small rotation theta [rad] from the mean attitude
/// (the free stream turned by -theta). A manoeuvre's attitude and rates change the flight state
/// instead, which its own equations carry.
struct HubMotion {
  Vector3d w = Vector3d::Zero(), dw = Vector3d::Zero(), a = Vector3d::Zero();
  Vector3d v = Vector3d::Zero(), theta = Vector3d::Zero();
  bool aero = false;
};

/// A hub frame vector in the rotating frame of a blade at azimuth psi (x radial, y toward the
/// leading edge, z up; counterclockwise rotation): R(psi)' v.
inline Vector3d hub_to_rotating(const Vector3d& v, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}

/// The inverse: rotating-frame components at azimuth psi back in the hub frame, R(psi) v.
inline Vector3d rotating_to_hub(const Vector3d& v, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

/// The rotating frame's motion at azimuth psi for rotor speed Omega [rad/s] under a hub motion:
/// its angular velocity O = Omega z + w, the rate of O (the rotating components of dw less the
/// transport Omega z x w, since w turns in the rotating frame) and the origin's acceleration.
struct FrameMotion {
  Vector3d O = Vector3d::Zero(), dO = Vector3d::Zero(), a = Vector3d::Zero();
};
inline FrameMotion frame_motion(double omega, const std::optional<HubMotion>& motion, double psi) {
  const HubMotion* hub = motion ? &*motion : nullptr;
  FrameMotion f;
  f.O = Vector3d(0.0, 0.0, omega);
  if (!hub) return f;
  const Vector3d w = hub_to_rotating(hub->w, psi);
  f.O += w;
  f.dO = hub_to_rotating(hub->dw, psi) - Vector3d(0.0, 0.0, omega).cross(w);
  f.a = hub_to_rotating(hub->a, psi);
  return f;
}

/// The acceleration field of the hub motion on the undeformed blade beyond the steady rotation's:
/// a(x) = a0 + A x with A = [dO]x + [O]x^2 - [Omega z]x^2 (rotating frame) [1/s^2].
inline Matrix3d motion_field_matrix(double omega, const FrameMotion& f) {
  auto skew = [](const Vector3d& v) {
    Matrix3d S;
    S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return S;
  };
  const Matrix3d So = skew(f.O), Sz = skew(Vector3d(0.0, 0.0, omega));
  return skew(f.dO) + So * So - Sz * Sz;
}

/// What the air sees of a vibrating hub (HubMotion::aero) at a section at X (rotating frame) of the
/// blade at azimuth psi: the section moves by v + w x X more, and the free stream arrives turned by
/// -theta, as if the section moved by theta x V_free as well (the inflow turns with the disc) [m/s].
inline Vector3d base_velocity(const HubMotion& h, const Vector3d& X, double psi, const AeroEnvironment& env) {
  const double V = flight_speed(env, env.shaft);
  const double Vx = V * std::cos(env.shaft), Vz = V * std::sin(env.shaft);
  const Vector3d free(Vx * std::cos(psi), -Vx * std::sin(psi), Vz);
  return hub_to_rotating(h.v, psi) + hub_to_rotating(h.w, psi).cross(X) + hub_to_rotating(h.theta, psi).cross(free);
}

/// The modal force of a hub motion's acceleration field on the undeformed blade, -M0 (a0 + A x)
/// projected on the modes (ModalModel::gravity_modal, field_modal), at azimuth psi [N m per unit eta].
inline Eigen::VectorXd motion_modal_force(const ModalModel& m, const std::optional<HubMotion>& motion, double psi) {
  const FrameMotion fm = frame_motion(m.omega, motion, psi);
  const Matrix3d A = motion_field_matrix(m.omega, fm);
  Eigen::Matrix<double, 9, 1> a9;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a9(3 * i + j) = A(i, j);
  return -(m.gravity_modal * fm.a + m.field_modal * a9);
}

struct InstantState {
  double psi = 0.0;      // blade azimuth [rad]
  Eigen::VectorXd eta;   // modal coordinates
  Eigen::VectorXd deta;  // d eta / d psi
  Eigen::VectorXd x;     // inflow states
  Controls c;
  /// Where the section coefficients come from (null: the static tables, quasi-steady).
  const CoefficientSource* coefficients = nullptr;
  /// The hub's motion in a manoeuvre or on a vibrating airframe (none: the shaft turns steadily about
  /// a fixed axis).
  std::optional<HubMotion> motion;
};

struct InstantResult {
  Eigen::VectorXd Q;                 // modal force: Phi' (F_aero - F_dead) - control inertia
  Eigen::VectorXd F;                 // this blade's share of the inflow forcing tau
  Vector6d aero = Vector6d::Zero();  // aerodynamic force [N] and moment about the hub centre [N m], rotating frame
  double tip_flap = 0.0;             // out-of-plane (Z) displacement of the tip [m]
  // d/d(eta, eta', x) of Q, F and aero (when asked for); d tip_flap / d eta is at->G_tip row 2.
  Eigen::MatrixXd Q_eta, Q_deta, Q_x, F_eta, F_deta, F_x, A_eta, A_deta, A_x;
  // With a hub motion the air sees (HubMotion::aero), d/d(v, w, theta) of Q, F and aero, rotating-frame
  // components of the hub's velocity, angular velocity and rotation (9 columns; the aerodynamic part
  // only: the inertial part is linear in the motion and the periodic problem has it).
  Eigen::MatrixXd Q_base, F_base, A_base;
};

InstantResult evaluate(const BladeAero& b, const InstantState& s, bool jacobian);

/// Tip response at an instant: flap (Z) [m], lag (aft, -Y) [m], elastic torsion [rad].
inline std::array<double, 3> tip_motion(const BladeAero& b, const InstantState& st) {
  const double dth = control_pitch(st.c, st.psi) - b.modal->collective;
  const Vector6d u = b.at->steady_tip + b.at->psi_tip * dth + b.at->G_tip * st.eta;
  return {u(2), -u(1), u(3) - dth};
}

/// Per-station loads at one instant (for outputs: angle of attack, Mach, normal force, ...).
std::vector<StationLoads> station_results(const BladeAero& b, const InstantState& s);

/// Per-station flow at one instant (what the coefficients are looked up at, and the unsteady models'
/// input).
std::vector<aero::SectionFlow> station_flows(const BladeAero& b, const InstantState& s);

/// Flow parameters of the inflow model for a condition: mu = V cos a_s / (Omega R), lambda_free =
/// -V sin a_s / (Omega R).
RotorFlow rotor_flow(const AeroEnvironment& env, double shaft);

}  // namespace cbm::dyn::detail
