#include "time_march.hpp"
#include "numerics.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "blade_loads.hpp"
#include "cbm/aero/hub_loads.hpp"
#include "cbm/error.hpp"

namespace cbm::dyn::detail {
namespace {

constexpr int kBladeNewton = 8;  // Newton iterations of one blade's step
constexpr int kSlowNewton = 5;   // iterations beyond which the blade's Jacobian is refreshed
// Scaled displacement change (over R) that ends a blade's Newton, and the change of blades and
// inflow that ends the sweeps: far below the step's own error (O(h^2), ~1e-5 at 1 deg steps) and
// the march's convergence measures (1e-7), so the iterations add nothing to the error. (1e-10
// would leave the UH-60A pull-up's hub loads within 1e-9 of the thrust and save a fifth of its
// time, but a periodic march then repeats to only 1e-8 of the thrust from one revolution to the next.)
constexpr double kBladeStepTolerance = 1e-12;
constexpr double kSweepTolerance = 1e-10;
// The inflow states' Newton of a step stops at a change of 1e-14 (round-off of inflow ratios of 1e-2 to
// 1e-1) [-].
constexpr double kInflowNewtonStep = 1e-14;

/// Newton on the inflow states: r(x) = 0 with a forward-difference Jacobian.
template <class Residual>
Eigen::VectorXd solve_inflow(Eigen::VectorXd x, int iterations, const Residual& residual) {
  const Eigen::Index nx = x.size();
  for (int it = 0; it < iterations; ++it) {
    const Eigen::VectorXd r = residual(x);
    Eigen::MatrixXd Jx(nx, nx);
    for (Eigen::Index c = 0; c < nx; ++c) {
      Eigen::VectorXd xp = x;
      const double hs = kDifferenceStep * std::max(kInflowStepFloor, std::abs(x(c)));
      xp(c) += hs;
      Jx.col(c) = (residual(xp) - r) / hs;
    }
    const Eigen::VectorXd dx = -Jx.partialPivLu().solve(r);
    x += dx;
    if (dx.cwiseAbs().maxCoeff() < kInflowNewtonStep) break;
  }
  return x;
}

}  // namespace

Eigen::VectorXd mode_scales(const BladeAero& b) {
  const ModalModel& m = *b.modal;
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(m.size());
  for (const BeamNode& nd : b.sys->nodes)
    for (int cc = 0; cc < 6; ++cc)
      if (nd.dof[cc] >= 0)
        for (int i = 0; i < m.size(); ++i)
          scale(i) = std::max(scale(i), (cc < 3 ? 1.0 / b.env.radius : 1.0) * std::abs(m.Phi(nd.dof[cc], i)));
  return scale;
}

RotorMarch::RotorMarch(const PeriodicProblem& pb, const Controls& c, double ct_guess, const TimeMarchOptions& o,
                       const UnsteadySections* sections)
    : pb_(pb), b_(pb.blade()), o_(o), c_(c) {
  N_ = pb.blades();
  nx_ = b_.inflow->size();
  steps_ = std::max(4 * N_, (o.steps_per_rev + N_ - 1) / N_ * N_);
  h_ = 2.0 * std::numbers::pi / steps_;
  const PeriodicSolution start = pb.initial(c, ct_guess);
  x_ = nx_ ? Eigen::VectorXd(start.X.col(0)) : Eigen::VectorXd();
  for (int k = 0; k < N_; ++k) eta_.push_back(Eigen::VectorXd::Zero(pb.blade(k).modal->size()));
  deta_ = eta_;
  dd_ = eta_;
  lu_.resize(static_cast<std::size_t>(N_));
  stale_.assign(static_cast<std::size_t>(N_), 1);
  // Every blade's unsteady sections march with it: each evaluation of a step starts again from the
  // states at the step's start; they move on when the step is done.
  if (sections)
    for (int k = 0; k < N_; ++k) marching_.emplace_back(*sections, h_);
  if (pb.coupled()) q_ = dq_ = ddq_ = Eigen::VectorXd::Zero(pb.airframe().omega.size());
  initial_accelerations();
}

Vector6d RotorMarch::hub_loads_of(double psi, const std::vector<Eigen::VectorXd>& e, const std::vector<Eigen::VectorXd>& de,
                                  const std::vector<Eigen::VectorXd>& dd, const Eigen::VectorXd& x, const Controls& c,
                                  const HubMotion* motion) const {
  Vector6d F = Vector6d::Zero();
  for (int k = 0; k < N_; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const InstantState st = state_at(k, psi, e[kk], de[kk], x, c, motion);
    const Vector6d root = evaluate(pb_.blade(k), st, false).aero + inertial_root_load(pb_.blade(k), st, dd[kk]);
    F += aero::to_hub_frame(root, st.psi);
  }
  return F;
}

void RotorMarch::release_airframe(const Vector6d& mean_hub_load) {
  const AirframeCoupling& af = pb_.airframe();
  const auto nq = af.omega.size();
  const double W = b_.modal->omega, h = h_;
  hub_mean_ = mean_hub_load;
  if (!air_on_) {
    // The rotor's rigid inertia in the airframe's coordinates: minus the generalised hub load of a
    // unit acceleration q''_i = 1 of each mode (the blades' states held), over Omega^2.
    rotor_mass_.resize(nq, nq);
    const HubMotion still = pb_.hub_motion_of(q_, dq_, ddq_);
    const Vector6d F0 = hub_loads_of(psi_, eta_, deta_, dd_, x_, c_, &still);
    for (Eigen::Index i = 0; i < nq; ++i) {
      Eigen::VectorXd ddq = ddq_;
      ddq(i) += 1.0;
      const HubMotion m = pb_.hub_motion_of(q_, dq_, ddq);
      rotor_mass_.col(i) = -af.hub.transpose() * (hub_loads_of(psi_, eta_, deta_, dd_, x_, c_, &m) - F0) / (W * W);
    }
    const Eigen::VectorXd C = 2.0 * af.zeta.cwiseProduct(af.omega), K = af.omega.cwiseAbs2();
    Eigen::MatrixXd S = W * W * (Eigen::MatrixXd::Identity(nq, nq) + rotor_mass_);
    S.diagonal() += 0.5 * h * W * C + 0.25 * h * h * K;
    air_lu_.compute(S);
  }
  air_on_ = true;
}

void RotorMarch::recentre_airframe(const Eigen::VectorXd& mean_q, const Eigen::VectorXd& mean_dq) {
  q_ -= mean_q;
  dq_ -= mean_dq;
}

void RotorMarch::start_from(const PeriodicSolution& s) {
  c_ = s.c;
  for (int k = 0; k < N_; ++k) {
    // Identical blades: blade k now is blade 0 a k-th of a revolution later.
    const InstantState st =
        pb_.dissimilar() ? pb_.instant_at(s, psi_, k) : pb_.instant_at(s, psi_ + 2.0 * std::numbers::pi * k / N_);
    eta_[static_cast<std::size_t>(k)] = st.eta;
    deta_[static_cast<std::size_t>(k)] = st.deta;
    if (k == 0 && nx_) x_ = st.x;
  }
  x_rate_.resize(0);
  x_rate_last_.resize(0);
  initial_accelerations();
}

InstantState RotorMarch::state_at(int blade, double psi, const Eigen::VectorXd& e, const Eigen::VectorXd& de,
                                  const Eigen::VectorXd& xs, const Controls& c, const HubMotion* motion) const {
  InstantState s;
  s.psi = psi + 2.0 * std::numbers::pi * blade / N_;
  s.eta = e;
  s.deta = de;
  s.x = xs;
  s.c = blade_controls(c, pb_.blade(blade));
  if (motion) s.motion = *motion;
  if (!marching_.empty()) s.coefficients = &marching_[static_cast<std::size_t>(blade)];
  return s;
}

InstantState RotorMarch::state(int blade) const {
  const auto k = static_cast<std::size_t>(blade);
  return state_at(blade, psi_, eta_[k], deta_[k], x_, c_, motion_);
}

void RotorMarch::initial_accelerations() {
  for (int k = 0; k < static_cast<int>(marching_.size()); ++k)
    marching_[static_cast<std::size_t>(k)].start(station_flows(pb_.blade(k), state(k)));
  tau_ = Eigen::VectorXd::Zero(nx_);
  dd_last_.clear();  // a new start: no history for the predictors
  for (int k = 0; k < N_; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const ModalModel& m = *pb_.blade(k).modal;
    const double W = m.omega;
    const InstantResult r = evaluate(pb_.blade(k), state(k), false);
    dd_[kk] = (r.Q - W * m.D * deta_[kk] - m.lambda.cwiseProduct(eta_[kk])) / (W * W);
    tau_ += r.F;
  }
  if (pb_.coupled()) hub_ = hub_loads_of(psi_, eta_, deta_, dd_, x_, c_, motion_);
}

void RotorMarch::step(const Controls& c1, const HubMotion* motion1) {
  if (pb_.coupled() && motion1) throw InputError("", "hub motion", "a coupled airframe moves the hub itself");
  const InflowModel& inflow = *b_.inflow;
  const double W = b_.modal->omega, h = h_;
  const RotorFlow flow = rotor_flow(b_.env, c1.shaft);
  const double psi1 = psi_ + h;
  // Predictors: the accelerations and the inflow rate extrapolated linearly from the last two steps
  // (the blades' Newton then starts an order of h closer, and a staggered step, max_sweeps = 1, sees
  // the inflow to O(h^3) instead of O(h^2)).
  std::vector<Eigen::VectorXd> a(dd_), e1(static_cast<std::size_t>(N_)), de1(static_cast<std::size_t>(N_));
  if (dd_last_.size() == dd_.size())
    for (std::size_t k = 0; k < a.size(); ++k) a[k] += dd_[k] - dd_last_[k];
  auto newmark = [&](std::size_t k) {
    e1[k] = eta_[k] + h * deta_[k] + 0.25 * h * h * (dd_[k] + a[k]);
    de1[k] = deta_[k] + 0.5 * h * (dd_[k] + a[k]);
  };
  Eigen::VectorXd x1 = x_, tau1 = tau_;
  if (nx_ && inflow.dynamic() && x_rate_.size() == nx_)
    x1 += x_rate_last_.size() == nx_ ? Eigen::VectorXd(h * (2.0 * x_rate_ - x_rate_last_)) : Eigen::VectorXd(h * x_rate_);
  // The coupled airframe: its acceleration predicted as the blades', the rest by Newmark.
  const bool air = pb_.coupled() && air_on_;
  Eigen::VectorXd aq = air ? ddq_ : Eigen::VectorXd(), q1, dq1;
  if (air && ddq_last_.size() == ddq_.size()) aq += ddq_ - ddq_last_;
  auto newmark_air = [&] {
    q1 = q_ + h * dq_ + 0.25 * h * h * (ddq_ + aq);
    dq1 = dq_ + 0.5 * h * (ddq_ + aq);
  };
  HubMotion air_motion;
  if (pb_.coupled()) {
    if (air) newmark_air();
    air_motion = air ? pb_.hub_motion_of(q1, dq1, aq) : pb_.hub_motion_of(q_, dq_, ddq_);
    motion1 = &air_motion;
  }
  Vector6d hub1 = Vector6d::Zero();
  for (int sweep = 0; sweep < o_.max_sweeps; ++sweep) {
    tau1.setZero();
    for (int k = 0; k < N_; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const BladeAero& bk = pb_.blade(k);
      const ModalModel& m = *bk.modal;
      const int n = m.size();
      const Eigen::VectorXd scale = mode_scales(bk);
      auto accel_residual = [&](const Eigen::VectorXd& acc, const Eigen::VectorXd& e, const Eigen::VectorXd& de,
                                const Eigen::VectorXd& Q) { return W * W * acc + W * m.D * de + m.lambda.cwiseProduct(e) - Q; };
      const bool refresh = sweep == 0 && (stale_[kk] || j_ % o_.jacobian_every == 0);
      Eigen::VectorXd F_last;  // the inflow forcing of the last evaluation
      bool settled = false;
      int it = 0;
      for (; it < kBladeNewton; ++it) {
        newmark(kk);
        const InstantResult r = evaluate(bk, state_at(k, psi1, e1[kk], de1[kk], x1, c1, motion1), refresh && it == 0);
        F_last = r.F;
        if (refresh && it == 0) {
          const Eigen::MatrixXd J = W * W * Eigen::MatrixXd::Identity(n, n) + 0.5 * h * (W * m.D - r.Q_deta) +
                                    0.25 * h * h * (Eigen::MatrixXd(m.lambda.asDiagonal()) - r.Q_eta);
          lu_[kk].compute(J);
        }
        const Eigen::VectorXd da = -lu_[kk].solve(accel_residual(a[kk], e1[kk], de1[kk], r.Q));
        a[kk] += da;
        const double d = (0.25 * h * h * da).cwiseProduct(scale).cwiseAbs().maxCoeff();
        if (d < kBladeStepTolerance) {
          settled = true;
          break;
        }
      }
      // A Jacobian that converges slowly is refreshed at the next step, whatever the schedule.
      stale_[kk] = !settled || it >= kSlowNewton;
      newmark(kk);
      // Settled: the last evaluation's state is the step's to within the tolerance, and so is its
      // forcing; otherwise evaluate again at the final state.
      if (nx_) tau1 += settled ? F_last : evaluate(bk, state_at(k, psi1, e1[kk], de1[kk], x1, c1, motion1), false).F;
    }
    bool done = true;
    if (inflow.dynamic()) {
      // Trapezoidal inflow step with the new forcing: M (x1 - x)/h = (f(x) + f(x1))/2, f = tau - g.
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(nx_);
      const Eigen::VectorXd f0 = -inflow.residual(x_, z, tau_, flow);
      const Eigen::VectorXd xn = solve_inflow(x1, 6, [&](const Eigen::VectorXd& xv) {
        return Eigen::VectorXd(inflow.mass() * (xv - x_) / h + 0.5 * (inflow.residual(xv, z, tau1, flow) - f0));
      });
      // The blades were solved with the inflow before this update: when it moved by less than the
      // tolerance, they are the step's to within it (another sweep would change them by as little).
      done = (xn - x1).cwiseAbs().maxCoeff() < kSweepTolerance;
      x1 = xn;
    }
    if (pb_.coupled()) {
      hub1 = hub_loads_of(psi1, e1, de1, a, x1, c1, motion1);
      if (air) {
        // The airframe's step: W^2 q'' + W C q' + K q = Phi' (F - F_mean), with the rotor's rigid
        // inertia M_r moved to the left (F = F_rest - W^2 M_r q'': F was computed with aq).
        const AirframeCoupling& af = pb_.airframe();
        const double W0 = b_.modal->omega;
        const Eigen::VectorXd C = 2.0 * af.zeta.cwiseProduct(af.omega), K = af.omega.cwiseAbs2();
        const Eigen::VectorXd rhs = af.hub.transpose() * (hub1 - hub_mean_) + W0 * W0 * (rotor_mass_ * aq) -
                                    W0 * C.cwiseProduct(dq_ + 0.5 * h * ddq_) -
                                    K.cwiseProduct(q_ + h * dq_ + 0.25 * h * h * ddq_);
        const Eigen::VectorXd an = air_lu_.solve(rhs);
        double d = 0.0;
        for (Eigen::Index i = 0; i < an.size(); ++i)
          d = std::max(d, 0.25 * h * h * std::abs(an(i) - aq(i)) *
                              (af.hub.col(i).head<3>().norm() / b_.env.radius + af.hub.col(i).tail<3>().norm()));
        aq = an;
        newmark_air();
        air_motion = pb_.hub_motion_of(q1, dq1, aq);
        done = done && d < kSweepTolerance;
        if (!done && sweep + 1 == o_.max_sweeps) hub1 = hub_loads_of(psi1, e1, de1, a, x1, c1, motion1);
      }
    }
    if (done) break;
  }
  for (int k = 0; k < N_; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    eta_[kk] = e1[kk];
    deta_[kk] = de1[kk];
    if (!marching_.empty()) marching_[kk].commit();
  }
  dd_last_ = std::move(dd_);
  dd_ = std::move(a);
  if (nx_) x_rate_last_ = std::move(x_rate_), x_rate_ = (x1 - x_) / h;
  x_ = x1;
  tau_ = tau1;
  c_ = c1;
  motion_ = motion1;
  if (pb_.coupled()) {
    hub_ = hub1;
    if (air) {
      q_ = q1, dq_ = dq1;
      ddq_last_ = std::move(ddq_);
      ddq_ = aq;
    }
    air_motion_ = air_motion;
    motion_ = &air_motion_;
  }
  psi_ = psi1;
  ++j_;
}

void RotorMarch::settle_algebraic_inflow(const Eigen::VectorXd& tau_mean) {
  const InflowModel& inflow = *b_.inflow;
  if (inflow.dynamic() || !nx_) return;
  const RotorFlow flow = rotor_flow(b_.env, c_.shaft);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(nx_);
  x_ = solve_inflow(x_, 20, [&](const Eigen::VectorXd& xv) { return inflow.residual(xv, z, tau_mean, flow); });
}

MarchResult march_to_periodic(const PeriodicProblem& pb, const Controls& c, double ct_guess, const TimeMarchOptions& o,
                              const UnsteadySections* sections, RotorMarch* march) {
  RotorMarch own(pb, c, ct_guess, o, sections);
  RotorMarch& rm = march ? *march : own;
  const BladeAero& b = pb.blade();
  const int nx = b.inflow->size(), steps = rm.steps();
  const int B = pb.dissimilar() ? pb.blades() : 1;  // blades whose harmonics the solution holds
  const PeriodicSolution start = pb.initial(c, ct_guess);
  const FourierBasis& basis = pb.basis();
  const FourierBasis& xb = pb.inflow_basis();
  std::vector<Eigen::VectorXd> scale;
  for (int k = 0; k < B; ++k) scale.push_back(mode_scales(pb.blade(k)));

  MarchResult out;
  std::vector<Eigen::MatrixXd> prevE;
  for (int k = 0; k < B; ++k) prevE.push_back(Eigen::MatrixXd::Zero(pb.blade(k).modal->size(), basis.size()));
  auto solution_of = [&](const std::vector<Eigen::MatrixXd>& E) {
    PeriodicSolution sol = start;
    sol.E = E[0];
    for (int k = 1; k < B; ++k) sol.E_rest[static_cast<std::size_t>(k - 1)] = E[static_cast<std::size_t>(k)];
    return sol;
  };
  // A coupled airframe: fixed for the first revolutions (the blades settle and give the mean hub load
  // it does not carry), then released; its harmonics join the convergence measure.
  const bool coupled = pb.coupled();
  const int nq = coupled ? static_cast<int>(pb.airframe().omega.size()) : 0;
  constexpr int kFixedRevolutions = 2;
  Eigen::VectorXd qscale(nq);
  for (int i = 0; i < nq; ++i)
    qscale(i) = pb.airframe().hub.col(i).head<3>().norm() / b.env.radius + pb.airframe().hub.col(i).tail<3>().norm();
  Eigen::MatrixXd prevA = Eigen::MatrixXd::Zero(nq, pb.airframe_basis().size()), A;
  for (int rev = 0; rev < o.max_revolutions; ++rev) {
    std::vector<Eigen::MatrixXd> samples;  // each blade's eta at psi_j of blade 0
    for (int k = 0; k < B; ++k) samples.emplace_back(pb.blade(k).modal->size(), steps);
    Eigen::MatrixXd xsamples(std::max(nx, 1), steps), qsamples(std::max(nq, 1), steps), dqsamples(std::max(nq, 1), steps);
    Eigen::VectorXd tau_mean = Eigen::VectorXd::Zero(nx);
    Vector6d hub_mean = Vector6d::Zero();
    for (int j = 0; j < steps; ++j) {
      for (int k = 0; k < B; ++k) samples[static_cast<std::size_t>(k)].col(j) = rm.eta(k);
      if (nx) xsamples.col(j) = rm.x();
      tau_mean += rm.tau() / steps;
      if (coupled) {
        qsamples.col(j) = rm.airframe();
        hub_mean += rm.hub_loads() / steps;
      }
      rm.step(c);
    }
    if (coupled) {
      if (rev + 1 >= kFixedRevolutions) rm.release_airframe(hub_mean);
      if (rev + 1 > kFixedRevolutions) {
        // The drift of the rigid-body modes: the revolution's mean position, and its mean rate (the
        // change of position over it).
        const Eigen::VectorXd mq = qsamples.rowwise().mean();
        const Eigen::VectorXd mdq = (rm.airframe() - qsamples.col(0)) / (2.0 * std::numbers::pi);
        rm.recentre_airframe(mq, mdq);
      }
      A = pb.airframe_basis().coefficients(qsamples);
      A.col(0).setZero();
    }
    std::vector<Eigen::MatrixXd> E;
    double change = 0.0;
    for (int k = 0; k < B; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      E.push_back(basis.coefficients(samples[kk]));
      for (int i = 0; i < E[kk].rows(); ++i)
        change = std::max(change, (E[kk].row(i) - prevE[kk].row(i)).cwiseAbs().maxCoeff() * scale[kk](i));
    }
    prevE = E;
    if (coupled) {
      for (int i = 0; i < nq; ++i) change = std::max(change, (A.row(i) - prevA.row(i)).cwiseAbs().maxCoeff() * qscale(i));
      prevA = A;
    }
    out.revolutions = rev + 1;
    out.change = change;
    // Algebraic inflow: g(x) = mean forcing of the revolution.
    rm.settle_algebraic_inflow(tau_mean);
    if (rev > 2 + (coupled ? kFixedRevolutions : 0) && change < o.tolerance) {
      out.solution = solution_of(E);
      if (coupled) out.solution.A = A;
      Eigen::MatrixXd X = Eigen::MatrixXd::Zero(nx, xb.size());
      if (nx) {
        if (b.inflow->dynamic())
          X = xb.coefficients(xsamples);
        else
          X.col(0) = rm.x();
      }
      out.solution.X = X;
      out.solution.c = c;
      out.solution.converged = true;
      out.solution.iterations = out.revolutions;
      out.solution.step = change;
      return out;
    }
  }
  out.solution = solution_of(prevE);
  if (coupled) out.solution.A = prevA;
  out.solution.converged = false;
  out.solution.iterations = out.revolutions;
  out.solution.step = out.change;
  return out;
}

}  // namespace cbm::dyn::detail
