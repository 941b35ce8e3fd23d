// Vortex wake in hover (cbm/aero/vortex_wake.hpp): exploratory first version.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "cbm/aero/vortex_wake.hpp"
#include "wake_hover_rotor.hpp"

namespace cbm::aero {
namespace {

constexpr double kPi = std::numbers::pi;

LiftingLine uniform_line(int n, double root, double g) {
  LiftingLine ll;
  ll.r = test::tip_clustered_stations(root, n);
  ll.root = root;
  ll.tip = 1.0;
  ll.gamma.assign(1, Eigen::MatrixXd::Constant(1, n, g));
  return ll;
}

TEST(WakeHover, ExploreUniformCirculation) {
  for (bool free : {false, true}) {
    for (int blades : {4, 6, 12}) {
      WakeSpec spec;
      spec.free = free;
      spec.turns = 4;
      WakeRotor rotor;
      rotor.blades = blades;
      rotor.radius_m = 8.0;
      rotor.tip_chord_m = 0.1 * kPi * 8.0 / blades;  // sigma = 0.1
      rotor.tip_speed_m_s = 220.0;
      const double ct = 0.006, root = 0.1;
      const double g = 2 * kPi * ct / (blades * (1 - root * root));
      VortexWake wake(spec, rotor);
      const LiftingLine ll = uniform_line(40, root, g);
      const WakeInflow& in = wake.update(ll, RotorFlow{});
      // Thrust-weighted mean inflow.
      double num = 0, den = 0;
      std::vector<double> e(41);
      e[0] = root, e[40] = 1.0;
      for (int i = 1; i < 40; ++i) e[i] = 0.5 * (ll.r[i - 1] + ll.r[i]);
      for (int i = 0; i < 40; ++i) {
        const double dct = ll.r[i] * (e[i + 1] - e[i]);
        num += in.lambda_i[0](0, i) * dct;
        den += dct;
      }
      const WakeGeometry geo = wake.geometry();
      std::printf("free %d N %2d: ct %.5f lambda_mean %.5f / sqrt(CT/2) %.5f = %.4f; contraction %.3f; it %d conv %d res %.2e\n",
                  free, blades, in.ct, num / den, std::sqrt(ct / 2), num / den / std::sqrt(ct / 2), geo.contraction,
                  in.residuals.iterations, in.residuals.converged, in.residuals.geometry);
      for (int i = 0; i < 40; i += 5) std::printf("   r %.3f lambda %.5f\n", ll.r[i], in.lambda_i[0](0, i));
    }
  }
}

}  // namespace
}  // namespace cbm::aero
