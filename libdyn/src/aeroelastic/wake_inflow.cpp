// The outer iteration of the vortex-wake inflow (wake_inflow.hpp).
#include "wake_inflow.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "cbm/core/constants.hpp"
#include "cbm/core/threads.hpp"
#include "cbm/error.hpp"
#include "numerics.hpp"

namespace cbm::dyn::detail {

namespace {
constexpr double kMinDamping = 1.0 / 64;  // least fraction of the frozen-wake Newton step taken [-]

/// C x on the project's pool in fixed blocks of rows (the same sums whatever the number of threads): C is
/// the dense influence map, (azimuths x stations)^2, and its products are most of the frozen-wake Newton.
Eigen::VectorXd product(const Eigen::MatrixXd& C, const Eigen::VectorXd& x, int jobs) {
  constexpr Eigen::Index kRows = 128;
  Eigen::VectorXd y(C.rows());
  const auto blocks = static_cast<std::size_t>((C.rows() + kRows - 1) / kRows);
  parallel_for(blocks, jobs, [&](std::size_t b, int) {
    const Eigen::Index r0 = static_cast<Eigen::Index>(b) * kRows, m = std::min(kRows, C.rows() - r0);
    y.segment(r0, m).noalias() = C.middleRows(r0, m) * x;
  });
  return y;
}
}  // namespace

namespace {
/// The free wake relaxes at most relaxations_per_update times per outer iteration: its geometry settles
/// along with the circulation instead of being converged for every intermediate circulation (the
/// coupling's convergence still asks for an update whose relaxation met the wake's tolerance).
aero::WakeSpec per_update(aero::WakeSpec s, const WakeCouplingOptions& o) {
  if (o.relaxations_per_update > 0) s.max_iterations = std::min(s.max_iterations, o.relaxations_per_update);
  return s;
}
}  // namespace

WakeCoupling::WakeCoupling(const aero::WakeSpec& spec, const aero::WakeRotor& rotor, double root, std::string source,
                           WakeCouplingOptions options)
    : wake_(per_update(spec, options), rotor, std::move(source)),
      root_(root),
      jobs_(spec.jobs > 0 ? spec.jobs : default_jobs()),
      opt_(options) {}

Eigen::MatrixXd WakeCoupling::circulation(const PeriodicProblem& pb, const PeriodicSolution& s, int rows) {
  const BladeAero& b = pb.blade();
  const std::vector<AeroStation>& st = *b.stations;
  const double OR = b.env.omega * b.env.radius;
  Eigen::MatrixXd g(rows, static_cast<Eigen::Index>(st.size()));
  for (int j = 0; j < rows; ++j) {
    const std::vector<StationLoads> l = station_results(b, pb.instant(s, j));
    for (std::size_t i = 0; i < st.size(); ++i) {
      // Kutta-Joukowski on the section's lift: L' = rho U Gamma = q c cl, U = sqrt(2 q / rho).
      const double U = std::sqrt(2.0 * l[i].dynamic_pressure / b.env.density);
      g(j, static_cast<Eigen::Index>(i)) = 0.5 * U * st[i].chord * l[i].coef.cl * l[i].tip_loss / (OR * b.env.radius);
    }
  }
  return g;
}

double WakeCoupling::thrust_coefficient(const PeriodicProblem& pb, const PeriodicSolution& s, int rows) {
  const BladeAero& b = pb.blade();
  const std::vector<AeroStation>& st = *b.stations;
  double ct = 0.0;
  for (int j = 0; j < rows; ++j) {
    const std::vector<StationLoads> l = station_results(b, pb.instant(s, j));
    for (std::size_t i = 0; i < st.size(); ++i) ct += pb.blades() * l[i].force.z() * st[i].ds / b.thrust_scale;
  }
  return ct / rows;
}

PeriodicSolution WakeCoupling::couple(const PeriodicProblem& pb, PeriodicSolution s, WakePass pass) {
  const auto t0 = std::chrono::steady_clock::now();
  const BladeAero& b = pb.blade();
  const std::vector<AeroStation>& st = *b.stations;
  const auto ns = static_cast<Eigen::Index>(st.size());
  // The axisymmetric hover (blade harmonics 0 only) has one wake time slice: every blade a rotated copy.
  const bool axisymmetric = pb.basis().harmonics().back() == 0;
  const int nt = pb.basis().samples();
  const int rows = axisymmetric ? 1 : nt;
  const Eigen::Index n = rows * ns;
  aero::LiftingLine line;
  for (const AeroStation& a : st) line.r.push_back(a.r);
  line.root = std::min(root_, line.r.front() * (1.0 - kArcMargin));  // strictly inboard of the first station
  line.tip = 1.0;
  double span_weight = 0.0;
  for (const AeroStation& a : st) span_weight += a.r * a.ds;
  if (field_.lambda.size() != static_cast<std::size_t>(rows))
    field_.lambda.assign(static_cast<std::size_t>(rows), std::vector<double>(st.size(), 0.0));
  auto flat = [&](const Eigen::MatrixXd& m) {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(Eigen::MatrixXd(m.transpose()).data(), n));
  };
  auto set_field = [&](const Eigen::VectorXd& f) {
    for (int j = 0; j < rows; ++j)
      for (Eigen::Index i = 0; i < ns; ++i)
        field_.lambda[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = f(j * ns + i);
  };
  auto field_vector = [&] {
    Eigen::VectorXd f(n);
    for (int j = 0; j < rows; ++j)
      for (Eigen::Index i = 0; i < ns; ++i)
        f(j * ns + i) = field_.lambda[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
    return f;
  };

  WakeCouplingReport rep;
  if (pass == WakePass::Again) {  // the same condition once more (after a relinearisation): the history goes on
    rep.iterations = report_.iterations;
    rep.inflow_history = report_.inflow_history;
    rep.geometry_history = report_.geometry_history;
    rep.seconds = report_.seconds;
  }
  const int done = rep.iterations;
  const double seconds_before = rep.seconds;
  rep.geometry_converged = false;
  double damping = opt_.relaxation, last_proposed = INFINITY;
  for (int it = 0; it < opt_.max_iterations && s.converged; ++it) {
    const Eigen::MatrixXd g_now = circulation(pb, s, rows);
    line.gamma = {g_now};
    const RotorFlow flow = rotor_flow(b.env, s.c.shaft);
    const aero::WakeInflow& w = wake_.update(line, flow);
    const Eigen::VectorXd l_w = flat(w.lambda_i.at(0)), g0 = flat(g_now);
    // The inflow model's part at the stations, held through the frozen-wake solve.
    Eigen::VectorXd l_model(n);
    for (int j = 0; j < rows; ++j) {
      const InstantState in = pb.instant(s, j);
      for (Eigen::Index i = 0; i < ns; ++i)
        l_model(j * ns + i) = b.inflow->induced(in.x, st[static_cast<std::size_t>(i)].r, in.psi, flow);
    }
    // With the wake frozen (geometry and roll-up) the inflow is linear in the circulation, lambda = l_w +
    // C (g - g0) (lambda_influence). Circulation and inflow solved together by Newton with the blade's
    // motion held, as the wake tests' lifting line does: the plain substitution diverges, the trailed
    // vorticity next to each station answering its own change of circulation (a Cauchy kernel, whose
    // gain grows with the spanwise resolution). Jacobian I - D C with D = d Gamma / d lambda of each
    // station (a difference), its azimuth blocks (the trailed vorticity's coupling along the blade; with
    // the whole matrix the iteration does no better at mu 0.3 on 32 azimuths).
    if (it % std::max(1, opt_.influence_refresh) == 0 || influence_.rows() != n) wake_.lambda_influence(influence_);
    const Eigen::MatrixXd& C = influence_;
    const Eigen::VectorXd f_old = field_vector();  // what s was solved with
    Eigen::VectorXd g = g0;
    constexpr double kStep = 1e-7;  // difference step of d Gamma / d lambda [-]
    constexpr int kNewton = 30;
    // Where the frozen-wake solve stops: a Newton step below kNewtonTol of the peak circulation, or an
    // inflow error (the residual times the largest self-influence C_ii) below a tenth of the coupling's
    // tolerance or, while the outer iteration is still far off, below kInexact of its last proposed change
    // (an inexact Newton: stalled stations make the iteration converge linearly, and a frozen wake that
    // is about to be replaced need not be solved to round-off).
    constexpr double kNewtonTol = 1e-10;
    constexpr double kInexact = 0.05;
    const double self = std::max(kTinyPositive, C.diagonal().cwiseAbs().maxCoeff());
    const double inflow_goal = std::max(0.1 * opt_.tolerance, kInexact * std::min(last_proposed, 1.0));
    // The residual g - Gamma(lambda(g)) from Cg = C (g - g0) (carried along the iteration: C is dense,
    // n^2 per product), with Gamma(lambda(g)) in gf; and the stations' d Gamma / d lambda there, taken
    // only at the points the iteration keeps (not at the backtracking's trials).
    auto residual = [&](const Eigen::VectorXd& gg, const Eigen::VectorXd& Cg, Eigen::VectorXd& gf) {
      set_field(l_w + Cg - l_model);
      gf = flat(circulation(pb, s, rows));
      return Eigen::VectorXd(gg - gf);
    };
    auto slope = [&](const Eigen::VectorXd& Cg, const Eigen::VectorXd& gf) {
      set_field(((l_w + Cg - l_model).array() + kStep).matrix());
      return Eigen::VectorXd((flat(circulation(pb, s, rows)) - gf) / kStep);
    };
    Eigen::VectorXd Cg = Eigen::VectorXd::Zero(n), gf(n);
    Eigen::VectorXd r = residual(g, Cg, gf), d = slope(Cg, gf);
    for (int k = 0; k < kNewton; ++k) {
      Eigen::VectorXd step(n);
      for (int j = 0; j < rows; ++j) {
        // Past stall (d Gamma / d lambda > 0: the lift falls as the angle of attack grows) the station's
        // own trailed vorticity turns I - D C indefinite (1 - D C_ii < 0 with C_ii ~ 10-20: the post-stall
        // lifting line has no unique local solution); those stations enter the Jacobian with no slope, so
        // that the step is a substitution there and Newton elsewhere (the UH-60A's inboard retreating
        // side at mu 0.15: the iteration stalled at 4e-4 of the circulation, now to 1e-14).
        const Eigen::VectorXd dj = d.segment(j * ns, ns).cwiseMin(0.0);
        const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(ns, ns) - dj.asDiagonal() * C.block(j * ns, j * ns, ns, ns);
        step.segment(j * ns, ns) = J.partialPivLu().solve(-r.segment(j * ns, ns));
      }
      // Backtracking on the residual's 2-norm: the azimuth blocks leave out the coupling between azimuths
      // (the shed vorticity and the other blades), so a full step can overshoot where the wake passes
      // close to the blade. (On the largest entry a few stalled stations decide every step.)
      double a = 1.0;
      const Eigen::VectorXd Cs = product(C, step, jobs_);
      Eigen::VectorXd g1 = g + step, gf1(n), r1 = residual(g1, Cg + Cs, gf1);
      for (int h = 0; h < 8 && !(r1.norm() < r.norm()); ++h) {
        a *= 0.5;
        g1 = g + a * step;
        r1 = residual(g1, Cg + a * Cs, gf1);
      }
      if (!(r1.norm() < r.norm())) break;  // no way down: keep the best
      g = g1, r = r1, Cg += a * Cs;
      d = slope(Cg, gf1);
      if (a * step.cwiseAbs().maxCoeff() < kNewtonTol * g.cwiseAbs().maxCoeff() || r.cwiseAbs().maxCoeff() * self < inflow_goal)
        break;
    }
    // The frozen wake's solution lambda* (its own circulation g*), and part of the way to it from the
    // inflow the solution was solved with: a step in the inflow, so that circulation and inflow stay
    // consistent (a partial step in the circulation is not: the near wake's large influence turns it into
    // an overshoot of the inflow). The fraction starts at `relaxation` and halves whenever the proposed
    // change grows (the tip vortex's release point moves with the loading near the tip, and with it the
    // next update's blade-vortex passage: a two-cycle undamped); it grows back by `regrowth` (up to
    // `relaxation`) whenever the change shrinks, so that one bad update does not slow all later ones.
    const Eigen::VectorXd lam_star = l_w + Cg;
    const Eigen::VectorXd total_old = l_model + f_old;
    const double proposed = (lam_star - total_old).cwiseAbs().maxCoeff();
    if (proposed > last_proposed)
      damping = std::max(kMinDamping, 0.5 * damping);
    else if (proposed < last_proposed)
      damping = std::min(opt_.relaxation, opt_.regrowth * damping);
    last_proposed = proposed;
    const double gamma_change = (g - g0).cwiseAbs().maxCoeff() / std::max(kTinyPositive, g.cwiseAbs().maxCoeff());
    const Eigen::MatrixXd& lw = w.lambda_i.at(0);
    const double change =
        last_lambda_.rows() == rows && last_lambda_.cols() == ns ? (lw - last_lambda_).cwiseAbs().maxCoeff() : INFINITY;
    last_lambda_ = lw;
    // The step, and a quarter of it again while the periodic solution fails with it (a blade-vortex
    // passage that the new inflow moves onto the blade can leave Newton no way down).
    constexpr int kBackoffs = 4;
    Eigen::VectorXd lam;
    PeriodicSolution next;
    for (int back = 0;; ++back) {
      lam = total_old + damping * (lam_star - total_old);
      // The inflow model's state for the thrust of this inflow: the periodic solution will move the
      // model's part there, so the field is taken relative to it (relative to the old state the thrust's
      // change would be counted twice, once by the wake, once by momentum theory: a two-cycle that grows).
      set_field(lam - l_model);
      const Eigen::VectorXd x_new = b.inflow->initial_state(thrust_coefficient(pb, s, rows), flow);
      Eigen::VectorXd f_new(n);
      for (int j = 0; j < rows; ++j) {
        const double psi = pb.basis().psi(j);
        for (Eigen::Index i = 0; i < ns; ++i)
          f_new(j * ns + i) = lam(j * ns + i) - b.inflow->induced(x_new, st[static_cast<std::size_t>(i)].r, psi, flow);
      }
      set_field(f_new);
      next = pb.solve(s, true);
      if (next.converged || back == kBackoffs) break;
      damping = std::max(kMinDamping * kMinDamping, 0.25 * damping);
    }
    s = next;
    double mean = 0.0;
    for (int j = 0; j < rows; ++j)
      for (Eigen::Index i = 0; i < ns; ++i)
        mean += lam(j * ns + i) * st[static_cast<std::size_t>(i)].r * st[static_cast<std::size_t>(i)].ds;
    rep.mean_induced = mean / (span_weight * rows);
    rep.iterations = done + it + 1;
    rep.inflow_change = change;
    rep.inflow_step = proposed;
    rep.circulation_change = gamma_change;
    rep.geometry_residual = w.residuals.geometry;
    rep.geometry_converged = w.residuals.converged;
    rep.inflow_history.push_back(proposed);
    rep.geometry_history.push_back(w.residuals.geometry);
    rep.periodic_residual = s.residual;
    rep.trim_residual = s.trim_residual;
    // Converged: the solution's inflow is the frozen wake's answer to its own circulation (proposed), and
    // the wake's inflow has stopped moving between updates (change), both within the pass's tolerance.
    const double tol = pass == WakePass::First ? opt_.first_tolerance : opt_.tolerance;
    if (s.converged && proposed <= tol && change <= tol && w.residuals.converged) {
      rep.converged = true;
      break;
    }
  }
  rep.geometry = wake_.geometry();
  rep.r = line.r;
  for (Eigen::Index j = 0; j < last_lambda_.rows(); ++j) {
    rep.lambda.emplace_back();
    for (Eigen::Index i = 0; i < last_lambda_.cols(); ++i) rep.lambda.back().push_back(last_lambda_(j, i));
  }
  rep.seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report_ = std::move(rep);
  return s;
}

}  // namespace cbm::dyn::detail

namespace cbm::dyn::detail {

namespace {
constexpr double kAirViscosity = 1.789e-5;  // dynamic viscosity of air at ISA sea level [Pa s] (ISA 1975)
}  // namespace

int wake_grid_points(const aero::WakeSpec& spec, int blades, int harmonics) {
  int n = static_cast<int>(std::lround(360.0 / spec.azimuth_step_deg));
  if (n % blades != 0) return 0;
  while (n < 3 * harmonics + 1) n *= 2;
  return n;
}

std::shared_ptr<WakeCoupling> make_wake_coupling(const RotorModel& rotor, const RotorAero& aero, double omega) {
  if (aero.inflow.kind != InflowKind::VortexWake) return nullptr;
  const double R = rotor.blade.radius;
  aero::WakeRotor wr;
  wr.blades = rotor.blades;
  wr.radius_m = R;
  wr.tip_chord_m = aero.lifting_line.chord_m.at(1.0);
  wr.tip_speed_m_s = omega * R;
  wr.kinematic_viscosity_m2_s = kAirViscosity / aero.air.density;
  const double root = std::max(aero.lifting_line.root_cutout, rotor.blade.hub_radius / R);
  const SpanTable& tw = aero.lifting_line.twist_deg;
  wr.twist_deg = tw.empty() ? 0.0 : tw.at(1.0) - tw.at(root);
  return std::make_shared<WakeCoupling>(aero.wake, wr, root, rotor.name);
}

}  // namespace cbm::dyn::detail
