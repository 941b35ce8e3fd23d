#pragma once
// A frozen induced-inflow field over the lifting line of blade 0: a value per station and azimuth that
// the evaluation adds to the inflow model's lambda_i (the vortex wake's field less the model's momentum
// part, wake_inflow.hpp). Frozen: the harmonic balance's Jacobian does not see it (the outer iteration
// updates it), so it is a plain table.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace cbm::dyn::detail {

struct InflowField {
  /// [azimuth j][station i] at blade 0's azimuths psi_j = 2 pi j / rows (one row: the same at every
  /// azimuth, the axisymmetric hover) [-]; empty: nothing added.
  std::vector<std::vector<double>> lambda;

  bool empty() const { return lambda.empty(); }

  /// The field at station i and azimuth psi [rad]: periodic four-point Lagrange interpolation in psi
  /// (the wake's own interpolation between its grid and the coupling's, cbm/aero/vortex_wake.hpp), the
  /// table's value on its azimuths.
  double at(double psi, std::size_t i) const {
    if (lambda.empty()) return 0.0;
    const int n = static_cast<int>(lambda.size());
    if (n == 1) return lambda[0][i];
    double u = psi / (2.0 * std::numbers::pi) * n;
    u -= n * std::floor(u / n);
    const int j = static_cast<int>(std::floor(u));
    const double t = u - j;
    if (t < 1e-12) return lambda[static_cast<std::size_t>(j % n)][i];
    auto v = [&](int k) { return lambda[static_cast<std::size_t>(((j + k) % n + n) % n)][i]; };
    if (n < 4) return (1.0 - t) * v(0) + t * v(1);
    // Lagrange on the nodes -1, 0, 1, 2.
    return v(-1) * (-t * (t - 1.0) * (t - 2.0) / 6.0) + v(0) * ((t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0) +
           v(1) * (-(t + 1.0) * t * (t - 2.0) / 2.0) + v(2) * ((t + 1.0) * t * (t - 1.0) / 6.0);
  }
};

}  // namespace cbm::dyn::detail
