#include "time_march.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "cbm/error.hpp"

namespace cbm::dyn::detail {

MarchResult march_to_periodic(const PeriodicProblem& pb, const Controls& c, double ct_guess, const TimeMarchOptions& o,
                              const UnsteadySections* sections) {
  const BladeAero& b = pb.blade();
  const ModalModel& m = *b.modal;
  const InflowModel& inflow = *b.inflow;
  const int N = pb.blades(), n = m.size(), nx = inflow.size();
  const int steps = std::max(4 * N, (o.steps_per_rev + N - 1) / N * N);
  const double h = 2.0 * std::numbers::pi / steps;
  const double W = m.omega;
  const RotorFlow flow = rotor_flow(b.env, c.shaft);

  // Scale of each mode for the convergence measure (as the harmonic balance).
  const PeriodicSolution start = pb.initial(c, ct_guess);
  Eigen::VectorXd x = nx ? Eigen::VectorXd(start.X.col(0)) : Eigen::VectorXd();
  std::vector<Eigen::VectorXd> eta(N, Eigen::VectorXd::Zero(n)), deta(N, Eigen::VectorXd::Zero(n)),
      dd(N, Eigen::VectorXd::Zero(n));
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu(N);

  // Every blade's unsteady sections march with it: each evaluation of a step starts again from the
  // states at the step's start; they move on when the step is done.
  std::vector<MarchSections> marching;
  if (sections)
    for (int k = 0; k < N; ++k) marching.emplace_back(*sections, h);
  auto state = [&](int blade, double psi0, const Eigen::VectorXd& e, const Eigen::VectorXd& de, const Eigen::VectorXd& xs) {
    InstantState s;
    s.psi = psi0 + 2.0 * std::numbers::pi * blade / N;
    s.eta = e;
    s.deta = de;
    s.x = xs;
    s.c = c;
    if (!marching.empty()) s.coefficients = &marching[static_cast<std::size_t>(blade)];
    return s;
  };
  for (int k = 0; k < static_cast<int>(marching.size()); ++k)
    marching[static_cast<std::size_t>(k)].start(station_flows(b, state(k, 0.0, eta[k], deta[k], x)));
  auto accel_residual = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& e, const Eigen::VectorXd& de,
                            const Eigen::VectorXd& Q) { return W * W * a + W * m.D * de + m.lambda.cwiseProduct(e) - Q; };

  // Initial accelerations.
  for (int k = 0; k < N; ++k) {
    const InstantResult r = evaluate(b, state(k, 0.0, eta[k], deta[k], x), false);
    dd[k] = (r.Q - W * m.D * deta[k] - m.lambda.cwiseProduct(eta[k])) / (W * W);
  }
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(nx);
  for (int k = 0; k < N; ++k) tau += evaluate(b, state(k, 0.0, eta[k], deta[k], x), false).F;

  MarchResult out;
  const FourierBasis& basis = pb.basis();
  const FourierBasis& xb = pb.inflow_basis();
  Eigen::MatrixXd prevE = Eigen::MatrixXd::Zero(n, basis.size());
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
  for (const BeamNode& nd : b.sys->nodes)
    for (int cc = 0; cc < 6; ++cc)
      if (nd.dof[cc] >= 0)
        for (int i = 0; i < n; ++i)
          scale(i) = std::max(scale(i), (cc < 3 ? 1.0 / b.env.radius : 1.0) * std::abs(m.Phi(nd.dof[cc], i)));

  for (int rev = 0; rev < o.max_revolutions; ++rev) {
    Eigen::MatrixXd samples(n, steps);        // blade 0 eta at psi_j
    Eigen::MatrixXd xsamples(std::max(nx, 1), steps);
    Eigen::VectorXd tau_mean = Eigen::VectorXd::Zero(nx);
    for (int j = 0; j < steps; ++j) {
      const double psi = 2.0 * std::numbers::pi * j / steps;
      samples.col(j) = eta[0];
      if (nx) xsamples.col(j) = x;
      tau_mean += tau / steps;
      const double psi1 = psi + h;
      // Predictors.
      std::vector<Eigen::VectorXd> a(N), e1(N), de1(N);
      for (int k = 0; k < N; ++k) {
        a[k] = dd[k];
        e1[k] = eta[k] + h * deta[k] + 0.25 * h * h * (dd[k] + a[k]);
        de1[k] = deta[k] + 0.5 * h * (dd[k] + a[k]);
      }
      Eigen::VectorXd x1 = x, tau1 = tau;
      for (int outer = 0; outer < 20; ++outer) {
        double change = 0.0;
        tau1.setZero();
        for (int k = 0; k < N; ++k) {
          const bool refresh = j % o.jacobian_every == 0 && outer == 0;
          for (int it = 0; it < 8; ++it) {
            e1[k] = eta[k] + h * deta[k] + 0.25 * h * h * (dd[k] + a[k]);
            de1[k] = deta[k] + 0.5 * h * (dd[k] + a[k]);
            const InstantResult r = evaluate(b, state(k, psi1, e1[k], de1[k], x1), refresh && it == 0);
            if (refresh && it == 0) {
              const Eigen::MatrixXd J = W * W * Eigen::MatrixXd::Identity(n, n) + 0.5 * h * (W * m.D - r.Q_deta) +
                                        0.25 * h * h * (Eigen::MatrixXd(m.lambda.asDiagonal()) - r.Q_eta);
              lu[k].compute(J);
            }
            const Eigen::VectorXd res = accel_residual(a[k], e1[k], de1[k], r.Q);
            const Eigen::VectorXd da = -lu[k].solve(res);
            a[k] += da;
            const double d = (0.25 * h * h * da).cwiseProduct(scale).cwiseAbs().maxCoeff();
            change = std::max(change, d);
            if (d < 1e-13) break;
          }
          e1[k] = eta[k] + h * deta[k] + 0.25 * h * h * (dd[k] + a[k]);
          de1[k] = deta[k] + 0.5 * h * (dd[k] + a[k]);
          if (nx) tau1 += evaluate(b, state(k, psi1, e1[k], de1[k], x1), false).F;
        }
        if (!inflow.dynamic()) break;
        // Trapezoidal inflow step with the new forcing: M (x1 - x)/h = (f(x) + f(x1))/2, f = tau - g.
        const Eigen::VectorXd z = Eigen::VectorXd::Zero(nx);
        const Eigen::VectorXd f0 = -inflow.residual(x, z, tau, flow);
        Eigen::VectorXd xn = x1;
        for (int it = 0; it < 6; ++it) {
          const Eigen::VectorXd f1 = -inflow.residual(xn, z, tau1, flow);
          const Eigen::VectorXd r = inflow.mass() * (xn - x) / h - 0.5 * (f0 + f1);
          Eigen::MatrixXd Jx(nx, nx);
          for (int cc = 0; cc < nx; ++cc) {
            Eigen::VectorXd xp = xn;
            const double hs = 1e-7 * std::max(1e-2, std::abs(xn(cc)));
            xp(cc) += hs;
            const Eigen::VectorXd f1p = -inflow.residual(xp, z, tau1, flow);
            Jx.col(cc) = (inflow.mass() * (xp - x) / h - 0.5 * (f0 + f1p) - r) / hs;
          }
          const Eigen::VectorXd dx = -Jx.partialPivLu().solve(r);
          xn += dx;
          if (dx.cwiseAbs().maxCoeff() < 1e-14) break;
        }
        const double dxn = (xn - x1).cwiseAbs().maxCoeff();
        x1 = xn;
        if (dxn < 1e-12 && change < 1e-12) break;
      }
      for (int k = 0; k < N; ++k) {
        eta[k] = e1[k];
        deta[k] = de1[k];
        dd[k] = a[k];
        if (!marching.empty()) marching[static_cast<std::size_t>(k)].commit();
      }
      x = x1;
      tau = tau1;
    }
    // Harmonics of blade 0 over this revolution.
    const Eigen::MatrixXd E = basis.coefficients(samples);
    double change = 0.0;
    for (int i = 0; i < n; ++i) change = std::max(change, (E.row(i) - prevE.row(i)).cwiseAbs().maxCoeff() * scale(i));
    prevE = E;
    out.revolutions = rev + 1;
    out.change = change;
    if (!inflow.dynamic() && nx) {
      // Algebraic inflow: g(x) = mean forcing of the revolution (Newton on the small system).
      for (int it = 0; it < 20; ++it) {
        const Eigen::VectorXd z = Eigen::VectorXd::Zero(nx);
        const Eigen::VectorXd r = inflow.residual(x, z, tau_mean, flow);
        Eigen::MatrixXd Jx(nx, nx);
        for (int cc = 0; cc < nx; ++cc) {
          Eigen::VectorXd xp = x;
          const double hs = 1e-7 * std::max(1e-2, std::abs(x(cc)));
          xp(cc) += hs;
          Jx.col(cc) = (inflow.residual(xp, z, tau_mean, flow) - r) / hs;
        }
        const Eigen::VectorXd dx = -Jx.partialPivLu().solve(r);
        x += dx;
        if (dx.cwiseAbs().maxCoeff() < 1e-14) break;
      }
      change = std::max(change, 0.0);
    }
    if (rev > 2 && change < o.tolerance) {
      out.solution = start;
      out.solution.E = E;
      Eigen::MatrixXd X = Eigen::MatrixXd::Zero(nx, xb.size());
      if (nx) {
        if (inflow.dynamic()) {
          X = xb.coefficients(xsamples);
        } else {
          X.col(0) = x;
        }
      }
      out.solution.X = X;
      out.solution.c = c;
      out.solution.converged = true;
      out.solution.iterations = out.revolutions;
      out.solution.step = change;
      return out;
    }
  }
  out.solution = start;
  out.solution.E = prevE;
  out.solution.converged = false;
  out.solution.iterations = out.revolutions;
  out.solution.step = out.change;
  return out;
}

}  // namespace cbm::dyn::detail
