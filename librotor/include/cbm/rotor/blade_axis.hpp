#pragma once
// A blade axis given as points with a blade position each (a SONATA reference axis at its grid
// positions), joined by straight segments: the point at position p is linear in p between them.
// Blade frame of FORMATS.md section 6 (x radial from the rotation axis, y toward the leading edge,
// z up) [m].
#include <optional>
#include <vector>

#include "cbm/core/types.hpp"

namespace cbm::rotor {

struct PositionedAxis {
  std::vector<double> position;  // strictly increasing [-]
  std::vector<Vector3d> points;  // one per position [m]

  /// True when the axis has no points (not given).
  bool empty() const { return points.empty(); }
  /// The axis point at position p (held at the end points outside their range) [m].
  Vector3d at(double p) const;
  /// Arc length along the axis from position a to position b >= a [m].
  double arc_length(double a, double b) const;
  /// The position where the axis is at radial coordinate x, for an axis whose x increases strictly
  /// from point to point; empty outside the axis.
  std::optional<double> position_at_x(double x) const;
  /// The polyline from position a to position b > a: the points at a and b and the vertices between.
  std::vector<Vector3d> part(double a, double b) const;
  /// True when every point lies on the radial line (y = z = 0) to within tol [m].
  bool radial(double tol) const;
};

}  // namespace cbm::rotor

namespace cbm {
using namespace cbm::rotor;  // the rotor layer's names are reachable as cbm::X too
}  // namespace cbm
