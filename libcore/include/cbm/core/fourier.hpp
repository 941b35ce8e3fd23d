#pragma once
// Truncated Fourier series in azimuth psi and their sampling on a uniform grid, for the harmonic-
// balance solution: f(psi) = f0 + sum_k (fkc cos k psi + fks sin k psi). Coefficient order
// [0, 1c, 1s, 2c, 2s, ...] over a list of harmonics (all of 0..H for the blade, or 0, N, 2N, ... for
// the inflow of an N-bladed rotor).
#include <vector>

#include <Eigen/Core>

namespace cbm {

class FourierBasis {
 public:
  /// harmonics: ascending, starting with 0; samples: number of grid points psi_j = 2 pi j / samples,
  /// more than twice the highest harmonic (so that the analysis inverts the synthesis exactly).
  FourierBasis(std::vector<int> harmonics, int samples);

  int size() const { return static_cast<int>(2 * harmonics_.size() - 1); }  // coefficients
  /// Number of grid points [-].
  int samples() const { return static_cast<int>(psi_.size()); }
  /// The harmonics of the series, ascending from 0.
  const std::vector<int>& harmonics() const { return harmonics_; }
  /// Azimuth of grid point j, 2 pi j / samples() [rad].
  double psi(int j) const { return psi_[static_cast<std::size_t>(j)]; }
  /// Harmonic number of coefficient i (0 for the mean).
  int harmonic_of(int i) const { return i == 0 ? 0 : harmonics_[static_cast<std::size_t>((i + 1) / 2)]; }

  /// Synthesis: S(j, i) = basis function i at psi_j; S1 and S2 its first and second derivatives in psi.
  const Eigen::MatrixXd& S() const { return S_; }
  /// dS/dpsi (samples x size()).
  const Eigen::MatrixXd& S1() const { return S1_; }
  /// d^2 S/dpsi^2 (samples x size()).
  const Eigen::MatrixXd& S2() const { return S2_; }
  /// Analysis: P (size x samples) with P S = I (the discrete Fourier coefficients).
  const Eigen::MatrixXd& P() const { return P_; }
  /// d/dpsi in coefficient space: coefficients of f' = D * coefficients of f (size x size).
  const Eigen::MatrixXd& D() const { return D_; }

  /// Value at any psi of the series with coefficients c (one row per coefficient, columns = signals).
  Eigen::RowVectorXd basis_at(double psi) const;
  /// Coefficients (signals x size()) of periodic signals sampled at M points psi_j = 2 pi j / M, one
  /// column a sample (M need not be samples(); more than twice the highest harmonic for the
  /// coefficients to be exact for a band-limited signal): the rectangle rule, mean weight 1/M, the
  /// others 2/M (the time-marched revolution of the aeroelastic solution).
  Eigen::MatrixXd coefficients(const Eigen::MatrixXd& samples) const;

 private:
  std::vector<int> harmonics_;
  std::vector<double> psi_;
  Eigen::MatrixXd S_, S1_, S2_, P_, D_;
};

/// Harmonics 0..nmax of one signal: f(psi) = cos[0] + sum_n (cos[n] cos n psi + sin[n] sin n psi),
/// sin[0] = 0.
struct Harmonics {
  std::vector<double> cos, sin;
};
/// Harmonics 0..nmax of samples v_k at psi_k = 2 pi k / K (K = v.size(), more than 2 nmax for exact
/// coefficients of a band-limited signal; above, the higher harmonics alias).
Harmonics harmonics_of(const std::vector<double>& v, int nmax);

/// Smallest number of samples, a multiple of `multiple`, that resolves harmonics up to h without
/// aliasing of quadratic nonlinearities (at least 3h + 1) [-].
int sample_count(int h, int multiple);

}  // namespace cbm
