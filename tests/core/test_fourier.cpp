// The Fourier helpers of libcore against signals whose coefficients are known exactly.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cbm/core/fourier.hpp"

namespace cbm {
namespace {

// f = 1.5 + 2 cos psi - 0.5 sin psi - 3 sin 2 psi + 0.25 cos 4 psi
double signal(double p) { return 1.5 + 2 * std::cos(p) - 0.5 * std::sin(p) - 3 * std::sin(2 * p) + 0.25 * std::cos(4 * p); }

TEST(Fourier, HarmonicsOfSamplesAreExactForABandLimitedSignal) {
  const int K = 12;  // > 2 * 4
  std::vector<double> v;
  for (int k = 0; k < K; ++k) v.push_back(signal(2 * std::numbers::pi * k / K));
  const Harmonics h = harmonics_of(v, 5);
  const std::vector<double> c = {1.5, 2, 0, 0, 0.25, 0}, s = {0, -0.5, -3, 0, 0, 0};
  ASSERT_EQ(h.cos.size(), 6u);
  for (int n = 0; n <= 5; ++n) {
    EXPECT_NEAR(h.cos[n], c[n], 1e-14) << n;
    EXPECT_NEAR(h.sin[n], s[n], 1e-14) << n;
  }
}

TEST(Fourier, CoefficientsInvertTheSynthesisOnAnyFineEnoughGrid) {
  const FourierBasis b({0, 1, 2, 4}, 13);
  for (int M : {9, 16, 40}) {
    Eigen::MatrixXd samples(2, M);
    for (int j = 0; j < M; ++j) {
      const double p = 2 * std::numbers::pi * j / M;
      samples(0, j) = signal(p);
      samples(1, j) = -signal(p + 0.3);  // a second signal: rows are independent
    }
    const Eigen::MatrixXd c = b.coefficients(samples);
    ASSERT_EQ(c.rows(), 2);
    ASSERT_EQ(c.cols(), b.size());
    const std::vector<double> want = {1.5, 2, -0.5, 0, -3, 0.25, 0};  // [0, 1c, 1s, 2c, 2s, 4c, 4s]
    for (int i = 0; i < b.size(); ++i) EXPECT_NEAR(c(0, i), want[i], 1e-13) << M << " " << i;
    // the series of the second row reproduces its samples
    for (int j = 0; j < M; ++j) EXPECT_NEAR(c.row(1).dot(b.basis_at(2 * std::numbers::pi * j / M)), samples(1, j), 1e-13);
  }
  // On the basis's own grid the coefficients are P applied to the samples.
  Eigen::MatrixXd own(1, b.samples());
  for (int j = 0; j < b.samples(); ++j) own(0, j) = signal(b.psi(j));
  EXPECT_LT((b.coefficients(own) - own * b.P().transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace cbm
