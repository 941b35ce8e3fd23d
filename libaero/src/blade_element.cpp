#include "cbm/aero/blade_element.hpp"

#include <cmath>
#include <numbers>

#include "cbm/core/rotation.hpp"

namespace cbm::aero {

StationPosition station_position(const SectionGeometry& st, const StationKinematics& k, double radius) {
  const Matrix3d R = rotation_and_tangent(k.psi).R;
  const Vector3d p = st.X0 + k.u + R * (st.x2_ac * st.A0.col(1));
  return {std::hypot(p.x(), p.y()) / radius, std::atan2(p.y(), p.x())};
}

SectionFlow section_flow(const SectionGeometry& st, const StationKinematics& k, double lambda_i, double psi_blade,
                         const AeroEnvironment& env) {
  const RotationAndTangent rt = rotation_and_tangent(k.psi);
  SectionFlow f;
  f.E = rt.R * st.A0;  // deflected aerodynamic axes
  f.T = rt.T;
  const Vector3d e1 = f.E.col(0), e2 = f.E.col(1), e3 = f.E.col(2);
  f.x = st.X0 + k.u;
  const Vector3d omega = rt.T * k.dpsi;  // angular velocity of the section (relative to the rotating frame)
  const Vector3d Oz(0.0, 0.0, env.omega);

  // Air velocity in rotating components at blade azimuth psi_blade.
  const double c = std::cos(psi_blade), s = std::sin(psi_blade);
  const double V = flight_speed(env, env.shaft);
  const double Vx = V * std::cos(env.shaft), Vz = V * std::sin(env.shaft);
  const Vector3d air(Vx * c, -Vx * s, Vz - lambda_i * env.omega * env.radius);

  // Relative wind at the three-quarter chord.
  const Vector3d d34 = st.x2_34 * e2;
  const Vector3d p34 = f.x + d34;
  const Vector3d v34 = k.du + omega.cross(d34) + Oz.cross(p34);
  const Vector3d W = air - v34;
  f.w1 = W.dot(e1), f.w2 = W.dot(e2), f.w3 = W.dot(e3);
  const double U2 = f.w2 * f.w2 + f.w3 * f.w3;
  f.speed = std::sqrt(U2);
  f.alpha = std::atan2(f.w3, -f.w2);
  f.mach = f.speed / env.speed_of_sound;
  f.dynamic_pressure = 0.5 * env.density * U2;
  f.pitch_rate = f.speed > 0.0 ? (omega + Oz).dot(e1) * st.chord / f.speed : 0.0;

  if (env.tip_loss == TipLoss::Prandtl) {
    // Prandtl: F = (2/pi) acos(exp(-N (1 - r) / (2 r phi))), phi the inflow angle of the wind to the
    // rotor plane at the station (Johnson, Rotorcraft Aeromechanics, section 3.6).
    const double ut = std::abs(W.y()), up = std::abs(W.z());
    // Guards: an inflow angle of 1e-4 rad at least (no inflow at all would make the tip loss a step
    // at r = R) and a station off the axis (r/R 1e-6 at least).
    constexpr double kMinInflowAngle = 1e-4, kMinRadius = 1e-6;  // [rad], [-]
    const double phi = std::max(std::atan2(up, ut), kMinInflowAngle);
    const double rb = std::max(std::hypot(f.x.x(), f.x.y()) / env.radius, kMinRadius);
    if (rb >= 1.0) {
      f.tip_loss = 0.0;
    } else {
      const double F = 0.5 * env.blades * (1.0 - rb) / (rb * phi);
      f.tip_loss = 2.0 / std::numbers::pi * std::acos(std::exp(-F));
    }
  }
  return f;
}

StationLoads station_loads(const SectionGeometry& st, const SectionFlow& fl, const AirfoilCoefficients& coef,
                           const AeroEnvironment& env) {
  const Vector3d e1 = fl.E.col(0), e2 = fl.E.col(1), e3 = fl.E.col(2);
  StationLoads out;
  out.alpha = fl.alpha;
  out.mach = fl.mach;
  out.coef = coef;
  out.dynamic_pressure = fl.dynamic_pressure;
  out.tip_loss = fl.tip_loss;
  // Lift perpendicular to the in-plane wind, drag along the whole wind.
  Vector3d f = Vector3d::Zero();
  const double U = fl.speed;
  if (U > 0.0) {
    const Vector3d dhat = (fl.w2 * e2 + fl.w3 * e3) / U;  // direction the air moves, in the section plane
    const Vector3d lhat = dhat.cross(e1);
    const double qc = out.dynamic_pressure * st.chord;
    f = qc * out.tip_loss * coef.cl * lhat + 0.5 * env.density * st.chord * coef.cd * U * (fl.w1 * e1 + fl.w2 * e2 + fl.w3 * e3);
  }
  const Vector3d m_ac = out.dynamic_pressure * st.chord * st.chord * coef.cm * e1;
  const Vector3d dac = st.x2_ac * e2;
  out.force = f;
  out.moment = m_ac + dac.cross(f);
  out.moment_gen = fl.T.transpose() * out.moment;
  out.hub_moment = (fl.x + dac).cross(f) + m_ac;
  return out;
}

StationLoads station_loads(const SectionGeometry& st, const StationKinematics& k, double lambda_i, double psi_blade,
                           const AeroEnvironment& env) {
  const SectionFlow f = section_flow(st, k, lambda_i, psi_blade, env);
  return station_loads(st, f, coefficients(*env.airfoils, st.r, f.alpha, f.mach), env);
}

}  // namespace cbm::aero
