#include "blade_loads.hpp"
#include "numerics.hpp"

#include <algorithm>
#include <array>

#include "../inertia.hpp"
#include "cbm/core/rotation.hpp"

namespace cbm::dyn::detail {
namespace {

/// Inertial force per length [N/m] and moment about the axis point [N m/m] of a section with
/// undeformed inertia `in` (rotating-frame components) in the state p, the rotating frame turning at
/// O (Omega z, plus a manoeuvre's hub rates) with rate dO and its origin accelerating at a0:
///   f = -[m ax + (dw + dO) x S + w x (w x S) + 2 O x (w x S) + O x (O x S)]
///   m = -[S x ax + I (dw + dO) - w x (J w) - 2 w x (J O) - O x (J O)]
///   ax = x'' + 2 O x x' + O x (O x x) + dO x x + a0
/// with S = R S0, J = R J0 R', I = tr(J) 1 - J (d'Alembert loads of the material points x + R d0; the
/// J terms use I (a x b) = (J a) x b + a x (J b), which holds for any O).
void inertial(const Inertia& in, const PointState& p, const FrameMotion& fm, Vector3d& f, Vector3d& m) {
  const Vector3d& O = fm.O;
  const Vector3d S = p.R * in.S;
  const Matrix3d J = p.R * in.J * p.R.transpose();
  const Matrix3d I = J.trace() * Matrix3d::Identity() - J;
  const Vector3d ax = p.a + 2.0 * O.cross(p.v) + O.cross(O.cross(p.x)) + fm.dO.cross(p.x) + fm.a;
  const Vector3d wS = p.w.cross(S);
  const Vector3d alpha = p.dw + fm.dO;
  f = -(in.m * ax + alpha.cross(S) + p.w.cross(wS) + 2.0 * O.cross(wS) + O.cross(O.cross(S)));
  m = -(S.cross(ax) + I * alpha - p.w.cross(J * p.w) - 2.0 * p.w.cross(J * O) - O.cross(J * O));
}

Vector6d element_interp(const BeamSystem& sys, int e, const std::array<double, 3>& N, const Eigen::VectorXd& q) {
  Vector6d out = Vector6d::Zero();
  for (int a = 0; a < 18; ++a) {
    const int d = sys.nodes[sys.elements[e].nodes[a / 6]].dof[a % 6];
    if (d >= 0) out(a % 6) += N[static_cast<std::size_t>(a / 6)] * q(d);
  }
  return out;
}

/// The element holding arc length s (the outboard one at a shared node or a hinge).
int element_at(const BeamSystem& sys, double s) {
  int e = 0;
  for (int k = 0; k < static_cast<int>(sys.elements.size()); ++k)
    if (sys.nodes[sys.elements[k].nodes[0]].s <= s + kArcRounding * sys.length) e = k;
  return e;
}

/// Undeformed axis point and section axes at arc length s in element e: the shape-function blend of
/// the three nodes' (the axes differ by the built-in twist only), made orthonormal again.
void section_at(const BeamSystem& sys, int e, const std::array<double, 3>& N, Vector3d& X, Matrix3d& A) {
  X.setZero();
  A.setZero();
  for (int k = 0; k < 3; ++k) {
    const BeamNode& n = sys.nodes[sys.elements[e].nodes[k]];
    X += N[static_cast<std::size_t>(k)] * n.position;
    A += N[static_cast<std::size_t>(k)] * n.frame;
  }
  const Vector3d x1 = A.col(0).normalized();
  const Vector3d x2 = (A.col(1) - A.col(1).dot(x1) * x1).normalized();
  A << x1, x2, x1.cross(x2);
}

/// A point load of the force summation: where it acts (arc length s [m], position x), its force [N]
/// and its moment about x [N m].
struct PointLoad {
  double s;
  Vector3d x, f, m;
};

/// The blade's motion at an instant: the DOF vector, its rate and acceleration in time.
struct DofMotion {
  Eigen::VectorXd q, qd, qdd;
};
DofMotion dof_motion(const ModalModel& m, const InstantState& st, const Eigen::VectorXd& eta2) {
  const double W = m.omega;
  const double dth = control_pitch(st.c, st.psi) - m.collective;
  const double dth1 = -st.c.theta1c * std::sin(st.psi) + st.c.theta1s * std::cos(st.psi);
  const double dth2 = -st.c.theta1c * std::cos(st.psi) - st.c.theta1s * std::sin(st.psi);
  return {m.steady.q + m.Psi * dth + m.Phi * st.eta, W * (m.Psi * dth1 + m.Phi * st.deta), W * W * (m.Psi * dth2 + m.Phi * eta2)};
}

/// Every mass point and lumped body of the blade placed by the motion dm.
std::vector<PlacedMass> placed_masses(const BladeAero& b, const DofMotion& dm) {
  const BeamSystem& sys = *b.sys;
  const Eigen::VectorXd &q = dm.q, &qd = dm.qd, &qdd = dm.qdd;
  std::vector<PlacedMass> out;
  out.reserve(sys.mass_points.size() + sys.lumped.size() + 1);
  for (const QuadraturePoint& p : sys.mass_points) {
    const std::array<double, 3> N = p.N;
    const Vector6d u = element_interp(sys, p.element, N, q);
    const Vector6d v = element_interp(sys, p.element, N, qd);
    const Vector6d a = element_interp(sys, p.element, N, qdd);
    const RotationAndTangent rt = rotation_and_tangent(u.tail<3>());
    double s = 0.0;
    for (int k = 0; k < 3; ++k) s += N[static_cast<std::size_t>(k)] * sys.nodes[sys.elements[p.element].nodes[k]].s;
    out.push_back({s,
                   {p.X + u.head<3>(), v.head<3>(), a.head<3>(), rt.R, rt.T * v.tail<3>(), rt.T * a.tail<3>()},
                   section_inertia(p.section, p.frame),
                   p.weight});
  }
  std::vector<std::pair<int, PointInertia>> bodies;
  if (sys.tip) bodies.emplace_back(static_cast<int>(sys.nodes.size()) - 1, *sys.tip);
  for (const LumpedInertia& l : sys.lumped) bodies.emplace_back(l.node, l.inertia);
  for (const auto& [index, body] : bodies) {
    const BeamNode& n = sys.nodes[static_cast<std::size_t>(index)];
    Vector6d u = Vector6d::Zero(), v = Vector6d::Zero(), a = Vector6d::Zero();
    for (int c = 0; c < 6; ++c)
      if (n.dof[c] >= 0) u(c) = q(n.dof[c]), v(c) = qd(n.dof[c]), a(c) = qdd(n.dof[c]);
    const RotationAndTangent rt = rotation_and_tangent(u.tail<3>());
    // At the node itself: counted outboard of the cut at that node's element start (cuts sit at the
    // first node of each element); a lump at a hinge's outboard half is outboard of the hinge cut.
    out.push_back({n.s + kArcMargin * sys.length,
                   {n.position + u.head<3>(), v.head<3>(), a.head<3>(), rt.R, rt.T * v.tail<3>(), rt.T * a.tail<3>()},
                   {body.m, body.S, body.J},
                   1.0});
  }
  return out;
}

/// The inertial (d'Alembert) load of a placed mass in the frame motion fm, with its weight in the
/// rotating-frame gravity g (zero: none): m g at the axis point and S x g about it (S = R S0, the
/// turned first moment of the section).
PointLoad mass_load(const PlacedMass& pm, const FrameMotion& fm, const Vector3d& g) {
  Vector3d f, mm;
  inertial(pm.in, pm.state, fm, f, mm);
  f += pm.in.m * g;
  mm += (pm.state.R * pm.in.S).cross(g);
  return {pm.s, pm.state.x, pm.weight * f, pm.weight * mm};
}

/// The inertial loads and the weight of every mass point and lumped body.
std::vector<PointLoad> inertial_points(const BladeAero& b, const InstantState& st, const DofMotion& dm) {
  const FrameMotion fm = frame_motion(b.modal->omega, st.motion, st.psi);
  const Vector3d g = gravity_rotating(b.gravity, st.c.shaft, st.psi);
  std::vector<PointLoad> pts;
  for (const PlacedMass& pm : placed_masses(b, dm)) pts.push_back(mass_load(pm, fm, g));
  return pts;
}

}  // namespace

InertialRootLoad::InertialRootLoad(const BladeAero& b, const InstantState& st, const Eigen::VectorXd& eta2)
    : masses_(placed_masses(b, dof_motion(*b.modal, st, eta2))),
      g_(gravity_rotating(b.gravity, st.c.shaft, st.psi)),
      omega_(b.modal->omega),
      psi_(st.psi) {}

Vector6d InertialRootLoad::operator()(const std::optional<HubMotion>& motion) const {
  const FrameMotion fm = frame_motion(omega_, motion, psi_);
  Vector6d root = Vector6d::Zero();
  for (const PlacedMass& pm : masses_) {
    const PointLoad p = mass_load(pm, fm, g_);
    root.head<3>() += p.f;
    root.tail<3>() += p.x.cross(p.f) + p.m;
  }
  return root;
}

Vector6d inertial_root_load(const BladeAero& b, const InstantState& st, const Eigen::VectorXd& eta2) {
  return InertialRootLoad(b, st, eta2)(st.motion);
}

std::vector<double> cut_positions(const BeamSystem& sys) {
  std::vector<double> s;
  for (const BeamElement& e : sys.elements) s.push_back(sys.nodes[e.nodes[0]].s);
  return s;
}

BladeLoads blade_loads(const BladeAero& b, const InstantState& st, const Eigen::VectorXd& eta2,
                       const std::vector<StationLoads>& aero, std::span<const double> at) {
  const BeamSystem& sys = *b.sys;
  const ModalModel& m = *b.modal;
  const double dth = control_pitch(st.c, st.psi) - m.collective;
  const DofMotion dm = dof_motion(m, st, eta2);
  const Eigen::VectorXd& q = dm.q;
  std::vector<PointLoad> pts = inertial_points(b, st, dm);
  const std::vector<AeroStation>& stations = *b.stations;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const AeroStation& a = stations[i];
    const Vector6d u = b.at->steady[i] + b.at->psi[i] * dth + b.at->G[i] * st.eta;
    pts.push_back({a.s, a.X0 + u.head<3>(), a.ds * aero[i].force, a.ds * aero[i].moment});
  }

  BladeLoads out;
  for (const PointLoad& p : pts) {
    out.root.head<3>() += p.f;
    out.root.tail<3>() += p.x.cross(p.f) + p.m;
  }
  // Section loads from the outboard sum F and its moment Mo about the rotating-frame origin, at the
  // deflected axis point xc with section axes E.
  auto section_loads = [](const Vector3d& F, const Vector3d& Mo, const Vector3d& xc, const Matrix3d& E) {
    Vector6d l;
    l << E.transpose() * F, E.transpose() * (Mo - xc.cross(F));
    return l;
  };
  // Cuts: outboard sums, accumulated from the tip inward over cuts in descending order.
  const std::vector<double> cuts = cut_positions(sys);
  out.cuts.resize(cuts.size());
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return pts[a].s > pts[c].s; });
  Vector3d F = Vector3d::Zero(), Mo = Vector3d::Zero();
  std::size_t k = 0;
  for (int c = static_cast<int>(cuts.size()) - 1; c >= 0; --c) {
    const double sc = cuts[static_cast<std::size_t>(c)];
    while (k < order.size() && pts[order[k]].s > sc + kArcRounding * sys.length) {
      const PointLoad& p = pts[order[k++]];
      F += p.f;
      Mo += p.x.cross(p.f) + p.m;
    }
    // Deflected axis point and section axes at the cut (the first node of element c).
    const BeamNode& n = sys.nodes[sys.elements[static_cast<std::size_t>(c)].nodes[0]];
    Vector6d u = Vector6d::Zero();
    for (int d = 0; d < 6; ++d)
      if (n.dof[d] >= 0) u(d) = q(n.dof[d]);
    out.cuts[static_cast<std::size_t>(c)] =
        section_loads(F, Mo, n.position + u.head<3>(), rotation_and_tangent(u.tail<3>()).R * n.frame);
  }
  // Anywhere else: the outboard sum directly (a few hundred points), the section from the element.
  for (const double sa : at) {
    Vector3d Fa = Vector3d::Zero(), Ma = Vector3d::Zero();
    for (const PointLoad& p : pts)
      if (p.s > sa + kArcRounding * sys.length) {
        Fa += p.f;
        Ma += p.x.cross(p.f) + p.m;
      }
    const int e = element_at(sys, sa);
    const double s0 = sys.nodes[sys.elements[e].nodes[0]].s, s2 = sys.nodes[sys.elements[e].nodes[2]].s;
    const std::array<double, 3> N = quadratic(2.0 * (sa - s0) / (s2 - s0) - 1.0);
    Vector3d X;
    Matrix3d A;
    section_at(sys, e, N, X, A);
    const Vector6d u = element_interp(sys, e, N, q);
    out.at.push_back(section_loads(Fa, Ma, X + u.head<3>(), rotation_and_tangent(u.tail<3>()).R * A));
  }
  return out;
}

}  // namespace cbm::dyn::detail
