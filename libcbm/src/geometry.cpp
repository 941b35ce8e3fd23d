// The outer curve: airfoil B-spline (OpenCASCADE, via bspline.hpp), polygon, box or circle, with the
// normalised arc coordinate s.
#include "cbm/cbm/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "bspline.hpp"
#include "cbm/error.hpp"
#include "geom_tolerance.hpp"
#include "polyline.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::section {
namespace {

using detail::GeomTolerance;
using detail::kParamMatch;
using detail::kParamRounding;
// Points within 1e-7 of a piece's chord length squared (a sagitta of about 1e-7 of the chord; the
// rounding of coordinates written with 7 digits) make a straight piece, not a spline [-].
constexpr double kStraightPiece = 1e-7;
// A corner's parameter within this of 1 is the corner at 0 (the wrap of the closed curve, to the
// rounding of one division) [-].
constexpr double kWrapRounding = 1e-15;

using Eigen::Vector2d;

// Arc length of a spline by Gauss-Legendre integration of |C'(u)| over a fine uniform parameter grid;
// the table maps arc length back to the parameter.
struct SplinePiece {
  detail::BSpline2d curve;
  std::vector<double> u, len;  // parameter grid and cumulative arc length [m]

  SplinePiece(detail::BSpline2d c, int intervals) : curve(std::move(c)) {
    const double a = curve.first(), b = curve.last();
    u.resize(intervals + 1);
    len.assign(intervals + 1, 0.0);
    const double g = std::sqrt(3.0 / 5.0);
    for (int i = 0; i <= intervals; ++i) u[i] = a + (b - a) * i / intervals;
    for (int i = 0; i < intervals; ++i) {
      const double m = 0.5 * (u[i] + u[i + 1]), h = 0.5 * (u[i + 1] - u[i]);
      const double seg = h * (5.0 / 9.0 * curve.derivative(m - g * h).norm() + 8.0 / 9.0 * curve.derivative(m).norm() +
                              5.0 / 9.0 * curve.derivative(m + g * h).norm());
      len[i + 1] = len[i] + seg;
    }
  }
  double length() const { return len.back(); }
  // Arc length from the start [m] of the curve point nearest to p (p near the curve): the nearest
  // grid point, then a golden-section search on the distance within its two grid intervals.
  double arc_at(const Vector2d& p) const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < u.size(); ++i)
      if ((curve.value(u[i]) - p).squaredNorm() < (curve.value(u[best]) - p).squaredNorm()) best = i;
    double a = u[best == 0 ? 0 : best - 1], b = u[std::min(best + 1, u.size() - 1)];
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    auto f = [&](double x) { return (curve.value(x) - p).squaredNorm(); };
    double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
    for (int k = 0; k < 80; ++k) {
      if (fc < fd) {
        b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
      } else {
        a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
      }
    }
    const double uu = 0.5 * (a + b);
    const std::size_t i = std::min<std::size_t>(std::upper_bound(u.begin(), u.end(), uu) - u.begin(), u.size() - 1) - 1;
    const double m = 0.5 * (u[i] + uu), h = 0.5 * (uu - u[i]), q = std::sqrt(3.0 / 5.0);
    return len[i] + h * (5.0 / 9.0 * curve.derivative(m - q * h).norm() + 8.0 / 9.0 * curve.derivative(m).norm() +
                         5.0 / 9.0 * curve.derivative(m + q * h).norm());
  }
  double param_at(double l) const {
    l = std::clamp(l, 0.0, length());
    const auto it = std::upper_bound(len.begin(), len.end(), l);
    const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - len.begin(), 1) - 1, len.size() - 2);
    double uu = u[i] + (u[i + 1] - u[i]) * (l - len[i]) / std::max(len[i + 1] - len[i], kTinyPositive);
    // Newton on the arc length inside the interval (the integrand is smooth there).
    for (int k = 0; k < 2; ++k) {
      const double m = 0.5 * (u[i] + uu), h = 0.5 * (uu - u[i]);
      const double g = std::sqrt(3.0 / 5.0);
      const double part = h * (5.0 / 9.0 * curve.derivative(m - g * h).norm() + 8.0 / 9.0 * curve.derivative(m).norm() +
                               5.0 / 9.0 * curve.derivative(m + g * h).norm());
      const double speed = std::max(curve.derivative(uu).norm(), kTinyPositive);
      uu = std::clamp(uu - (len[i] + part - l) / speed, u[i], u[i + 1]);
    }
    return uu;
  }
};

struct Piece {
  enum class Kind { Line, Spline, Circle } kind = Kind::Line;
  Vector2d a = Vector2d::Zero(), b = Vector2d::Zero();  // Line end points
  std::optional<SplinePiece> spline;                    // Spline
  double radius = 0.0;                                  // Circle centred at the origin, starting at (-r, 0), clockwise
  double length = 0.0;
};

Vector2d rotate(const Vector2d& p, double deg) {
  const double c = std::cos(deg_to_rad(deg)), s = std::sin(deg_to_rad(deg));
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

}  // namespace

struct OuterCurve::Impl {
  std::vector<Piece> pieces;
  std::vector<double> start;  // arc length at the start of each piece [m]
  double total = 0.0;
  double origin = 0.0;  // arc length from the start of the first piece to the point s = 0 [m]
  std::vector<double> corner_s;
  std::vector<Vector2d> dense;  // fine polyline for projection, area and validation
  std::vector<double> dense_s;
  std::optional<double> area_m2;  // exact for polygons, boxes, circles; extrapolated for curves

  void add(Piece p) {
    start.push_back(total);
    total += p.length;
    pieces.push_back(std::move(p));
  }
  // Piece index and local arc length for s in [0, 1).
  std::pair<std::size_t, double> locate(double s) const {
    s = s - std::floor(s);
    double l = s * total + origin;
    if (l >= total) l -= total;
    std::size_t i = std::upper_bound(start.begin(), start.end(), l) - start.begin();
    i = i == 0 ? 0 : i - 1;
    return {i, l - start[i]};
  }
  Vector2d point(double s) const {
    const auto [i, l] = locate(s);
    const Piece& p = pieces[i];
    switch (p.kind) {
      case Piece::Kind::Line: return p.a + (p.b - p.a) * (l / p.length);
      case Piece::Kind::Spline: return p.spline->curve.value(p.spline->param_at(l));
      case Piece::Kind::Circle: {
        const double phi = l / p.radius;
        return {-p.radius * std::cos(phi), p.radius * std::sin(phi)};
      }
    }
    return {0, 0};
  }
  Vector2d tangent(double s) const {
    const auto [i, l] = locate(s);
    const Piece& p = pieces[i];
    switch (p.kind) {
      case Piece::Kind::Line: return (p.b - p.a).normalized();
      case Piece::Kind::Spline: return p.spline->curve.derivative(p.spline->param_at(l)).normalized();
      case Piece::Kind::Circle: {
        const double phi = l / p.radius;
        return {std::sin(phi), std::cos(phi)};
      }
    }
    return {1, 0};
  }
};

namespace {

// FORMATS.md section 1: where consecutive chords of a coordinate outline turn by more than this the
// point is a sharp corner. SONATA-CBM's corner detection for airfoil outlines uses the same angle
// (ptrbortolotti/SONATA, SONATA/classBlade.py: BSplineLst_from_dct(..., angular_deflection=30)).
constexpr double kCornerTurnDeg = 30.0;

// Pieces between the corners of a closed cycle of points `q` (q[0] is s = 0, no repeat at the end):
// straight where the points of a piece are collinear, else an interpolating B-spline; without any
// corner one periodic B-spline. The pieces start at a corner, so s = 0 may lie inside the first one.
void add_coordinate_pieces(OuterCurve::Impl& impl, const std::vector<Vector2d>& q, const std::string& source) {
  const int n = static_cast<int>(q.size());
  if (n < 3) throw InputError(source, "outer curve", "fewer than 3 distinct points");
  std::vector<int> corner;
  for (int i = 0; i < n; ++i) {
    const Vector2d u = q[i] - q[(i - 1 + n) % n], v = q[(i + 1) % n] - q[i];
    const double turn = std::abs(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
    if (turn > deg_to_rad(kCornerTurnDeg)) corner.push_back(i);
  }
  auto spline = [&](const std::vector<Vector2d>& pts, bool periodic) {
    Piece p;
    p.kind = Piece::Kind::Spline;
    p.spline.emplace(detail::BSpline2d(pts, source, periodic), static_cast<int>(pts.size()) * 16);
    p.length = p.spline->length();
    return p;
  };
  if (corner.empty()) {
    impl.add(spline(q, true));
    return;
  }
  // Pieces run from corner to corner; the first one starts at q[0] if that is a corner, else at the
  // last corner, running through the end of the list to the first corner (s = 0 inside it).
  const int m = static_cast<int>(corner.size());
  const int first = corner[0] == 0 ? 0 : m - 1;
  bool all_straight = true;
  for (int k = 0; k < m; ++k) {
    const int a = corner[(first + k) % m], b = corner[(first + k + 1) % m];
    std::vector<Vector2d> pts;
    for (int i = a;; i = (i + 1) % n) {
      pts.push_back(q[i]);
      if (i == b && pts.size() > 1) break;
    }
    const Vector2d chord = pts.back() - pts.front();
    bool straight = pts.size() == 2;
    if (!straight && chord.norm() > 0.0) {
      straight = true;
      for (const Vector2d& p : pts) {
        const Vector2d d = p - pts.front();
        straight = straight && std::abs(chord.x() * d.y() - chord.y() * d.x()) <= kStraightPiece * chord.squaredNorm();
      }
    }
    Piece p;
    if (straight) {
      p.a = pts.front(), p.b = pts.back(), p.length = chord.norm();
    } else {
      p = spline(pts, false);
    }
    all_straight = all_straight && straight;
    if (k == 0 && a != 0) impl.origin = p.kind == Piece::Kind::Line ? (q[0] - p.a).norm() : p.spline->arc_at(q[0]);
    impl.add(std::move(p));
  }
  for (double st : impl.start) {
    double c = (st - impl.origin) / impl.total;
    c -= std::floor(c);
    impl.corner_s.push_back(c >= 1.0 - kWrapRounding ? 0.0 : c);
  }
  std::sort(impl.corner_s.begin(), impl.corner_s.end());
  if (all_straight) {
    std::vector<Vector2d> poly;
    for (int c : corner) poly.push_back(q[c]);
    impl.area_m2 = std::abs(signed_area(poly));
  }
}

}  // namespace

OuterCurve::OuterCurve(const OuterSpec& spec, const std::string& source) {
  auto impl = std::make_shared<Impl>();
  auto add_polygon = [&](const std::vector<Vector2d>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      Piece p;
      p.a = pts[i];
      p.b = pts[(i + 1) % pts.size()];
      p.length = (p.b - p.a).norm();
      if (p.length <= 0.0) throw InputError(source, "outer polygon", "repeated point " + std::to_string(i));
      impl->add(std::move(p));
    }
  };
  switch (spec.kind) {
    case OuterKind::Polygon: {
      // A point listed twice in a row, or the first point repeated at the end to close the polygon,
      // is one vertex.
      std::vector<Vector2d> poly;
      for (const Vector2d& p : spec.polygon)
        if (poly.empty() || p != poly.back()) poly.push_back(p);
      while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
      if (poly.size() < 3) throw InputError(source, "outer.polygon", "needs at least 3 distinct points");
      add_polygon(poly);
      for (std::size_t i = 0; i < poly.size(); ++i) impl->corner_s.push_back(impl->start[i] / impl->total);
      impl->area_m2 = std::abs(signed_area(poly));
      break;
    }
    case OuterKind::Box: {
      if (!(spec.width > 0.0) || !(spec.height > 0.0)) throw InputError(source, "outer.box", "width and height must be positive");
      const double w = 0.5 * spec.width, h = 0.5 * spec.height;
      add_polygon({{-w, 0.0}, {-w, h}, {w, h}, {w, -h}, {-w, -h}});
      for (std::size_t i = 1; i < 5; ++i) impl->corner_s.push_back(impl->start[i] / impl->total);
      impl->area_m2 = spec.width * spec.height;
      break;
    }
    case OuterKind::Circle: {
      if (!(spec.radius > 0.0)) throw InputError(source, "outer.circle", "radius must be positive");
      Piece p;
      p.kind = Piece::Kind::Circle;
      p.radius = spec.radius;
      p.length = 2.0 * std::numbers::pi * spec.radius;
      impl->add(std::move(p));
      impl->area_m2 = std::numbers::pi * spec.radius * spec.radius;
      break;
    }
    case OuterKind::Airfoil: {
      if (!(spec.chord > 0.0)) throw InputError(source, "outer.chord", "must be positive");
      std::vector<Vector2d> pts;
      for (const auto& q : spec.airfoil.points)
        pts.push_back(rotate({(spec.pitch_axis - q.x()) * spec.chord, q.y() * spec.chord}, spec.twist_deg));
      // One closed cycle of points: a last point on the first one closes a sharp trailing edge; any
      // other gap (blunt or open trailing edge) is closed by the straight chord back to s = 0.
      if ((pts.front() - pts.back()).norm() <= GeomTolerance::kRelative * spec.chord) pts.pop_back();
      add_coordinate_pieces(*impl, pts, source);
      break;
    }
  }
  // Dense polyline: validation, projection, area estimate of curved shapes.
  const int nd = 4096;
  std::vector<double> ds;
  for (int i = 0; i < nd; ++i) ds.push_back(static_cast<double>(i) / nd);
  for (double c : impl->corner_s) ds.push_back(c);
  std::sort(ds.begin(), ds.end());
  ds.erase(std::unique(ds.begin(), ds.end(), [](double a, double b) { return b - a < kParamRounding; }), ds.end());
  for (double s : ds) {
    impl->dense.push_back(impl->point(s));
    impl->dense_s.push_back(s);
  }
  const double a = signed_area(impl->dense);
  if (a >= 0.0)
    throw InputError(source, "outer curve",
                     "runs counterclockwise in (x2, x3); give the points in increasing-s order (clockwise: "
                     "trailing edge, suction side, leading edge, pressure side)");
  if (!is_simple(impl->dense)) throw InputError(source, "outer curve", "crosses itself");
  if (!impl->area_m2) {
    // Curved shapes: the dense polygon's area is short by O(h^2); Richardson extrapolation against
    // every other point (corners kept in both) removes that term.
    std::vector<Vector2d> half;
    for (std::size_t i = 0; i < ds.size(); ++i) {
      const bool corner = std::any_of(impl->corner_s.begin(), impl->corner_s.end(),
                                      [&](double c) { return std::abs(c - ds[i]) < kParamRounding; });
      if (i % 2 == 0 || corner) half.push_back(impl->dense[i]);
    }
    impl->area_m2 = -a + (-a + signed_area(half)) / 3.0;
  }
  impl_ = impl;
}

double OuterCurve::length() const { return impl_->total; }
Vector2d OuterCurve::point(double s) const { return impl_->point(s); }
Vector2d OuterCurve::tangent(double s) const { return impl_->tangent(s); }
const std::vector<double>& OuterCurve::corners() const { return impl_->corner_s; }
double OuterCurve::area() const { return *impl_->area_m2; }

double OuterCurve::project(const Vector2d& p) const {
  const auto& d = impl_->dense;
  double best = 1e300, best_s = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Vector2d& a = d[i];
    const Vector2d& b = d[(i + 1) % d.size()];
    const double s1 = i + 1 < d.size() ? impl_->dense_s[i + 1] : 1.0;
    const Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), kTinyPositive), 0.0, 1.0);
    const double dist = (a + t * ab - p).squaredNorm();
    if (dist < best) best = dist, best_s = impl_->dense_s[i] + t * (s1 - impl_->dense_s[i]);
  }
  return best_s >= 1.0 ? best_s - 1.0 : best_s;
}

SampledCurve OuterCurve::sample(int edges, const std::vector<double>& breaks) const {
  std::vector<double> b{0.0};
  for (double c : impl_->corner_s) b.push_back(c);
  for (double x : breaks) b.push_back(x - std::floor(x));
  std::sort(b.begin(), b.end());
  std::vector<double> u;
  for (double x : b)
    if (u.empty() || x - u.back() > kParamMatch) u.push_back(x);
  if (u.size() > 1 && 1.0 - u.back() <= kParamMatch) u.pop_back();
  SampledCurve out;
  out.length = impl_->total;
  for (std::size_t j = 0; j < u.size(); ++j) {
    const double a = u[j], z = j + 1 < u.size() ? u[j + 1] : 1.0;
    const int n = std::max(1, static_cast<int>(std::lround(edges * (z - a))));
    for (int k = 0; k < n; ++k) {
      const double s = a + (z - a) * k / n;
      out.s.push_back(s);
      out.points.push_back(point(s));
      bool corner = false;
      if (k == 0)
        for (double c : impl_->corner_s) corner = corner || std::abs(c - s) < kParamMatch;
      out.corner.push_back(corner);
    }
  }
  return out;
}

double signed_area(const std::vector<Vector2d>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector2d& p = poly[i];
    const Vector2d& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool is_simple(const std::vector<Vector2d>& poly) { return detail::self_intersections(poly, 1).empty(); }

}  // namespace cbm::section
