#include "blade_aero.hpp"
#include "numerics.hpp"

#include <cmath>
#include <numbers>

#include "../beam_mesh.hpp"
#include "cbm/core/constants.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn::detail {
namespace {

std::array<int, 18> element_dofs(const BeamSystem& sys, int e) {
  std::array<int, 18> d{};
  for (int a = 0; a < 18; ++a) d[static_cast<std::size_t>(a)] = sys.nodes[sys.elements[e].nodes[a / 6]].dof[a % 6];
  return d;
}

/// Interpolates a DOF vector at a station: (u, psi).
Vector6d interpolate(const AeroStation& st, const Eigen::VectorXd& q) {
  Vector6d out = Vector6d::Zero();
  for (int a = 0; a < 18; ++a) {
    const int d = st.dofs[static_cast<std::size_t>(a)];
    if (d >= 0) out(a % 6) += st.N[static_cast<std::size_t>(a / 6)] * q(d);
  }
  return out;
}

// Gauss-Legendre points and weights on [-1, 1].
void gauss(int n, std::vector<double>& x, std::vector<double>& w) {
  switch (n) {
    case 1:
      x = {0.0};
      w = {2.0};
      return;
    case 2:
      x = {-0.57735026918962576, 0.57735026918962576};
      w = {1.0, 1.0};
      return;
    case 3:
      x = {-0.77459666924148338, 0.0, 0.77459666924148338};
      w = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
      return;
    case 4:
      x = {-0.86113631159405258, -0.33998104358485626, 0.33998104358485626, 0.86113631159405258};
      w = {0.34785484513745386, 0.65214515486254614, 0.65214515486254614, 0.34785484513745386};
      return;
    default: throw InputError("", "aero points per element", "must be 1 to 4");
  }
}

}  // namespace

std::vector<AeroStation> make_stations(const BeamSystem& sys, const BladeModel& blade, const AeroSpec& aero, int points) {
  std::vector<double> gx, gw;
  gauss(points, gx, gw);
  const double R = blade.radius;
  const double s_cut = std::max(0.0, aero.root_cutout * R - blade.hub_radius);
  std::vector<AeroStation> out;
  for (int e = 0; e < static_cast<int>(sys.elements.size()); ++e) {
    const BeamNode& a = sys.nodes[sys.elements[e].nodes[0]];
    const BeamNode& b = sys.nodes[sys.elements[e].nodes[2]];
    const double s0 = std::max(a.s, s_cut), s1 = b.s;
    if (s1 <= s0) continue;
    const Vector3d t = (b.position - a.position).normalized();
    for (std::size_t g = 0; g < gx.size(); ++g) {
      AeroStation st;
      st.element = e;
      st.s = s0 + 0.5 * (gx[g] + 1.0) * (s1 - s0);
      st.ds = 0.5 * gw[g] * (s1 - s0);
      const double xi = 2.0 * (st.s - a.s) / (b.s - a.s) - 1.0;
      st.N = quadratic(xi);
      st.dofs = element_dofs(sys, e);
      st.r = (blade.hub_radius + st.s) / R;
      st.X0 = a.position + (st.s - a.s) * t;
      st.twist = (aero.twist_deg.empty() ? 0.0 : aero.twist_deg.at(st.r)) * kDeg;
      const bool pitched = sys.first_pitched_element >= 0 && e >= sys.first_pitched_element;
      st.A0 = section_frame(t, st.twist / kDeg + (pitched ? sys.collective_deg : 0.0));
      st.chord = aero.chord_m.at(st.r);
      const double xp = aero.pitch_axis.empty() ? 0.25 : aero.pitch_axis.at(st.r);
      st.x2_ac = (xp - 0.25) * st.chord;
      st.x2_34 = (xp - 0.75) * st.chord;
      out.push_back(st);
    }
  }
  return out;
}

StationModes station_modes(const BeamSystem& sys, const std::vector<AeroStation>& stations, const ModalModel& m) {
  StationModes out;
  const int n = m.size();
  for (const AeroStation& st : stations) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> G(6, n);
    for (int i = 0; i < n; ++i) G.col(i) = interpolate(st, m.Phi.col(i));
    out.G.push_back(G);
    out.psi.push_back(interpolate(st, m.Psi));
    out.steady.push_back(interpolate(st, m.steady.q));
  }
  const BeamNode& tip = sys.nodes.back();
  out.G_tip.resize(6, n);
  out.G_tip.setZero();
  for (int c = 0; c < 6; ++c) {
    const int d = tip.dof[c];
    if (d < 0) continue;
    out.G_tip.row(c) = m.Phi.row(d);
    out.psi_tip(c) = m.Psi(d);
    out.steady_tip(c) = m.steady.q(d);
  }
  return out;
}

RotorFlow rotor_flow(const AeroEnvironment& env, double shaft) {
  const double OR = env.omega * env.radius;
  const double V = flight_speed(env, shaft);
  return {V * std::cos(shaft) / OR, -V * std::sin(shaft) / OR};
}

namespace {

/// The station outputs that the Jacobian follows: force (3), generalised moment (3), dCT (1), moment
/// about the hub centre (3), all per length.
using StationOut = Eigen::Matrix<double, 10, 1>;

StationOut outputs(const StationLoads& l, double thrust_per_length) {
  StationOut y;
  y << l.force, l.moment_gen, l.force.z() / thrust_per_length, l.hub_moment;
  return y;
}

struct Local {
  StationKinematics k;
  double lambda_i = 0.0;      // the model's and the frozen field's
  double lambda_model = 0.0;  // the inflow model's alone (its derivative in x)
  StationPosition pos;
};

}  // namespace

InstantResult evaluate(const BladeAero& b, const InstantState& s, bool jacobian) {
  const ModalModel& m = *b.modal;
  const StationModes& at = *b.at;
  const int n = m.size();
  const int nx = b.inflow->size();
  const double W = m.omega;
  AeroEnvironment env = b.env;
  env.shaft = s.c.shaft;
  const RotorFlow flow = rotor_flow(env, s.c.shaft);

  const double th0 = m.collective;
  const double dth = control_pitch(s.c, s.psi) - th0;
  const double dth1 = -s.c.theta1c * std::sin(s.psi) + s.c.theta1s * std::cos(s.psi);
  const double dth2 = -s.c.theta1c * std::cos(s.psi) - s.c.theta1s * std::sin(s.psi);

  InstantResult r;
  r.Q = -m.dead_modal - W * W * m.MPsi * dth2 - W * m.DPsi * dth1;
  // The weight (its mean is in the steady state's dead loads, so in dead_modal; the 1/rev in-plane
  // part of a tilted shaft drives the blade here).
  if (b.gravity != 0.0) r.Q.noalias() += m.gravity_modal * gravity_rotating(b.gravity, s.c.shaft, s.psi);
  // A manoeuvre's hub motion: the inertial loads -M0 (a0 + A x) of its acceleration field on the
  // undeformed blade (the Coriolis loads of the hub rates on the elastic velocities, and the field's
  // change with the deflection, are second order for body rates << Omega).
  if (s.motion) r.Q += motion_modal_force(m, s.motion, s.psi);
  r.F = Eigen::VectorXd::Zero(nx);
  if (jacobian) {
    r.Q_eta = Eigen::MatrixXd::Zero(n, n);
    r.Q_deta = Eigen::MatrixXd::Zero(n, n);
    r.Q_x = Eigen::MatrixXd::Zero(n, nx);
    r.F_eta = Eigen::MatrixXd::Zero(nx, n);
    r.F_deta = Eigen::MatrixXd::Zero(nx, n);
    r.F_x = Eigen::MatrixXd::Zero(nx, nx);
    r.A_eta = Eigen::MatrixXd::Zero(6, n);
    r.A_deta = Eigen::MatrixXd::Zero(6, n);
    r.A_x = Eigen::MatrixXd::Zero(6, nx);
  }
  const bool base = jacobian && s.motion && s.motion->aero;
  Vector3d free_stream = Vector3d::Zero();  // rotating components (base_velocity's theta term)
  if (base) {
    r.Q_base = Eigen::MatrixXd::Zero(n, 9);
    r.F_base = Eigen::MatrixXd::Zero(nx, 9);
    r.A_base = Eigen::MatrixXd::Zero(6, 9);
    const double V = flight_speed(env, env.shaft), Vx = V * std::cos(env.shaft);
    free_stream = Vector3d(Vx * std::cos(s.psi), -Vx * std::sin(s.psi), V * std::sin(env.shaft));
  }
  const double tpl = b.thrust_scale;  // dCT = f_z ds / tpl
  Eigen::VectorXd wx(nx), gx(nx);
  const std::vector<AeroStation>& stations = *b.stations;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const AeroStation& st = stations[i];
    const auto& G = at.G[i];
    const Vector6d pos = at.steady[i] + at.psi[i] * dth + G * s.eta;
    const Vector6d vel = W * (at.psi[i] * dth1 + G * s.deta);
    Local L;
    L.k = {pos.head<3>(), pos.tail<3>(), vel.head<3>(), vel.tail<3>()};
    if (s.motion && s.motion->aero) L.k.du += base_velocity(*s.motion, st.X0, s.psi, env);
    L.pos = station_position(st, L.k, env.radius);
    L.pos.rb = std::min(L.pos.rb, 1.0);
    const double psi_p = s.psi + L.pos.dpsi;
    L.lambda_model = b.inflow->induced(s.x, L.pos.rb, psi_p, flow);
    L.lambda_i = L.lambda_model + (b.inflow_field ? b.inflow_field->at(s.psi, i) : 0.0);
    const aero::SectionFlow fl = aero::section_flow(st, L.k, L.lambda_i, s.psi, env);
    const AirfoilCoefficients quasi = aero::coefficients(*env.airfoils, st.r, fl.alpha, fl.mach);
    const AirfoilCoefficients coef = s.coefficients ? s.coefficients->at(i, fl, quasi) : quasi;
    const StationLoads sl = aero::station_loads(st, fl, coef, env);
    const StationOut y = outputs(sl, 1.0);
    Vector6d gen;
    gen << y.segment<3>(0), y.segment<3>(3);
    r.Q.noalias() += st.ds * (G.transpose() * gen);
    wx.setZero();
    b.inflow->add_load(L.pos.rb, psi_p, 1.0, wx);  // forcing per unit dCT (linear in dCT)
    r.F += (y(6) * st.ds / tpl) * wx;
    r.aero.head<3>() += st.ds * y.segment<3>(0);
    r.aero.tail<3>() += st.ds * y.segment<3>(7);
    if (!jacobian) continue;

    // Station-local forward differences in (u, psi, du, dpsi, lambda_i); the inflow lookup position
    // is held (its dependence on the deflection is second order).
    Eigen::Matrix<double, 10, 13> Y;
    const double hu = kDifferenceStep * env.radius, ha = kDifferenceStep, hv = kDifferenceStep * W * env.radius,
                 hw = kDifferenceStep * W, hl = kDifferenceStep;
    for (int c = 0; c < 13; ++c) {
      StationKinematics k = L.k;
      double lam = L.lambda_i, h;
      if (c < 3)
        k.u(c) += (h = hu);
      else if (c < 6)
        k.psi(c - 3) += (h = ha);
      else if (c < 9)
        k.du(c - 6) += (h = hv);
      else if (c < 12)
        k.dpsi(c - 9) += (h = hw);
      else
        lam += (h = hl);
      // The unsteady increment (coef - quasi) is held: the Jacobian is the quasi-steady one.
      const aero::SectionFlow fk = aero::section_flow(st, k, lam, s.psi, env);
      AirfoilCoefficients ck = aero::coefficients(*env.airfoils, st.r, fk.alpha, fk.mach);
      ck.cl += coef.cl - quasi.cl, ck.cd += coef.cd - quasi.cd, ck.cm += coef.cm - quasi.cm;
      Y.col(c) = (outputs(aero::station_loads(st, fk, ck, env), 1.0) - y) / h;
    }
    // d lambda_i / d x at the station's position.
    for (int c = 0; c < nx; ++c) {
      Eigen::VectorXd xp = s.x;
      const double h = kDifferenceStep * std::max(1.0, std::abs(s.x(c)));
      xp(c) += h;
      gx(c) = (b.inflow->induced(xp, L.pos.rb, psi_p, flow) - L.lambda_model) / h;
    }
    const Eigen::Matrix<double, 6, 6> Qp = st.ds * Y.block<6, 6>(0, 0), Qv = st.ds * W * Y.block<6, 6>(0, 6);
    const Eigen::MatrixXd GQp = G.transpose() * Qp, GQv = G.transpose() * Qv;
    r.Q_eta.noalias() += GQp * G;
    r.Q_deta.noalias() += GQv * G;
    r.Q_x.noalias() += (st.ds * (G.transpose() * Y.block<6, 1>(0, 12))) * gx.transpose();
    const double fs = st.ds / tpl;
    const Eigen::RowVectorXd dct_p = fs * Y.block<1, 6>(6, 0) * G, dct_v = fs * W * Y.block<1, 6>(6, 6) * G;
    r.F_eta.noalias() += wx * dct_p;
    r.F_deta.noalias() += wx * dct_v;
    r.F_x.noalias() += (fs * Y(6, 12)) * wx * gx.transpose();
    Eigen::Matrix<double, 6, 13> Ya;
    Ya << Y.block<3, 13>(0, 0), Y.block<3, 13>(7, 0);
    r.A_eta.noalias() += st.ds * Ya.block<6, 6>(0, 0) * G;
    r.A_deta.noalias() += st.ds * W * Ya.block<6, 6>(0, 6) * G;
    r.A_x.noalias() += (st.ds * Ya.col(12)) * gx.transpose();
    if (base) {
      // The base velocity R'v + (R'w) x X + (R'theta) x V_free adds to the station's du.
      auto skew = [](const Vector3d& v) {
        Matrix3d S;
        S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
        return S;
      };
      Eigen::Matrix<double, 3, 9> Mb;
      Mb << Matrix3d::Identity(), -skew(st.X0), -skew(free_stream);
      const Eigen::Matrix<double, 10, 9> Yb = Y.block<10, 3>(0, 6) * Mb;
      r.Q_base.noalias() += st.ds * (G.transpose() * Yb.topRows<6>());
      r.F_base.noalias() += wx * (fs * Yb.row(6));
      r.A_base.topRows<3>() += st.ds * Yb.topRows<3>();
      r.A_base.bottomRows<3>() += st.ds * Yb.bottomRows<3>();
    }
  }
  r.tip_flap = at.steady_tip(2) + at.psi_tip(2) * dth + at.G_tip.row(2).dot(s.eta);
  return r;
}

std::vector<aero::SectionFlow> station_flows(const BladeAero& b, const InstantState& s) {
  const ModalModel& m = *b.modal;
  const StationModes& at = *b.at;
  AeroEnvironment env = b.env;
  env.shaft = s.c.shaft;
  const RotorFlow flow = rotor_flow(env, s.c.shaft);
  const double dth = control_pitch(s.c, s.psi) - m.collective;
  const double dth1 = -s.c.theta1c * std::sin(s.psi) + s.c.theta1s * std::cos(s.psi);
  std::vector<aero::SectionFlow> out;
  const std::vector<AeroStation>& stations = *b.stations;
  out.reserve(stations.size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const Vector6d pos = at.steady[i] + at.psi[i] * dth + at.G[i] * s.eta;
    const Vector6d vel = m.omega * (at.psi[i] * dth1 + at.G[i] * s.deta);
    StationKinematics k{pos.head<3>(), pos.tail<3>(), vel.head<3>(), vel.tail<3>()};
    if (s.motion && s.motion->aero) k.du += base_velocity(*s.motion, stations[i].X0, s.psi, env);
    StationPosition p = station_position(stations[i], k, env.radius);
    p.rb = std::min(p.rb, 1.0);
    double lambda_i = b.inflow->induced(s.x, p.rb, s.psi + p.dpsi, flow);
    if (b.inflow_field) lambda_i += b.inflow_field->at(s.psi, i);
    out.push_back(aero::section_flow(stations[i], k, lambda_i, s.psi, env));
  }
  return out;
}

std::vector<StationLoads> station_results(const BladeAero& b, const InstantState& s) {
  AeroEnvironment env = b.env;
  env.shaft = s.c.shaft;
  const std::vector<aero::SectionFlow> flows = station_flows(b, s);
  std::vector<StationLoads> out;
  const std::vector<AeroStation>& stations = *b.stations;
  out.reserve(stations.size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const aero::SectionFlow& fl = flows[i];
    const AirfoilCoefficients quasi = aero::coefficients(*env.airfoils, stations[i].r, fl.alpha, fl.mach);
    out.push_back(aero::station_loads(stations[i], fl, s.coefficients ? s.coefficients->at(i, fl, quasi) : quasi, env));
  }
  return out;
}

}  // namespace cbm::dyn::detail
