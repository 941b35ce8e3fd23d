#pragma once
// Rotation R(psi) = exp(hat psi) and the tangent T(psi) of the exponential map (spatial angular
// velocity omega = T(psi) dpsi/dt) by value, for the hot loops of the aerodynamic evaluation (the jet
// version in rotation_jet.hpp carries derivatives the Newton tangent of the steady state needs).
//   R = I + a hat + b hat^2,  T = I + b hat + c hat^2,
//   a = sin(phi)/phi, b = (1 - cos phi)/phi^2, c = (phi - sin phi)/phi^3, phi = |psi|.
#include <cmath>

#include <Eigen/Geometry>

#include "cbm/core/types.hpp"

namespace cbm {

/// The skew-symmetric cross-product matrix of v ("hat" above): skew(v) w = v x w.
inline Matrix3d skew(const Vector3d& v) {
  Matrix3d h;
  h << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return h;
}

struct RotationAndTangent {
  Matrix3d R;
  Matrix3d T;
};

/// R(psi) and T(psi) of the rotation vector psi [rad] by the formulas above (their series in |psi|^2 when
/// |psi|^2 < 1e-6, where the closed forms lose precision).
inline RotationAndTangent rotation_and_tangent(const Vector3d& psi) {
  const double s = psi.squaredNorm();
  double a, b, c;
  if (s < 1e-6) {
    // Series to s^2: the next terms are below 1e-16 for s < 1e-6.
    a = 1.0 - s / 6.0 + s * s / 120.0;
    b = 0.5 - s / 24.0 + s * s / 720.0;
    c = 1.0 / 6.0 - s / 120.0 + s * s / 5040.0;
  } else {
    const double phi = std::sqrt(s);
    a = std::sin(phi) / phi;
    b = (1.0 - std::cos(phi)) / s;
    c = (phi - std::sin(phi)) / (s * phi);
  }
  const Matrix3d h = skew(psi);
  const Matrix3d h2 = h * h;
  return {Matrix3d::Identity() + a * h + b * h2, Matrix3d::Identity() + b * h + c * h2};
}

}  // namespace cbm
