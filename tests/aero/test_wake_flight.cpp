// The vortex wake in forward flight (cbm/aero/vortex_wake.hpp) against the linear inflow models at high
// advance ratio, where they agree on the mean (Glauert) and bracket the longitudinal gradient. References
// (as in test_inflow.cpp): Glauert's lambda_i = CT / (2 sqrt(mu^2 + lambda^2)); Drees' kx = (4/3)(1 -
// cos chi - 1.8 mu^2) / sin chi, ky = -2 mu (Johnson, Rotorcraft Aeromechanics, 2013, ch. 7); Pitt &
// Peters, Vertica 5, 1981: the steady states of libaero's InflowModel for the same loading (its lateral
// gradient from the loading's roll moment; Drees' ky assumes a trimmed rotor's loading and is not compared).
// The loading: bound circulation Gamma(r) ~ sin(pi (r - r0) / (1 - r0)), the same at every azimuth (no
// shed vorticity), four blades, CT 0.006, shaft level.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "cbm/aero/vortex_wake.hpp"
#include "wake_hover_rotor.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::aero {
namespace {

constexpr int kBlades = 4, kStations = 20, kAzimuths = 36;
constexpr double kRoot = 0.2, kCt = 0.006;

WakeRotor uh60a_rotor() {
  WakeRotor r;
  r.blades = kBlades;
  r.radius_m = 8.18;
  r.tip_chord_m = 0.527;
  r.tip_speed_m_s = 221.0;
  return r;
}

std::vector<double> edges_of(const std::vector<double>& r) {
  std::vector<double> e(r.size() + 1);
  e.front() = kRoot, e.back() = 1.0;
  for (std::size_t i = 1; i < r.size(); ++i) e[i] = 0.5 * (r[i - 1] + r[i]);
  return e;
}

/// The sine-shaped loading scaled to CT (Kutta-Joukowski with the blade's mean in-plane speed r).
LiftingLine sine_loading(int azimuths) {
  LiftingLine ll;
  ll.r = test::tip_clustered_stations(kRoot, kStations);
  ll.root = kRoot;
  ll.tip = 1.0;
  const std::vector<double> e = edges_of(ll.r);
  double shape = 0.0;
  for (int i = 0; i < kStations; ++i) shape += std::sin(kPi * (ll.r[i] - kRoot) / (1 - kRoot)) * ll.r[i] * (e[i + 1] - e[i]);
  const double g = kCt * kPi / (kBlades * shape);
  Eigen::MatrixXd G(azimuths, kStations);
  for (int j = 0; j < azimuths; ++j)
    for (int i = 0; i < kStations; ++i) G(j, i) = g * std::sin(kPi * (ll.r[i] - kRoot) / (1 - kRoot));
  ll.gamma = {G};
  return ll;
}

struct LinearFit {
  double l0, kx, ky;  // lambda = l0 (1 + kx r cos psi + ky r sin psi)
};

/// Least-squares fit of the wake's lambda_i over the disk (area weights).
LinearFit fit(const LiftingLine& ll, const WakeInflow& in) {
  const int nt = static_cast<int>(in.lambda_i[0].rows());
  const std::vector<double> e = edges_of(ll.r);
  Eigen::MatrixXd A(nt * kStations, 3);
  Eigen::VectorXd b(nt * kStations);
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i < kStations; ++i) {
      const double psi = 2 * kPi * j / nt, r = ll.r[i], w = std::sqrt(r * (e[i + 1] - e[i]));
      const int k = j * kStations + i;
      A.row(k) << w, w * r * std::cos(psi), w * r * std::sin(psi);
      b(k) = w * in.lambda_i[0](j, i);
    }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return {c(0), c(1) / c(0), c(2) / c(0)};
}

/// Pitt-Peters' steady states for the same loading (forcing averaged over the revolution).
LinearFit pitt_peters(const LiftingLine& ll, double mu) {
  InflowModel pp(InflowSpec{.kind = InflowKind::PittPeters}, kBlades);
  const std::vector<double> e = edges_of(ll.r);
  const int nt = static_cast<int>(ll.gamma[0].rows());
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(3);
  for (int j = 0; j < nt; ++j)
    for (int k = 0; k < kBlades; ++k)
      for (int i = 0; i < kStations; ++i) {
        const double psi = 2 * kPi * j / nt + 2 * kPi * k / kBlades, r = ll.r[i];
        pp.add_load(r, psi, (r + mu * std::sin(psi)) * ll.gamma[0](j, i) * (e[i + 1] - e[i]) / kPi / nt, tau);
      }
  const RotorFlow flow{mu, 0.0};
  Eigen::VectorXd x = pp.initial_state(tau(0), flow);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  for (int it = 0; it < 30; ++it) {  // Newton on g(x) = tau
    const Eigen::VectorXd r0 = pp.residual(x, zero, tau, flow);
    Eigen::Matrix3d J;
    for (int q = 0; q < 3; ++q) {
      Eigen::VectorXd xp = x;
      xp(q) += 1e-8;
      J.col(q) = (pp.residual(xp, zero, tau, flow) - r0) / 1e-8;
    }
    x -= J.lu().solve(r0);
  }
  return {x(0), x(2) / x(0), x(1) / x(0)};
}

// At mu 0.3 the wake is nearly flat and the linear models agree on the mean: the wake's mean within a few
// per cent of Glauert's; its longitudinal gradient inside the band the linear models span (Drees 1.07,
// Pitt-Peters 1.42 here), its lateral gradient near Pitt-Peters' for the loading's roll moment.
// The nearly flat wake passes close under the blades: the sampled inflow carries blade-vortex spikes of
// several times the mean at some azimuths, and the linear fit over 36 azimuths their noise (a few per cent
// on the mean, more on the gradients; 72 azimuths give 0.0098, kx 1.25, ky 1.21).
constexpr double kMean = 0.08;         // wake mean against Glauert [-]
constexpr double kBand = 0.10;         // kx outside [Drees, Pitt-Peters] by at most this fraction [-]
constexpr double kLateral = 0.20;      // ky against Pitt-Peters [-]
constexpr double kCtOfLoading = 0.01;  // the wake's CT (panel midpoints) against the loading's (stations) [-]

TEST(WakeFlight, HighAdvanceRatioInflowAgainstLinearModels) {
  const double mu = 0.3;
  const LiftingLine ll = sine_loading(kAzimuths);
  const LinearFit pp = pitt_peters(ll, mu);
  const double chi = std::atan2(mu, pp.l0);
  const double kx_drees = 4.0 / 3.0 * (1 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi);
  for (bool free : {false, true}) {
    WakeSpec spec;
    spec.free = free;
    spec.max_iterations = 30;
    VortexWake wake(spec, uh60a_rotor());
    const WakeInflow& in = wake.update(ll, RotorFlow{mu, 0.0});
    const LinearFit f = fit(ll, in);
    std::printf(
        "mu %.2f %s wake: CT %.5f, lambda_0 %.5f (Glauert / Pitt-Peters %.5f), kx %.3f (Drees %.3f, "
        "Pitt-Peters %.3f), ky %.3f (Pitt-Peters %.3f); relaxation %d iterations, residual %.1e R\n",
        mu, free ? "free " : "rigid", in.ct, f.l0, pp.l0, f.kx, kx_drees, pp.kx, f.ky, pp.ky, in.residuals.iterations,
        in.residuals.geometry);
    EXPECT_NEAR(in.ct / kCt, 1.0, kCtOfLoading);
    if (free) {
      EXPECT_TRUE(in.residuals.converged);
    }
    EXPECT_NEAR(f.l0 / pp.l0, 1.0, kMean);
    EXPECT_GT(f.kx, (1 - kBand) * kx_drees);
    EXPECT_LT(f.kx, (1 + kBand) * pp.kx);
    EXPECT_NEAR(f.ky / pp.ky, 1.0, kLateral);
  }
}

// The free wake at low advance ratio (mu 0.15, the shaft nearly level: lambda_free 0.005, as the UH-60A's
// C8513-like flight of docs/aeroelastic.md), where the front of the wake passes under the rear blades and
// its lateral edges roll up: it settles (the markers moved with overlapping cores, WakeSpec::
// convection_core_segments), and the inflow at the blades converges with the tolerance: a tighter one
// changes it by a small part of the mean.
constexpr int kLowMuIterations = 60;     // relaxation iterations allowed [-]
constexpr double kTighter = 0.3;         // the tighter tolerance over the default [-]
constexpr double kInflowSettled = 0.05;  // RMS inflow change over the mean inflow [-]

TEST(WakeFlight, FreeWakeSettlesAtLowAdvanceRatio) {
  const LiftingLine ll = sine_loading(kAzimuths);
  Eigen::MatrixXd lambda[2];
  for (int k = 0; k < 2; ++k) {
    WakeSpec spec;
    spec.max_iterations = kLowMuIterations;
    if (k == 1) spec.tolerance *= kTighter;
    VortexWake wake(spec, uh60a_rotor());
    const WakeInflow& in = wake.update(ll, RotorFlow{0.15, 0.005});
    std::printf("mu 0.15 free wake, tolerance %.1e R: %d iterations, residual %.1e R, converged %d, mean lambda_i %.5f\n",
                spec.tolerance, in.residuals.iterations, in.residuals.geometry, in.residuals.converged, in.lambda_i[0].mean());
    EXPECT_TRUE(in.residuals.converged);
    lambda[k] = in.lambda_i[0];
  }
  const double rms = std::sqrt((lambda[1] - lambda[0]).squaredNorm() / static_cast<double>(lambda[0].size()));
  std::printf("  inflow change with the tighter tolerance: RMS %.2e (%.1f %% of the mean)\n", rms, 100 * rms / lambda[0].mean());
  EXPECT_LT(rms, kInflowSettled * lambda[0].mean());
}

// Identical blades: blade k's inflow at azimuth j is blade 0's at j + k n / N; the same wake solved as
// four dissimilar lifting lines with blade 0's loading shifted gives each blade that inflow.
constexpr double kSameWake = 1e-10;  // the two computations differ only in summation order [Omega R]

TEST(WakeFlight, IdenticalBladesAreBladeZeroShifted) {
  const double mu = 0.2;
  LiftingLine one = sine_loading(kAzimuths);
  // A first-harmonic loading, so that the shift matters.
  for (int j = 0; j < kAzimuths; ++j) one.gamma[0].row(j) *= 1.0 + 0.3 * std::sin(2 * kPi * j / kAzimuths);
  LiftingLine all = one;
  all.gamma.clear();
  for (int k = 0; k < kBlades; ++k) {
    Eigen::MatrixXd G(kAzimuths, kStations);
    for (int j = 0; j < kAzimuths; ++j) G.row(j) = one.gamma[0].row((j + k * kAzimuths / kBlades) % kAzimuths);
    all.gamma.push_back(G);
  }
  WakeSpec spec;
  spec.free = false;
  VortexWake a(spec, uh60a_rotor()), b(spec, uh60a_rotor());
  const WakeInflow& ia = a.update(one, RotorFlow{mu, 0.01});
  const WakeInflow& ib = b.update(all, RotorFlow{mu, 0.01});
  double worst = 0.0;
  for (int k = 0; k < kBlades; ++k)
    for (int j = 0; j < kAzimuths; ++j)
      for (int i = 0; i < kStations; ++i) worst = std::max(worst, std::abs(ia.lambda(k, j, i) - ib.lambda(k, j, i)));
  std::printf("identical vs dissimilar lifting lines: largest lambda difference %.2e\n", worst);
  EXPECT_LT(worst, kSameWake);
}

// The influence map reproduces the update's inflow from its circulation (the update leaves out segments
// below 1e-12 of the peak circulation) and is the update's derivative: a perturbed circulation with the
// wake held.
constexpr double kInfluenceTolerance = 1e-9;  // [-]

TEST(WakeFlight, InfluenceMapIsTheInflowOfTheCirculation) {
  const double mu = 0.25;
  LiftingLine ll = sine_loading(12);
  for (int j = 0; j < 12; ++j) ll.gamma[0].row(j) *= 1.0 + 0.2 * std::cos(2 * kPi * j / 12);
  WakeSpec spec;
  spec.free = false;
  VortexWake wake(spec, uh60a_rotor());
  const WakeInflow& in = wake.update(ll, RotorFlow{mu, 0.02});
  const Eigen::MatrixXd C = wake.lambda_influence();
  Eigen::VectorXd g(12 * kStations), l(12 * kStations);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < kStations; ++i) g(j * kStations + i) = ll.gamma[0](j, i), l(j * kStations + i) = in.lambda_i[0](j, i);
  const double error = (C * g - l).cwiseAbs().maxCoeff() / l.cwiseAbs().maxCoeff();
  std::printf("influence map: max |C gamma - lambda| / max |lambda| = %.2e (%ld x %ld)\n", error, (long)C.rows(), (long)C.cols());
  EXPECT_LT(error, kInfluenceTolerance);
}

}  // namespace
}  // namespace cbm::aero
