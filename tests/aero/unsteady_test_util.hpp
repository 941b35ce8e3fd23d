#pragma once
// Shared helpers of the unsteady-airfoil tests: a section pitching about its quarter chord, sampled
// over one period, and the first harmonic of a periodic output.
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <vector>

#include "cbm/aero/unsteady.hpp"

namespace cbm::aero::test {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
using complex = std::complex<double>;

/// alpha(t) = mean + amplitude sin(omega t) [rad] about the quarter chord, reduced frequency
/// k = omega c / (2 V), at speed V [m/s] and Mach M; n samples over one period.
struct Pitching {
  double mean = 0.0, amplitude = 0.0;  // [rad]
  double k = 0.1;                      // [-]
  double chord = 1.0;                  // [m]
  double speed = 100.0;                // [m/s]
  double mach = 0.3;                   // [-]
  int samples = 720;

  double omega() const { return 2.0 * k * speed / chord; }  // [rad/s]
  double period() const { return 2.0 * kPi / omega(); }     // [s]
  double time(int i) const { return period() * i / samples; }
  double alpha(int i) const { return mean + amplitude * std::sin(omega() * time(i)); }
  /// The section input at sample i: the three-quarter-chord angle alpha + q/2 (pitch about c/4).
  SectionInput input(int i) const {
    const double q = amplitude * omega() * std::cos(omega() * time(i)) * chord / speed;
    return {alpha(i) + 0.5 * q, q, speed, mach};
  }
  std::vector<SectionInput> inputs() const {
    std::vector<SectionInput> v;
    for (int i = 0; i < samples; ++i) v.push_back(input(i));
    return v;
  }
  /// First harmonic of y (sampled as the inputs) over that of alpha: the transfer function [1/rad].
  complex transfer(const std::vector<double>& y) const {
    complex a = 0.0, b = 0.0;
    for (int i = 0; i < samples; ++i) {
      const complex e = std::exp(complex(0.0, -omega() * time(i)));
      a += (alpha(i) - mean) * e;
      b += y[static_cast<std::size_t>(i)] * e;
    }
    return b / a;
  }
};

/// One output of each coefficient set.
inline std::vector<double> series(const std::vector<UnsteadyCoefficients>& c,
                                  const std::function<double(const UnsteadyCoefficients&)>& get) {
  std::vector<double> v;
  for (const UnsteadyCoefficients& x : c) v.push_back(get(x));
  return v;
}

inline double phase_deg(complex z) { return std::arg(z) / kDeg; }

}  // namespace cbm::aero::test
