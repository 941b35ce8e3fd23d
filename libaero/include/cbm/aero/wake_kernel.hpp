#pragma once
// The Biot-Savart kernel of the vortex wake (cbm/aero/vortex_wake.hpp): the velocity a straight vortex
// segment induces at a point, desingularised by the Vatistas n = 2 core, and the growth of a vortex core
// with wake age.
//
// Offers: segment_velocity(a, b, gamma, rc, p), vatistas_velocity(gamma, rc, h),
//         core_radius(CoreGrowth, age), VortexSegments (segments in one array per coordinate) and
//         add_induced(segments, begin, end, points, velocity) (the summed velocity at many points).
//
// Kernel (Biot-Savart for a straight segment from a to b of circulation gamma, positive along a -> b, in
// its usual closed form, e.g. Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed., 2001, ch. 10): with
// r1 = p - a, r2 = p - b, r0 = b - a,
//     v = gamma / (4 pi) (r1 x r2) / |r1 x r2|^2  r0 . (r1 / |r1| - r2 / |r2|).
// The core multiplies it by the Vatistas (1991) n = 2 factor h^2 / sqrt(rc^4 + h^4) of the distance
// h = |r1 x r2| / |r0| from the segment's line, so that an infinite line gives the Vatistas profile
// v(h) = gamma h / (2 pi sqrt(rc^4 + h^4)), whose peak is at h = rc. Together, with r1 x r2 = r0 x r1:
//     v = gamma / (4 pi) (r0 x r1) r0 . (r1 / |r1| - r2 / |r2|) / sqrt(rc^4 |r0|^4 + |r0 x r1|^4),
// finite everywhere for rc > 0 (zero on the segment's line, at its ends and for a = b).
//
// Core growth (Squire 1965 eddy viscosity, in the form of Bhagwat & Leishman, "Generalized viscous vortex
// model for application to free-vortex wake and aeroacoustic calculations", AHS Forum 58, 2002, and
// Leishman, Principles of Helicopter Aerodynamics, 2nd ed., 2006, sec. 10.7):
//     rc(zeta) = sqrt(rc0^2 + 4 alpha_L delta nu zeta / Omega),  delta = 1 + a1 Gamma_v / nu,
// alpha_L = 1.25643 (Lamb-Oseen), zeta the wake age [rad], a1 the eddy-viscosity coefficient.
//
// Units: any consistent set; the wake uses lengths on R, velocities on Omega R and circulation on
// Omega R^2 (all non-dimensional).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "cbm/core/types.hpp"

namespace cbm::aero {

/// Velocity induced at p by the straight segment a -> b of circulation gamma with a Vatistas core of
/// radius rc > 0 (see the header).
Vector3d segment_velocity(const Vector3d& a, const Vector3d& b, double gamma, double rc, const Vector3d& p);

/// Swirl velocity at distance h from an infinite straight vortex of circulation gamma with a Vatistas
/// n = 2 core of radius rc: gamma h / (2 pi sqrt(rc^4 + h^4)).
double vatistas_velocity(double gamma, double rc, double h);

/// Lamb-Oseen constant alpha_L of the core-growth law (Bhagwat & Leishman 2002) [-].
inline constexpr double kLambOseenAlpha = 1.25643;

/// What the core growth of a tip vortex needs, non-dimensional.
struct CoreGrowth {
  double initial = 0.0;         // rc0 / R, the core radius at the blade [-]
  double viscosity = 0.0;       // nu / (Omega R^2), the inverse of the tip Reynolds number on R [-]
  double strength = 0.0;        // Gamma_v / (Omega R^2), the vortex strength of delta [-]
  double coefficient = 2.0e-4;  // a1 of delta = 1 + a1 Gamma_v / nu (Bhagwat & Leishman 2002) [-]
};

/// Core radius over R at wake age zeta [rad]: sqrt(rc0^2 + 4 alpha_L delta nu zeta / Omega).
double core_radius(const CoreGrowth& g, double zeta);

/// Straight vortex segments, one array per coordinate so that the summation over segments runs as a
/// vector loop. strength holds gamma / (4 pi), core4 holds rc^4.
struct VortexSegments {
  std::vector<double> ax, ay, az, bx, by, bz, strength, core4;

  /// Number of segments.
  std::size_t size() const { return ax.size(); }
  /// Removes every segment (the arrays keep their capacity).
  void clear();
  /// Reserves room for n segments in every array.
  void reserve(std::size_t n);
  /// Appends the segment a -> b of circulation gamma and core radius rc (> 0).
  void add(const Vector3d& a, const Vector3d& b, double gamma, double rc);
};

/// Adds to velocity.col(i) the velocity induced at points.col(i) by segments [begin, end). Single
/// threaded; the sum over segments runs in a fixed order, so the result does not depend on how callers
/// split the points between threads. velocity must have as many columns as points.
void add_induced(const VortexSegments& segments, std::size_t begin, std::size_t end, const Eigen::Matrix3Xd& points,
                 Eigen::Matrix3Xd& velocity);

/// The same for one point; returns the velocity. min_core > 0 raises every segment's core to at least
/// that radius (a lifting line seeing the wake, cbm/aero/vortex_wake.hpp).
Vector3d induced_at(const VortexSegments& segments, std::size_t begin, std::size_t end, const Vector3d& p, double min_core = 0.0);

/// The velocity of each segment [begin, end) at p, one value per segment into vx, vy, vz (end - begin
/// each): the terms of induced_at before they are summed (for influence coefficients).
void segment_contributions(const VortexSegments& segments, std::size_t begin, std::size_t end, const Vector3d& p, double* vx,
                           double* vy, double* vz, double min_core = 0.0);

}  // namespace cbm::aero
