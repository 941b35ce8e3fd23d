#include "polyline.hpp"
#include "cbm/core/constants.hpp"
#include "geom_tolerance.hpp"

#include <algorithm>
#include <numeric>

namespace cbm::section::detail {
namespace {
// Cross products of two segments of the section's size below this fraction of it are parallel: the
// rounding of coordinates (1e-16 relative) in a product of two differences [-].
constexpr double kCrossRounding = 1e-14;
}  // namespace

bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d,
                        double& t) {
  const Eigen::Vector2d r = b - a, q = d - c;
  const double scale = std::max({r.squaredNorm(), q.squaredNorm(), kTinyPositive});
  const double denom = r.x() * q.y() - r.y() * q.x();
  const Eigen::Vector2d ac = c - a;
  if (std::abs(denom) > kCrossRounding * scale) {
    const double ta = (ac.x() * q.y() - ac.y() * q.x()) / denom;
    const double tc = (ac.x() * r.y() - ac.y() * r.x()) / denom;
    // Touching at an end point counts (with a rounding margin): offset polylines often fold back
    // exactly onto a vertex.
    const double eps = GeomTolerance::kRelative;  // parameters on the segments, to the rounding of their ends
    if (ta >= -eps && ta <= 1.0 + eps && tc >= -eps && tc <= 1.0 + eps) {
      t = std::clamp(ta, 0.0, 1.0);
      return true;
    }
    return false;
  }
  // Parallel: intersect only when collinear and overlapping.
  if (std::abs(ac.x() * r.y() - ac.y() * r.x()) > kCrossRounding * scale) return false;
  const double rr = r.squaredNorm();
  if (rr == 0.0) return false;
  const double t0 = ac.dot(r) / rr, t1 = (d - a).dot(r) / rr;
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
  if (lo > hi) return false;
  t = lo;
  return true;
}

std::vector<std::pair<int, int>> self_intersections(const std::vector<Eigen::Vector2d>& poly, std::size_t max_pairs) {
  const int n = static_cast<int>(poly.size());
  std::vector<std::pair<int, int>> hits;
  if (n < 4) return hits;
  double lo = poly[0].x(), hi = poly[0].x(), ylo = poly[0].y(), yhi = poly[0].y();
  for (const auto& p : poly) {
    lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
    ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
  }
  // Edges shorter than this are rounding (a point listed twice up to the last digits, a closing
  // point repeating the first one): their end points are one vertex, and the edges on both sides
  // of them meet there without crossing.
  const double tiny = GeomTolerance::kRelative * std::max(hi - lo, yhi - ylo);
  std::vector<double> len(n);
  for (int i = 0; i < n; ++i) len[i] = (poly[(i + 1) % n] - poly[i]).norm();
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
    if (len[i] > 0.0) order.push_back(i);
  auto xmin = [&](int i) { return std::min(poly[i].x(), poly[(i + 1) % n].x()); };
  auto xmax = [&](int i) { return std::max(poly[i].x(), poly[(i + 1) % n].x()); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return xmin(a) < xmin(b) || (xmin(a) == xmin(b) && a < b); });
  // Edge e follows edge a through a chain of rounding-level edges (none at all: plain neighbours);
  // `joint` is the end point of a, `gap` the chain's length [m].
  auto follows = [&](int a, int e, Eigen::Vector2d& joint, double& gap) {
    gap = 0.0;
    for (int j = (a + 1) % n, k = 0; k < n; j = (j + 1) % n, ++k) {
      if (j == e) {
        joint = poly[(a + 1) % n];
        return true;
      }
      if (len[j] > tiny) return false;
      gap += len[j];
    }
    return false;
  };
  // Edges closer than rounding in x must still meet (touching is an intersection).
  const double slack = GeomTolerance::kRelative * (hi - lo);
  std::vector<int> active;
  for (int e : order) {
    const double x0 = xmin(e) - slack;
    active.erase(std::remove_if(active.begin(), active.end(), [&](int a) { return xmax(a) < x0; }), active.end());
    for (int a : active) {
      Eigen::Vector2d joint;
      double gap = 0.0;
      const bool plain = (a + 1) % n == e || (e + 1) % n == a;
      if (plain) continue;
      const bool chained = follows(a, e, joint, gap) || follows(e, a, joint, gap);
      double t;
      if (!segments_intersect(poly[a], poly[(a + 1) % n], poly[e], poly[(e + 1) % n], t)) continue;
      // Neighbours through a rounding-level chain touch at the chain; anywhere else they cross
      // (a fold back over the previous edge).
      if (chained && (poly[a] + t * (poly[(a + 1) % n] - poly[a]) - joint).norm() <= gap + 2.0 * tiny) continue;
      hits.emplace_back(std::min(a, e), std::max(a, e));
      if (hits.size() >= max_pairs) return hits;
    }
    active.push_back(e);
  }
  return hits;
}

}  // namespace cbm::section::detail
