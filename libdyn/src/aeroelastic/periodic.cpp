#include "periodic.hpp"
#include "numerics.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>
#include <fmt/format.h>

#include "blade_loads.hpp"
#include "cbm/aero/hub_loads.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn::detail {
namespace {

std::vector<int> structure_harmonics(const PeriodicOptions& o) {
  std::vector<int> h;
  for (int k = 0; k <= (o.axisymmetric ? 0 : o.harmonics); ++k) h.push_back(k);
  return h;
}

/// Highest azimuthal harmonic of an inflow model's states (their time harmonics in hover).
int inflow_order(const InflowModel& m) {
  switch (m.spec().kind) {
    case InflowKind::PittPeters: return 1;
    case InflowKind::PetersHe: return m.spec().harmonics;
    default: return 0;
  }
}

/// Time harmonics of the inflow states: 0, N, 2N, ... (identical blades; every harmonic with
/// dissimilar ones). Forward flight: up to the blade harmonics H. Hover: the blades see a steady
/// inflow, but a pattern of azimuthal order pN turns with them, so the fixed-frame states of order pN
/// carry time harmonic pN.
std::vector<int> inflow_harmonics(const PeriodicOptions& o, int blades, const InflowModel& m, bool dissimilar) {
  std::vector<int> h{0};
  if (!m.dynamic()) return h;
  const int top = o.axisymmetric ? inflow_order(m) : o.harmonics;
  const int step = dissimilar ? 1 : blades;
  for (int k = step; k <= top; k += step) h.push_back(k);
  return h;
}

/// Harmonics of a coupled airframe: those of the hub loads (0, N, 2N, ... <= H; every one with
/// dissimilar blades; the mean, held at zero, keeps the basis's layout).
std::vector<int> airframe_harmonics(const PeriodicOptions& o, int blades, bool dissimilar) {
  std::vector<int> h{0};
  if (o.axisymmetric) return h;
  const int step = dissimilar ? 1 : blades;
  for (int k = step; k <= o.harmonics; k += step) h.push_back(k);
  return h;
}

int samples_of(const PeriodicOptions& o, int blades, const InflowModel& m, bool dissimilar) {
  if (o.axisymmetric) {
    // Enough azimuths for the turning inflow patterns, a multiple of N so that every blade's share
    // of the forcing is summed where the blade is (harmonics of order < N cancel between blades).
    const std::vector<int> h = inflow_harmonics(o, blades, m, dissimilar);
    const int need = 2 * h.back() + 1;
    return std::max(blades, (need + blades - 1) / blades * blades);
  }
  if (o.samples > 0) {
    if (o.samples % blades != 0) throw InputError("", "time points", "must be a multiple of the number of blades");
    return o.samples;
  }
  return sample_count(o.harmonics, blades);
}

// Reciprocal condition estimate of a blade's Jacobian block below which the blocks are not
// eliminated one by one (JacobianLU): far below what the blocks of a rotor have (8e-5 on the UH-60A,
// 5e-5 to 0.8 on the test rotors), far above round-off.
constexpr double kBlockConditionFloor = 1e-12;
constexpr int kMeans = 9;  // Fx, Fy, Fz, Mx, My, Mz (hub frame), beta0, beta1c, beta1s
// Weighted residual (modal forces as tip displacement over R, inflow and trim equations as they are)
// at which a small Newton step counts as converged.
constexpr double kResidualTolerance = 1e-9;
// A mode's residual weight divides by its stiffness, at least 1e-2 Omega^2: a neutral mode (a lag
// hinge on the shaft, lambda 0) weighs as a mode at 0.1/rev [-].
constexpr double kNeutralModeStiffness = 1e-2;

}  // namespace

void JacobianLU::compute(const Eigen::MatrixXd& J, const std::vector<int>& starts, int border) {
  n_ = J.rows();
  starts_ = starts;
  border_ = border;
  blk_.clear();
  if (starts.size() <= 1) {
    full_.compute(J);
    return;
  }
  const Eigen::Index m = n_ - border;
  Y_.resize(border, m);
  for (std::size_t b = 0; b < starts.size(); ++b) {
    const int a = starts[b], e = b + 1 < starts.size() ? starts[b + 1] : border;
    blk_.emplace_back(J.block(a, a, e - a, e - a));
    if (!(blk_.back().rcond() > kBlockConditionFloor)) {
      // A blade's block alone is (nearly) singular, a neutral mode that only the border holds (a lag
      // hinge on the shaft): the whole matrix, pivoted as one.
      blk_.clear();
      full_.compute(J);
      return;
    }
    if (m > 0) Y_.middleRows(a, e - a) = blk_.back().solve(J.block(a, border, e - a, m));
  }
  if (m == 0) return;  // no inflow states and no controls: the blocks are the whole matrix
  R_ = J.bottomLeftCorner(m, border);
  schur_.compute(J.bottomRightCorner(m, m) - R_ * Y_);
}

Eigen::VectorXd JacobianLU::solve(const Eigen::VectorXd& r) const {
  if (blk_.empty()) return full_.solve(r);
  Eigen::VectorXd y(border_);
  for (std::size_t b = 0; b < starts_.size(); ++b) {
    const int a = starts_[b], e = b + 1 < starts_.size() ? starts_[b + 1] : border_;
    y.segment(a, e - a) = blk_[b].solve(r.segment(a, e - a));
  }
  if (n_ == border_) return y;
  const Eigen::VectorXd xm = schur_.solve(r.tail(n_ - border_) - R_ * y);
  Eigen::VectorXd x(n_);
  x.head(border_) = y - Y_ * xm;
  x.tail(n_ - border_) = xm;
  return x;
}

struct PeriodicProblem::Evaluation {
  std::vector<std::vector<InstantResult>> at;  // per solved blade and time point
  std::vector<Eigen::VectorXd> tau;            // inflow forcing of all blades at each point
  std::vector<Vector6d> hub;                   // coupled airframe: all blades' hub loads at each point, hub frame
  Eigen::Matrix<double, kMeans, 1> means = Eigen::Matrix<double, kMeans, 1>::Zero();
};

PeriodicProblem::PeriodicProblem(const BladeAero& blade, int blades, const TrimProblem& trim, const PeriodicOptions& o)
    : PeriodicProblem(std::vector<BladeAero>{blade}, blades, trim, o) {}

PeriodicProblem::PeriodicProblem(std::vector<BladeAero> blades, int N, const TrimProblem& trim, const PeriodicOptions& o)
    : blade_(std::move(blades)),
      blades_(N),
      trim_(trim),
      opt_(o),
      basis_(structure_harmonics(o), samples_of(o, N, *blade_.front().inflow, blade_.size() > 1)),
      xbasis_(inflow_harmonics(o, N, *blade_.front().inflow, blade_.size() > 1),
              samples_of(o, N, *blade_.front().inflow, blade_.size() > 1)),
      qbasis_(airframe_harmonics(o, N, blade_.size() > 1), samples_of(o, N, *blade_.front().inflow, blade_.size() > 1)) {
  if (N < 1) throw InputError("", "blades", "need at least one blade");
  if (blade_.size() != 1 && static_cast<int>(blade_.size()) != N)
    throw InputError("", "blades", fmt::format("{} blade models for {} blades (one, or one each)", blade_.size(), N));
  if (!o.axisymmetric && o.harmonics < 1) throw InputError("", "harmonics", "need at least one harmonic in forward flight");
  nx_ = blade_.front().inflow->size();
  const int NH = basis_.size();
  for (const BladeAero& b : blade_) {
    const int n = b.modal->size();
    offset_.push_back(ns_);
    n_.push_back(n);
    ns_ += n * NH;
    // Scaled size of each mode: the largest nodal translation over R or rotation [rad] per unit coordinate.
    Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
    for (const BeamNode& nd : b.sys->nodes)
      for (int c = 0; c < 6; ++c) {
        if (nd.dof[c] < 0) continue;
        const double w = c < 3 ? 1.0 / b.env.radius : 1.0;
        for (int m = 0; m < n; ++m) scale(m) = std::max(scale(m), w * std::abs(b.modal->Phi(nd.dof[c], m)));
      }
    mode_scale_.push_back(scale);
  }
}

int PeriodicProblem::grid_points(const PeriodicOptions& o, int blades, const InflowModel& inflow, bool dissimilar) {
  return samples_of(o, blades, inflow, dissimilar);
}

void PeriodicProblem::set_airframe(AirframeCoupling a) {
  const auto nq = a.omega.size();
  if (a.zeta.size() != nq || a.hub.cols() != nq)
    throw InputError("", "airframe", "frequencies, damping and hub shapes differ in number");
  const double W = blade_.front().modal->omega, R = blade_.front().env.radius;
  const double lowest = qbasis_.harmonics().size() > 1 ? qbasis_.harmonics()[1] * W : W;
  air_scale_.resize(nq);
  air_mean_stiffness_.resize(nq);
  for (Eigen::Index i = 0; i < nq; ++i) {
    air_scale_(i) = std::max(a.hub.col(i).head<3>().norm() / R + a.hub.col(i).tail<3>().norm(), kScaleFloor);
    air_mean_stiffness_(i) = std::max(a.omega(i) * a.omega(i), lowest * lowest);
  }
  na_ = static_cast<int>(nq) * qbasis_.size();
  air_ = std::move(a);
}

HubMotion PeriodicProblem::hub_motion_of(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) const {
  const AirframeCoupling& a = *air_;
  const double W = blade_.front().modal->omega;
  const Vector6d u = a.hub * q, du = W * (a.hub * dq), ddu = W * W * (a.hub * ddq);
  HubMotion m;
  m.a = ddu.head<3>();
  m.v = du.head<3>();
  m.w = du.tail<3>();
  m.dw = ddu.tail<3>();
  m.theta = u.tail<3>();
  m.aero = a.aerodynamics;
  return m;
}

HubMotion PeriodicProblem::hub_motion(const PeriodicSolution& s, const Eigen::RowVectorXd& B, const Eigen::RowVectorXd& B1,
                                      const Eigen::RowVectorXd& B2) const {
  return hub_motion_of(s.A * B.transpose(), s.A * B1.transpose(), s.A * B2.transpose());
}

namespace {
/// Basis rows at any psi: the functions and their first and second derivatives in psi.
void basis_rows(const FourierBasis& f, double psi, Eigen::RowVectorXd& B, Eigen::RowVectorXd& B1, Eigen::RowVectorXd& B2) {
  B = f.basis_at(psi);
  B1 = Eigen::RowVectorXd::Zero(B.size());
  B2 = Eigen::RowVectorXd::Zero(B.size());
  for (int i = 1; i < B.size(); i += 2) {
    const double k = f.harmonic_of(i);
    B1(i) = -k * B(i + 1);  // (cos k psi)' = -k sin k psi
    B1(i + 1) = k * B(i);   // (sin k psi)' = k cos k psi
    B2(i) = -k * k * B(i);
    B2(i + 1) = -k * k * B(i + 1);
  }
}
}  // namespace

HubMotion PeriodicProblem::hub_motion(const PeriodicSolution& s, double psi) const {
  if (!air_) return {};
  Eigen::RowVectorXd B, B1, B2;
  basis_rows(qbasis_, psi, B, B1, B2);
  return hub_motion(s, B, B1, B2);
}

std::vector<int> PeriodicProblem::unknown_controls() const {
  if (trim_.collective_only) return {0};
  switch (trim_.type) {
    case TrimType::None: return {};
    case TrimType::WindTunnel:
    case TrimType::Moments: return {0, 1, 2};
    case TrimType::Propulsive: return {0, 1, 2, 3};
  }
  return {};
}

PeriodicSolution PeriodicProblem::initial(const Controls& c, double ct_guess) const {
  PeriodicSolution s;
  s.E = Eigen::MatrixXd::Zero(n_[0], basis_.size());
  for (int b = 1; b < solved(); ++b) s.E_rest.push_back(Eigen::MatrixXd::Zero(n_[static_cast<std::size_t>(b)], basis_.size()));
  s.X = Eigen::MatrixXd::Zero(nx_, xbasis_.size());
  s.c = c;
  if (nx_ > 0) s.X.col(0) = blade_.front().inflow->initial_state(ct_guess, rotor_flow(blade_.front().env, c.shaft));
  if (air_) s.A = Eigen::MatrixXd::Zero(air_->omega.size(), qbasis_.size());
  return s;
}

InstantState PeriodicProblem::instant(const PeriodicSolution& s, int j, int b) const {
  InstantState st;
  st.psi = basis_.psi(j) + 2.0 * std::numbers::pi * b / blades_;
  const Eigen::MatrixXd& E = modal(s, b);
  st.eta = E * basis_.S().row(j).transpose();
  st.deta = E * basis_.S1().row(j).transpose();
  st.x = s.X * xbasis_.S().row(j).transpose();
  st.c = blade_controls(s.c, blade(b));
  if (air_) st.motion = hub_motion(s, qbasis_.S().row(j), qbasis_.S1().row(j), qbasis_.S2().row(j));
  if (!sources_.empty()) st.coefficients = &sources_[static_cast<std::size_t>((dissimilar() ? b : 0) * basis_.samples() + j)];
  return st;
}

void PeriodicProblem::set_coefficient_increments(std::vector<std::vector<AirfoilCoefficients>> deltas) {
  if (!deltas.empty() && static_cast<int>(deltas.size()) != basis_.samples() * solved())
    throw InputError("", "unsteady increments", "one set per azimuth of the harmonic balance (and solved blade) is needed");
  deltas_ = std::move(deltas);
  sources_.clear();
  for (const auto& d : deltas_) sources_.emplace_back(&d);
}

InstantState PeriodicProblem::instant_at(const PeriodicSolution& s, double psi, int b) const {
  InstantState st;
  st.psi = psi + 2.0 * std::numbers::pi * b / blades_;
  Eigen::RowVectorXd B, B1, B2;
  basis_rows(basis_, psi, B, B1, B2);
  const Eigen::MatrixXd& E = modal(s, b);
  st.eta = E * B.transpose();
  st.deta = E * B1.transpose();
  st.x = s.X * xbasis_.basis_at(psi).transpose();
  st.c = blade_controls(s.c, blade(b));
  if (air_) st.motion = hub_motion(s, psi);
  return st;
}

PeriodicProblem::Evaluation PeriodicProblem::evaluate(const PeriodicSolution& s, bool jacobian) const {
  Evaluation ev;
  const int nt = basis_.samples(), B = solved();
  ev.at.assign(static_cast<std::size_t>(B), std::vector<InstantResult>(static_cast<std::size_t>(nt)));
  if (air_) ev.hub.assign(static_cast<std::size_t>(nt), Vector6d::Zero());
  for (int b = 0; b < B; ++b)
    for (int j = 0; j < nt; ++j) {
      const InstantState st = instant(s, j, b);
      InstantResult& r = ev.at[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)];
      r = detail::evaluate(blade(b), st, jacobian);
      if (!air_) continue;
      // The hub loads by force summation: the aerodynamic resultant and the inertial loads (with the
      // hub's own motion). Identical blades: blade k at psi_j + 2 pi k / N is blade 0 at j + k nt / N.
      const Vector6d root = r.aero + inertial_root_load(blade(b), st, modal(s, b) * basis_.S2().row(j).transpose());
      if (dissimilar()) {
        ev.hub[static_cast<std::size_t>(j)] += aero::to_hub_frame(root, st.psi);
      } else {
        for (int k = 0; k < blades_; ++k)
          ev.hub[static_cast<std::size_t>((j + nt - k * nt / blades_) % nt)] += aero::to_hub_frame(root, st.psi);
      }
    }
  // Forcing of all blades at each time point. Identical blades: blade k at psi_j + 2 pi k / N is blade
  // 0 at grid point j + k nt / N.
  ev.tau.assign(static_cast<std::size_t>(nt), Eigen::VectorXd::Zero(nx_));
  for (int j = 0; j < nt; ++j) {
    Eigen::VectorXd& t = ev.tau[static_cast<std::size_t>(j)];
    if (dissimilar())
      for (int b = 0; b < B; ++b) t += ev.at[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)].F;
    else
      for (int k = 0; k < blades_; ++k) t += ev.at[0][static_cast<std::size_t>((j + k * nt / blades_) % nt)].F;
  }
  const double span = trim_.flap_span;
  // Means: the blades summed at each time point (identical: blade 0 counted N times); the tip-path
  // plane from each blade's flapping in its own azimuth, averaged over the blades.
  const double w = dissimilar() ? 1.0 / nt : static_cast<double>(blades_) / nt;
  for (int b = 0; b < B; ++b)
    for (int j = 0; j < nt; ++j) {
      const InstantResult& r = ev.at[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)];
      const double psi = basis_.psi(j) + 2.0 * std::numbers::pi * b / blades_;
      const double c = std::cos(psi), sn = std::sin(psi);
      ev.means(0) += w * (r.aero(0) * c - r.aero(1) * sn);
      ev.means(1) += w * (r.aero(0) * sn + r.aero(1) * c);
      ev.means(2) += w * r.aero(2);
      ev.means(3) += w * (r.aero(3) * c - r.aero(4) * sn);
      ev.means(4) += w * (r.aero(3) * sn + r.aero(4) * c);
      ev.means(5) += w * r.aero(5);
      const int own = (j + b * nt / blades_) % nt;  // blade b's azimuth on the grid
      for (int h = 0; h < std::min(3, basis_.size()); ++h) ev.means(6 + h) += basis_.P()(h, own) * r.tip_flap / (span * B);
    }
  return ev;
}

namespace {

/// Trim residuals from the rotor means (see TrimProblem) [-].
Eigen::VectorXd trim_residual(const TrimProblem& t, const Eigen::Matrix<double, kMeans, 1>& mv, const Controls& c,
                              double thrust_scale, double radius, double density, double V) {
  const double ct = mv(2) / thrust_scale;
  if (t.collective_only) return Eigen::VectorXd::Constant(1, ct / t.ct - 1.0);
  Eigen::VectorXd r;
  switch (t.type) {
    case TrimType::None: return r;
    case TrimType::WindTunnel:
      r.resize(3);
      r << ct / t.ct - 1.0, mv(7), mv(8);
      return r;
    case TrimType::Moments: {
      const double T = t.ct * thrust_scale;
      r.resize(3);
      r << ct / t.ct - 1.0, (mv(3) - t.roll) / (T * radius), (mv(4) - t.pitch) / (T * radius);
      return r;
    }
    case TrimType::Propulsive: {
      const double W = t.weight, D = 0.5 * density * V * V * t.drag_area;
      const double sa = std::sin(c.shaft), ca = std::cos(c.shaft);
      r.resize(4);
      r << (-mv(0) * sa + mv(2) * ca - W) / W, (mv(0) * ca + mv(2) * sa + D) / W, mv(3) / (W * radius), mv(4) / (W * radius);
      return r;
    }
  }
  return r;
}

/// One blade's rotating-frame loads at azimuth psi -> hub frame, as a matrix (aero::to_hub_frame).
Eigen::Matrix<double, 6, 6> hub_rotation(double psi) {
  Eigen::Matrix<double, 6, 6> H;
  for (int k = 0; k < 6; ++k) H.col(k) = aero::to_hub_frame(Vector6d::Unit(k), psi);
  return H;
}

}  // namespace

Eigen::MatrixXd PeriodicProblem::trim_sensitivity(const PeriodicSolution& s, const Evaluation& ev) const {
  const BladeAero& b0 = blade_.front();
  auto trim_of = [&](const Eigen::Matrix<double, kMeans, 1>& mv) {
    return trim_residual(trim_, mv, s.c, b0.thrust_scale, b0.env.radius, b0.env.density, flight_speed(b0.env, s.c.shaft));
  };
  const Eigen::VectorXd t0 = trim_of(ev.means);
  Eigen::MatrixXd dt(t0.size(), kMeans);
  for (int k = 0; k < kMeans; ++k) {
    Eigen::Matrix<double, kMeans, 1> mp = ev.means;
    const double hstep = kDifferenceStep * std::max({1.0, std::abs(mp(k)), b0.thrust_scale * kMotionStep});
    mp(k) += hstep;
    dt.col(k) = (trim_of(mp) - t0) / hstep;
  }
  return dt;
}

Eigen::VectorXd PeriodicProblem::residual(const PeriodicSolution& s, const Evaluation& ev) const {
  const int NX = xbasis_.size(), nt = basis_.samples();
  const Eigen::MatrixXd D = basis_.D();
  const Eigen::MatrixXd D2t = (D * D).transpose();
  const Eigen::VectorXd Rt = trim_residual(trim_, ev.means, s.c, blade_.front().thrust_scale, blade_.front().env.radius,
                                           blade_.front().env.density, flight_speed(blade_.front().env, s.c.shaft));
  Eigen::VectorXd out(ns_ + nx_ * NX + na_ + Rt.size());
  for (int b = 0; b < solved(); ++b) {
    const ModalModel& m = *blade(b).modal;
    const int n = n_[static_cast<std::size_t>(b)];
    const double W = m.omega;
    const Eigen::MatrixXd& E = modal(s, b);
    Eigen::MatrixXd Qt(n, nt);
    for (int j = 0; j < nt; ++j) Qt.col(j) = ev.at[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)].Q;
    const Eigen::MatrixXd Rs =
        W * W * E * D2t + W * m.D * E * D.transpose() + m.lambda.asDiagonal() * E - Qt * basis_.P().transpose();
    out.segment(offset_[static_cast<std::size_t>(b)], Rs.size()) = Eigen::Map<const Eigen::VectorXd>(Rs.data(), Rs.size());
  }
  Eigen::MatrixXd Rx = Eigen::MatrixXd::Zero(nx_, NX);
  if (nx_ > 0) {
    const InflowModel& inflow = *blade_.front().inflow;
    const RotorFlow flow = rotor_flow(blade_.front().env, s.c.shaft);
    const Eigen::MatrixXd Xd = s.X * xbasis_.D().transpose();
    Eigen::MatrixXd rt(nx_, nt);
    for (int j = 0; j < nt; ++j) {
      const Eigen::VectorXd x = s.X * xbasis_.S().row(j).transpose();
      const Eigen::VectorXd xd = Xd * xbasis_.S().row(j).transpose();
      rt.col(j) = inflow.residual(x, xd, ev.tau[static_cast<std::size_t>(j)], flow);
    }
    Rx = rt * xbasis_.P().transpose();
  }
  out.segment(ns_, Rx.size()) = Eigen::Map<const Eigen::VectorXd>(Rx.data(), Rx.size());
  if (air_) {
    // The airframe's modal equations q'' + 2 zeta omega q' + omega^2 q = Phi' F_hub(t) in time
    // t = psi / Omega, projected on its harmonics; the mean rows hold the mean at zero.
    const AirframeCoupling& a = *air_;
    const double W = blade_.front().modal->omega;
    const Eigen::MatrixXd Dq = qbasis_.D();
    Eigen::MatrixXd F(6, nt);
    for (int j = 0; j < nt; ++j) F.col(j) = ev.hub[static_cast<std::size_t>(j)];
    Eigen::MatrixXd Ra = W * W * s.A * (Dq * Dq).transpose() +
                         W * (2.0 * a.zeta.cwiseProduct(a.omega)).asDiagonal() * s.A * Dq.transpose() +
                         a.omega.cwiseAbs2().asDiagonal() * s.A - a.hub.transpose() * F * qbasis_.P().transpose();
    Ra.col(0) = air_mean_stiffness_.cwiseProduct(s.A.col(0));
    out.segment(ns_ + Rx.size(), na_) = Eigen::Map<const Eigen::VectorXd>(Ra.data(), Ra.size());
  }
  out.tail(Rt.size()) = Rt;
  return out;
}

Eigen::VectorXd PeriodicProblem::residual(const PeriodicSolution& s) const { return residual(s, evaluate(s, false)); }

Eigen::VectorXd PeriodicProblem::weights() const {
  const int NH = basis_.size(), NX = xbasis_.size();
  const int nu = static_cast<int>(unknown_controls().size());
  Eigen::VectorXd w(ns_ + nx_ * NX + na_ + nu);
  for (int b = 0; b < solved(); ++b) {
    const ModalModel& m = *blade(b).modal;
    const auto bb = static_cast<std::size_t>(b);
    const double floor = kNeutralModeStiffness * m.omega * m.omega;  // neutral modes (a lag hinge on the shaft)
    for (int h = 0; h < NH; ++h)
      for (int i = 0; i < n_[bb]; ++i) w(offset_[bb] + i + n_[bb] * h) = mode_scale_[bb](i) / std::max(m.lambda(i), floor);
  }
  w.segment(ns_, nx_ * NX).setOnes();
  // Airframe: the modal force as the hub displacement it would give at the lowest harmonic (or the
  // mode's frequency, when higher), over R.
  for (int h = 0; h < (air_ ? qbasis_.size() : 0); ++h)
    for (Eigen::Index i = 0; i < air_->omega.size(); ++i)
      w(ns_ + nx_ * NX + i + air_->omega.size() * h) = air_scale_(i) / air_mean_stiffness_(i);
  w.tail(nu).setOnes();
  return w;
}

void PeriodicProblem::apply(PeriodicSolution& s, const Eigen::VectorXd& dz, double a) const {
  const int NH = basis_.size(), NX = xbasis_.size();
  for (int b = 0; b < solved(); ++b)
    modal(s, b) += a * Eigen::Map<const Eigen::MatrixXd>(dz.data() + offset_[static_cast<std::size_t>(b)],
                                                         n_[static_cast<std::size_t>(b)], NH);
  s.X += a * Eigen::Map<const Eigen::MatrixXd>(dz.data() + ns_, nx_, NX);
  if (air_) s.A += a * Eigen::Map<const Eigen::MatrixXd>(dz.data() + ns_ + nx_ * NX, s.A.rows(), s.A.cols());
  const std::vector<int> u = unknown_controls();
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double d = a * dz(ns_ + nx_ * NX + na_ + static_cast<Eigen::Index>(k));
    switch (u[k]) {
      case 0: s.c.theta0 += d; break;
      case 1: s.c.theta1c += d; break;
      case 2: s.c.theta1s += d; break;
      default: s.c.shaft += d; break;
    }
  }
}

double PeriodicProblem::step_norm(const Eigen::VectorXd& dz) const {
  const int NH = basis_.size();
  double out = 0.0;
  for (int b = 0; b < solved(); ++b) {
    const auto bb = static_cast<std::size_t>(b);
    for (int h = 0; h < NH; ++h)
      for (int i = 0; i < n_[bb]; ++i) out = std::max(out, std::abs(dz(offset_[bb] + i + n_[bb] * h)) * mode_scale_[bb](i));
  }
  const Eigen::Index aq = ns_ + nx_ * xbasis_.size();
  for (Eigen::Index k = ns_; k < dz.size(); ++k) {
    const bool air = k >= aq && k < aq + na_;
    out = std::max(out, std::abs(dz(k)) * (air ? air_scale_((k - aq) % air_scale_.size()) : 1.0));
  }
  return out;
}

Eigen::MatrixXd PeriodicProblem::jacobian(const PeriodicSolution& s, const Evaluation& ev, const Eigen::VectorXd& R) const {
  const int NH = basis_.size(), NX = xbasis_.size(), nt = basis_.samples(), B = solved();
  const std::vector<int> u = unknown_controls();
  const int nu = static_cast<int>(u.size());
  const int nxs = nx_ * NX, nz = ns_ + nxs + na_ + nu, ctl = ns_ + nxs + na_;
  const Eigen::MatrixXd& S = basis_.S();
  const Eigen::MatrixXd& S1 = basis_.S1();
  const Eigen::MatrixXd& P = basis_.P();
  const Eigen::MatrixXd D = basis_.D();
  const Eigen::MatrixXd D2 = D * D;
  const Eigen::MatrixXd& Sx = xbasis_.S();
  const Eigen::MatrixXd& Sx1 = xbasis_.S1();
  const Eigen::MatrixXd& Px = xbasis_.P();
  // Identical blades: blade 0 stands for all N in the inflow forcing and the means (their harmonics
  // are multiples of N, where the shifted copies add up to N times blade 0).
  const double copies = dissimilar() ? 1.0 : blades_;
  const double span = trim_.flap_span;
  const BladeAero& b0 = blade_.front();
  const InflowModel& inflow = *b0.inflow;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nz, nz);
  // Structure, linear part.
  for (int b = 0; b < B; ++b) {
    const ModalModel& m = *blade(b).modal;
    const int n = n_[static_cast<std::size_t>(b)], o = offset_[static_cast<std::size_t>(b)];
    const double W = m.omega;
    for (int h = 0; h < NH; ++h)
      for (int g = 0; g < NH; ++g) {
        auto blk = J.block(o + n * h, o + n * g, n, n);
        if (D2(h, g) != 0.0) blk.diagonal().array() += W * W * D2(h, g);
        if (D(h, g) != 0.0) blk += W * D(h, g) * m.D;
        if (h == g) blk.diagonal() += m.lambda;
      }
  }
  const RotorFlow flow = rotor_flow(b0.env, s.c.shaft);
  Eigen::Matrix<double, kMeans, Eigen::Dynamic> ME = Eigen::MatrixXd::Zero(kMeans, ns_);
  Eigen::Matrix<double, kMeans, Eigen::Dynamic> MX = Eigen::MatrixXd::Zero(kMeans, nxs);
  for (int j = 0; j < nt; ++j) {
    // Inflow: d g / d x by differences of the (cheap) inflow residual, and the forcing's d/dx.
    Eigen::MatrixXd dg(nx_, nx_), Fx = Eigen::MatrixXd::Zero(nx_, nx_);
    if (nx_ > 0) {
      const Eigen::VectorXd x = s.X * Sx.row(j).transpose();
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(nx_);
      const Eigen::VectorXd g0 = inflow.residual(x, z, z, flow);
      for (int c = 0; c < nx_; ++c) {
        Eigen::VectorXd xp = x;
        const double hstep = kDifferenceStep * std::max(kInflowStepFloor, std::abs(x(c)));
        xp(c) += hstep;
        dg.col(c) = (inflow.residual(xp, z, z, flow) - g0) / hstep;
      }
      for (int b = 0; b < B; ++b) Fx += copies * ev.at[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)].F_x;
      const Eigen::MatrixXd& Mi = inflow.mass();
      for (int hx = 0; hx < NX; ++hx) {
        const double a = Px(hx, j);
        if (a == 0.0) continue;
        for (int g = 0; g < NX; ++g) {
          auto blk = J.block(ns_ + nx_ * hx, ns_ + nx_ * g, nx_, nx_);
          if (Sx1(j, g) != 0.0 && Mi.size()) blk += a * Sx1(j, g) * Mi;
          if (Sx(j, g) != 0.0) blk += a * Sx(j, g) * (dg - Fx);
        }
      }
    }
    for (int b = 0; b < B; ++b) {
      const InstantResult& r = ev.at[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)];
      const int n = n_[static_cast<std::size_t>(b)], o = offset_[static_cast<std::size_t>(b)];
      // Structure rows of blade b.
      for (int h = 0; h < NH; ++h) {
        const double a = P(h, j);
        if (a == 0.0) continue;
        for (int g = 0; g < NH; ++g) {
          const double c0 = a * S(j, g), c1 = a * S1(j, g);
          if (c0 != 0.0) J.block(o + n * h, o + n * g, n, n) -= c0 * r.Q_eta;
          if (c1 != 0.0) J.block(o + n * h, o + n * g, n, n) -= c1 * r.Q_deta;
        }
        for (int g = 0; g < NX && nx_ > 0; ++g) J.block(o + n * h, ns_ + nx_ * g, n, nx_) -= a * Sx(j, g) * r.Q_x;
      }
      // Inflow rows: the forcing's dependence on blade b's motion.
      for (int hx = 0; hx < NX && nx_ > 0; ++hx) {
        const double a = Px(hx, j);
        if (a == 0.0) continue;
        for (int g = 0; g < NH; ++g) {
          const double c0 = a * S(j, g), c1 = a * S1(j, g);
          if (c0 != 0.0) J.block(ns_ + nx_ * hx, o + n * g, nx_, n) -= copies * c0 * r.F_eta;
          if (c1 != 0.0) J.block(ns_ + nx_ * hx, o + n * g, nx_, n) -= copies * c1 * r.F_deta;
        }
      }
      // Rotor means: d/dE and d/dX through the aerodynamic resultants and the tip displacement.
      if (nu > 0) {
        const double psi = basis_.psi(j) + 2.0 * std::numbers::pi * b / blades_;
        const double c = std::cos(psi), sn = std::sin(psi), wj = copies / nt;
        const int own = (j + b * nt / blades_) % nt;
        Eigen::Matrix<double, kMeans, 7> T = Eigen::Matrix<double, kMeans, 7>::Zero();
        T(0, 0) = wj * c, T(0, 1) = -wj * sn, T(1, 0) = wj * sn, T(1, 1) = wj * c, T(2, 2) = wj;
        T(3, 3) = wj * c, T(3, 4) = -wj * sn, T(4, 3) = wj * sn, T(4, 4) = wj * c, T(5, 5) = wj;
        for (int h = 0; h < std::min(3, NH); ++h) T(6 + h, 6) = P(h, own) / (span * B);
        Eigen::MatrixXd Ae(7, n), Ad(7, n), Axm(7, nx_);
        Ae << r.A_eta, blade(b).at->G_tip.row(2);
        Ad << r.A_deta, Eigen::RowVectorXd::Zero(n);
        Axm << r.A_x, Eigen::RowVectorXd::Zero(nx_);
        const Eigen::MatrixXd TAe = T * Ae, TAd = T * Ad, TAx = T * Axm;
        for (int g = 0; g < NH; ++g) ME.middleCols(o + n * g, n) += S(j, g) * TAe + S1(j, g) * TAd;
        for (int g = 0; g < NX && nx_ > 0; ++g) MX.middleCols(nx_ * g, nx_) += Sx(j, g) * TAx;
      }
    }
  }
  // Trim rows: the trim residual is a function of the means (and the controls).
  const Eigen::MatrixXd dt = nu > 0 ? trim_sensitivity(s, ev) : Eigen::MatrixXd();
  if (nu > 0) {
    J.block(ctl, 0, nu, ns_) = dt * ME;
    if (nxs) J.block(ctl, ns_, nu, nxs) = dt * MX;
    // Controls: differences of the whole residual.
    for (int k = 0; k < nu; ++k) {
      PeriodicSolution sp = s;
      const double hstep = kControlStep;
      switch (u[static_cast<std::size_t>(k)]) {
        case 0: sp.c.theta0 += hstep; break;
        case 1: sp.c.theta1c += hstep; break;
        case 2: sp.c.theta1s += hstep; break;
        default: sp.c.shaft += hstep; break;
      }
      J.col(ctl + k) = (residual(sp) - R) / hstep;
    }
  }
  if (air_) airframe_jacobian(s, ev, dt, J);
  return J;
}

PeriodicProblem::RootDerivatives PeriodicProblem::root_derivatives(const PeriodicSolution& s, int b) const {
  // About the blade's mean state (its coning and mean lag, which turn its inertial loads into hub
  // moments; the linearisation point of the first solution is the blade in vacuo), at psi = 0 on a
  // fixed hub: one-sided differences.
  const BladeAero& ba = blade(b);
  const int n = n_[static_cast<std::size_t>(b)];
  InstantState st;
  st.eta = modal(s, b).col(0);
  st.deta = Eigen::VectorXd::Zero(n);
  st.x = Eigen::VectorXd::Zero(nx_);
  st.c = blade_controls(s.c, ba);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const Vector6d r0 = inertial_root_load(ba, st, z);
  RootDerivatives d{Eigen::MatrixXd(6, n), Eigen::MatrixXd(6, n), Eigen::MatrixXd(6, n)};
  for (int k = 0; k < n; ++k) {
    const double h = kMotionStep / std::max(mode_scale_[static_cast<std::size_t>(b)](k), kScaleFloor);
    InstantState sp = st;
    sp.eta(k) += h;
    d.eta.col(k) = (inertial_root_load(ba, sp, z) - r0) / h;
    sp = st;
    sp.deta(k) += h;
    d.deta.col(k) = (inertial_root_load(ba, sp, z) - r0) / h;
    Eigen::VectorXd e2 = z;
    e2(k) += h;
    d.eta2.col(k) = (inertial_root_load(ba, st, e2) - r0) / h;
  }
  return d;
}

PeriodicProblem::MotionDerivatives PeriodicProblem::motion_derivatives(const PeriodicSolution& s, int j, int b) const {
  // Central differences for the modal force (quadratic in w: about this instant's rates), one-sided
  // for the root load (9 force summations), each in the hub-frame increment whose rotating components
  // at the blade's azimuth are a unit vector.
  const BladeAero& ba = blade(b);
  const ModalModel& m = *ba.modal;
  const InstantState st = instant(s, j, b);
  const HubMotion h0 = *st.motion;
  const Eigen::VectorXd e2 = modal(s, b) * basis_.S2().row(j).transpose();
  auto modal_inertia = [&](const HubMotion& hm) -> Eigen::VectorXd {
    return motion_modal_force(m, std::optional<HubMotion>(hm), st.psi);
  };
  const InertialRootLoad inertial(ba, st, e2);  // the mass points placed once for the 10 motions
  auto root = [&](const HubMotion& hm) -> Vector6d { return inertial(hm); };
  const Vector6d r0 = root(h0);
  const int n = m.size();
  MotionDerivatives d;
  for (Eigen::MatrixXd* M : {&d.Q_a, &d.Q_w, &d.Q_dw}) M->resize(n, 3);
  for (Eigen::MatrixXd* M : {&d.R_a, &d.R_w, &d.R_dw}) M->resize(6, 3);
  const double ha = kRateStep * m.omega * m.omega * ba.env.radius, hw = kRateStep * m.omega, hd = hw * m.omega;
  for (int k = 0; k < 3; ++k) {
    const Vector3d ek = rotating_to_hub(Vector3d::Unit(k), st.psi);
    auto column = [&](Vector3d HubMotion::*field, double h, Eigen::MatrixXd& Q, Eigen::MatrixXd& R) {
      HubMotion p = h0, q = h0;
      p.*field += h * ek, q.*field -= h * ek;
      Q.col(k) = (modal_inertia(p) - modal_inertia(q)) / (2 * h);
      const double hr = kRootRateStep * h;  // small: the root load's dependence on w is quadratic too
      p = h0, p.*field += hr * ek;
      R.col(k) = (root(p) - r0) / hr;
    };
    column(&HubMotion::a, ha, d.Q_a, d.R_a);
    column(&HubMotion::w, hw, d.Q_w, d.R_w);
    column(&HubMotion::dw, hd, d.Q_dw, d.R_dw);
  }
  return d;
}

void PeriodicProblem::airframe_rows(const PeriodicSolution& s, const Evaluation& ev, Eigen::MatrixXd& J) const {
  const AirframeCoupling& a = *air_;
  const int nq = static_cast<int>(a.omega.size()), NQ = qbasis_.size(), NH = basis_.size(), NX = xbasis_.size();
  const int nt = basis_.samples(), aq = ns_ + nx_ * NX;
  // Identical blades: blade 0 stands for all N (the airframe's harmonics are multiples of N).
  const double copies = dissimilar() ? 1.0 : blades_;
  const Eigen::MatrixXd& Pq = qbasis_.P();
  const Eigen::MatrixXd& S = basis_.S();
  const Eigen::MatrixXd& S1 = basis_.S1();
  const Eigen::MatrixXd& S2 = basis_.S2();
  const Eigen::MatrixXd& Sx = xbasis_.S();
  for (int b = 0; b < solved(); ++b) {
    const auto bb = static_cast<std::size_t>(b);
    const int n = n_[bb], o = offset_[bb];
    const RootDerivatives rd = root_derivatives(s, b);
    for (int j = 0; j < nt; ++j) {
      const InstantResult& r = ev.at[bb][static_cast<std::size_t>(j)];
      const Eigen::MatrixXd G = copies * a.hub.transpose() * hub_rotation(basis_.psi(j) + 2.0 * std::numbers::pi * b / blades_);
      const Eigen::MatrixXd Ge = G * (r.A_eta + rd.eta), Gd = G * (r.A_deta + rd.deta), G2 = G * rd.eta2;
      const Eigen::MatrixXd Gx = G * r.A_x;
      for (int h = 1; h < NQ; ++h) {  // the mean rows hold the means only
        const double w = Pq(h, j);
        if (w == 0.0) continue;
        for (int g = 0; g < NH; ++g) {
          const double c0 = w * S(j, g), c1 = w * S1(j, g), c2 = w * S2(j, g);
          if (c0 != 0.0 || c1 != 0.0 || c2 != 0.0) J.block(aq + nq * h, o + n * g, nq, n) -= c0 * Ge + c1 * Gd + c2 * G2;
        }
        for (int g = 0; g < NX && nx_ > 0; ++g)
          if (Sx(j, g) != 0.0) J.block(aq + nq * h, ns_ + nx_ * g, nq, nx_) -= w * Sx(j, g) * Gx;
      }
    }
  }
}

void PeriodicProblem::airframe_columns(const PeriodicSolution& s, const Evaluation& ev, const Eigen::MatrixXd& dt,
                                       Eigen::MatrixXd& J) const {
  const AirframeCoupling& a = *air_;
  const int nq = static_cast<int>(a.omega.size()), NQ = qbasis_.size(), NH = basis_.size(), NX = xbasis_.size();
  const int nt = basis_.samples(), aq = ns_ + nx_ * NX;
  const double copies = dissimilar() ? 1.0 : blades_;
  const double W = blade_.front().modal->omega;
  const Eigen::MatrixXd& Pq = qbasis_.P();
  const Eigen::MatrixXd& Sq = qbasis_.S();
  const Eigen::MatrixXd& Sq1 = qbasis_.S1();
  const Eigen::MatrixXd& Sq2 = qbasis_.S2();
  const Eigen::MatrixXd& P = basis_.P();
  const Eigen::MatrixXd& Px = xbasis_.P();
  const int nu = static_cast<int>(unknown_controls().size());
  Eigen::MatrixXd Mq = Eigen::MatrixXd::Zero(kMeans, na_);  // rotor means in the airframe unknowns
  for (int b = 0; b < solved(); ++b) {
    const auto bb = static_cast<std::size_t>(b);
    const int n = n_[bb], o = offset_[bb];
    for (int j = 0; j < nt; ++j) {
      const InstantResult& r = ev.at[bb][static_cast<std::size_t>(j)];
      const double psi = basis_.psi(j) + 2.0 * std::numbers::pi * b / blades_;
      Eigen::MatrixXd T(3, nq), Rr(3, nq);  // rotating components of the hub shapes
      for (int i = 0; i < nq; ++i) {
        T.col(i) = hub_to_rotating(a.hub.col(i).head<3>(), psi);
        Rr.col(i) = hub_to_rotating(a.hub.col(i).tail<3>(), psi);
      }
      // A quantity's derivatives in (q'', q', q) of every mode from its derivatives in the motion's
      // rotating components: a = W^2 T q'', w = W Rr q', dw = W^2 Rr q'', and the air's (v = W T q',
      // w, theta = Rr q) when it sees the motion.
      struct ByRate {
        Eigen::MatrixXd d2, d1, d0;
      };
      auto chain = [&](const Eigen::MatrixXd& Xa, const Eigen::MatrixXd& Xw, const Eigen::MatrixXd& Xdw,
                       const Eigen::MatrixXd& Xb) {
        ByRate c{W * W * (Xa * T + Xdw * Rr), W * (Xw * Rr), Eigen::MatrixXd::Zero(Xa.rows(), nq)};
        if (Xb.size() > 0) {
          c.d1 += W * (Xb.leftCols<3>() * T + Xb.middleCols<3>(3) * Rr);
          c.d0 += Xb.rightCols<3>() * Rr;
        }
        return c;
      };
      const MotionDerivatives md = motion_derivatives(s, j, b);
      const Eigen::MatrixXd zx = Eigen::MatrixXd::Zero(nx_, 3), z6 = Eigen::MatrixXd::Zero(6, 3);
      const ByRate Q = chain(md.Q_a, md.Q_w, md.Q_dw, r.Q_base);
      const ByRate F = chain(zx, zx, zx, r.F_base);
      const ByRate A = chain(z6, z6, z6, r.A_base);  // the aerodynamic resultant
      ByRate Rt = chain(md.R_a, md.R_w, md.R_dw, Eigen::MatrixXd());
      Rt.d2 += A.d2, Rt.d1 += A.d1, Rt.d0 += A.d0;  // the whole root load
      const Eigen::Matrix<double, 6, 6> H = hub_rotation(psi);
      const Eigen::MatrixXd G = copies * a.hub.transpose() * H;
      Eigen::Matrix<double, kMeans, 6> Tm = Eigen::Matrix<double, kMeans, 6>::Zero();
      Tm.topRows<6>() = (copies / nt) * H;  // the rotor means as evaluate() sums them
      for (int g = 1; g < NQ; ++g) {        // the means (g = 0) are held at zero
        const double c2 = Sq2(j, g), c1 = Sq1(j, g), c0 = Sq(j, g);
        if (c2 == 0.0 && c1 == 0.0 && c0 == 0.0) continue;
        const int col = aq + nq * g;
        for (int h = 0; h < NH; ++h)
          if (P(h, j) != 0.0) J.block(o + n * h, col, n, nq) -= P(h, j) * (c2 * Q.d2 + c1 * Q.d1 + c0 * Q.d0);
        for (int hx = 0; hx < NX && nx_ > 0; ++hx)
          if (Px(hx, j) != 0.0) J.block(ns_ + nx_ * hx, col, nx_, nq) -= copies * Px(hx, j) * (c2 * F.d2 + c1 * F.d1 + c0 * F.d0);
        const Eigen::MatrixXd dG = G * (c2 * Rt.d2 + c1 * Rt.d1 + c0 * Rt.d0);
        for (int h = 1; h < NQ; ++h)
          if (Pq(h, j) != 0.0) J.block(aq + nq * h, col, nq, nq) -= Pq(h, j) * dG;
        if (nu > 0) Mq.middleCols(nq * g, nq) += Tm * (c2 * A.d2 + c1 * A.d1 + c0 * A.d0);
      }
    }
  }
  if (nu > 0) J.block(aq + na_, aq, nu, na_) = dt * Mq;
}

void PeriodicProblem::airframe_jacobian(const PeriodicSolution& s, const Evaluation& ev, const Eigen::MatrixXd& dt,
                                        Eigen::MatrixXd& J) const {
  airframe_rows(s, ev, J);
  airframe_columns(s, ev, dt, J);
  // The airframe's own modal equations, and the means' rows.
  const AirframeCoupling& a = *air_;
  const int nq = static_cast<int>(a.omega.size()), NQ = qbasis_.size(), aq = ns_ + nx_ * xbasis_.size();
  const double W = blade_.front().modal->omega;
  const Eigen::MatrixXd Dq = qbasis_.D(), Dq2 = Dq * Dq;
  for (int i = 0; i < nq; ++i) {
    J(aq + i, aq + i) = air_mean_stiffness_(i);
    for (int h = 1; h < NQ; ++h)
      for (int g = 1; g < NQ; ++g) {
        double v = W * W * Dq2(h, g) + W * 2.0 * a.zeta(i) * a.omega(i) * Dq(h, g);
        if (h == g) v += a.omega(i) * a.omega(i);
        if (v != 0.0) J(aq + i + nq * h, aq + i + nq * g) += v;
      }
  }
}

PeriodicSolution PeriodicProblem::solve(PeriodicSolution s, bool keep_jacobian) const {
  const int NH = basis_.size(), NX = xbasis_.size();
  bool sizes = s.E.rows() == n_[0] && s.E.cols() == NH && s.X.rows() == nx_ && s.X.cols() == NX &&
               static_cast<int>(s.E_rest.size()) == solved() - 1;
  for (int b = 1; sizes && b < solved(); ++b)
    sizes = modal(s, b).rows() == n_[static_cast<std::size_t>(b)] && modal(s, b).cols() == NH;
  if (air_) sizes = sizes && s.A.rows() == air_->omega.size() && s.A.cols() == qbasis_.size();
  if (!sizes) throw InputError("", "periodic solution", "start of another problem");
  const int nu = static_cast<int>(unknown_controls().size());
  const int nz = ns_ + nx_ * NX + na_ + nu;
  const Eigen::VectorXd w = weights();

  JacobianLU& lu = lu_;
  bool fresh = !(keep_jacobian && have_lu_ && lu_.rows() == nz);
  Evaluation ev = evaluate(s, fresh);
  Eigen::VectorXd R = residual(s, ev);
  double rnorm = R.cwiseProduct(w).norm();
  s.converged = false;
  s.iterations = 0;
  // Newton with the Jacobian kept while it works: a fresh one when the last step needed backtracking
  // or reduced the residual by less than a factor 4 (the aerodynamic part costs 13 station
  // evaluations per station and azimuth; near the solution one Jacobian serves several steps).
  for (int it = 0; it < opt_.max_iterations; ++it) {
    if (fresh) {
      lu.compute(jacobian(s, ev, R), offset_, ns_);
      have_lu_ = true;
    }
    const Eigen::VectorXd dz = -lu.solve(R);
    if (!dz.allFinite()) break;
    // Backtracking on the weighted residual norm.
    double a = 1.0;
    PeriodicSolution trial;
    Eigen::VectorXd Rt;
    double tnorm = INFINITY;
    Evaluation evt;
    for (int k = 0; k < 12; ++k, a *= 0.5) {
      trial = s;
      apply(trial, dz, a);
      evt = evaluate(trial, false);
      Rt = residual(trial, evt);
      tnorm = Rt.cwiseProduct(w).norm();
      if (std::isfinite(tnorm) && tnorm <= (1.0 - kArmijo * a) * rnorm) break;
    }
    if (!std::isfinite(tnorm)) break;
    const double step = a * step_norm(dz);
    const bool slow = a < 1.0 || tnorm > 0.25 * rnorm;
    if (slow && !fresh) {
      // A kept Jacobian that no longer gives a good step: retry from the same point with a fresh one.
      fresh = true;
      ev = evaluate(s, true);
      continue;
    }
    s = trial;
    s.iterations = it + 1;
    s.step = step;
    R = Rt;
    rnorm = tnorm;
    // Converged when the step is small and the equations hold: a small step alone can be a stall
    // of Newton on a singular Jacobian (momentum inflow at zero thrust has dg/dx = 0).
    if (step <= opt_.tolerance && rnorm <= kResidualTolerance) {
      s.converged = true;
      break;
    }
    fresh = slow;
    if (fresh) ev = evaluate(s, true);
  }
  s.residual = rnorm;
  s.trim_residual = nu > 0 ? R.tail(nu).cwiseAbs().maxCoeff() : 0.0;
  return s;
}

PeriodicProblem::Means PeriodicProblem::means(const PeriodicSolution& s) const {
  const Evaluation ev = evaluate(s, false);
  Means out;
  out.force = ev.means.segment<3>(0);
  out.moment = ev.means.segment<3>(3);
  out.thrust = ev.means(2);
  out.torque = -ev.means(5);
  out.beta0 = ev.means(6);
  out.beta1c = ev.means(7);
  out.beta1s = ev.means(8);
  return out;
}

}  // namespace cbm::dyn::detail
