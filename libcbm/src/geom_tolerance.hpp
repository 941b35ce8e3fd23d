#pragma once
// Private: the one geometric tolerance of the section preprocessor (issue 16 part 2). Every "same
// point", "on this edge" and "no area" decision of layering, webs, trimming and mesh assembly uses
// it, so that a decision taken in one phase is not undone by a different literal in the next.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace cbm::section::detail {

/// Curve parameters s in [0, 1) (normalised arc length) closer than this are the same parameter:
/// the rounding of arc lengths inverted by Newton (1e-14) with margin, far below any element
/// (1/4096 of the curve at the finest sampling) [-].
inline constexpr double kParamRounding = 1e-12;
/// A sampled parameter within this of a corner's, or of a break's, is the corner (breaks come from
/// ply ends located by their own Newton, to about 1e-12; 1e-9 of the curve is 1e-5 mm on a 10 m
/// chord) [-].
inline constexpr double kParamMatch = 1e-9;

/// Lengths below kRelative times the section's size are rounding, not geometry. Why 1e-9: the
/// coordinates come from B-spline evaluation, Newton-inverted arc lengths and mitre offsets, whose
/// rounding is about 1e-13 of the size (a few hundred operations of 1e-16 each); the thinnest ply of
/// a real section is above 1e-5 of its size (a 0.1 mm ply on a 10 m chord). 1e-9 lies between, four
/// orders from each. It was the layering's and the webs' value before the tolerances were unified.
struct GeomTolerance {
  static constexpr double kRelative = 1e-9;

  double size = 0.0;    // the section's size: larger side of the outer curve's bounding box [m]
  double length = 0.0;  // kRelative * size [m]
  // Areas below this are no area: the area of a polygon of the section's size whose points lie
  // within `length` of a line is below length * size; for the small loops and cells this is
  // applied to, 1e-4 of it (the old layering value, 1e-13 size^2), so that a cell of a thin ply at a
  // graded station (1e-4 x 1e-3 of the size) is never taken for rounding. [m^2]
  double area = 0.0;

  static GeomTolerance of_size(double size) {
    GeomTolerance t;
    t.size = std::max(size, 1e-300);
    t.length = kRelative * t.size;
    t.area = 1e-4 * t.length * t.size;
    return t;
  }
  /// The tolerance of a section whose outer points are `pts` [m].
  static GeomTolerance of_points(const std::vector<Eigen::Vector2d>& pts) {
    if (pts.empty()) return of_size(1.0);
    Eigen::Vector2d lo = pts[0], hi = pts[0];
    for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return of_size((hi - lo).maxCoeff());
  }
};

}  // namespace cbm::section::detail
