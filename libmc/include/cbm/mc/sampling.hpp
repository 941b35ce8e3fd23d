#pragma once
// Deterministic sampling: our own generator and transforms, so that a design depends on the seed
// only (not on the standard library, thread count or rank count).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "cbm/mc/study.hpp"

namespace cbm::mc {

/// xoshiro256** (Blackman & Vigna, 2018), state seeded by SplitMix64 from one 64-bit seed.
class Rng {
 public:
  /// The generator whose four state words are the first four SplitMix64 outputs from `seed`.
  explicit Rng(std::uint64_t seed);
  /// The next 64-bit output, advancing the state.
  std::uint64_t next();
  /// Uniform in the open interval (0, 1): (k + 1/2) 2^-53 for a 53-bit k, never 0 or 1.
  double uniform();
  /// Uniform integer in [0, n) without modulo bias (rejection), n >= 1.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

/// Inverse of the standard normal CDF, Wichura's algorithm AS 241 (PPND16, Applied Statistics 37,
/// 1988), relative accuracy about 1e-16, for p in (0, 1). Throws std::domain_error outside.
double inverse_normal_cdf(double p);

/// Standard normal CDF, 0.5 erfc(-z / sqrt 2) (for tests and checks).
double normal_cdf(double z);

/// n x d points in (0, 1)^d. Lhs: per dimension a random permutation (Fisher-Yates) of the n strata
/// and a uniform position inside each stratum, u = (stratum + v) / n, so every stratum of every
/// dimension holds exactly one sample. Random: independent uniforms. The generator is consumed
/// dimension by dimension (Lhs: the permutation, then the n positions), so the design depends on
/// (sampling, n, d, seed) only.
Eigen::MatrixXd unit_design(Sampling sampling, int n, int d, std::uint64_t seed);

}  // namespace cbm::mc
