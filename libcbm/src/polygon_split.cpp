#include "polygon_split.hpp"

#include <cmath>
#include <numbers>

#include "polyline.hpp"
#include "cbm/core/constants.hpp"
#include "geom_tolerance.hpp"

namespace cbm::section::detail {
namespace {
// Split points within this fraction of the polygon's size of a vertex are the vertex (rounding of
// the line-edge intersections, 1e-13; the geometric tolerance of the layering is 1e-9) [-].
constexpr double kSplitRounding = 1e-10;
}  // namespace

double min_angle(const std::vector<Eigen::Vector2d>& p) {
  const std::size_t n = p.size();
  double best = 10.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = p[(i + n - 1) % n] - p[i], b = p[(i + 1) % n] - p[i];
    // Counterclockwise polygon: the interior angle at i runs from b to a.
    double interior = std::atan2(b.x() * a.y() - b.y() * a.x(), b.dot(a));
    if (interior < 0.0) interior += 2.0 * std::numbers::pi;
    best = std::min(best, interior);
  }
  return best;
}

namespace {

// The triangulation of a simple counterclockwise polygon that maximises its smallest angle, by
// dynamic programming over diagonals (O(n^3); cells have a handful of nodes, at corners a dozen or
// two). Empty when no valid triangulation is found within tolerance.
std::vector<std::vector<int>> best_triangulation(const std::vector<int>& poly, const std::vector<Eigen::Vector2d>& pos,
                                                 double eps) {
  const int n = static_cast<int>(poly.size());
  auto P = [&](int i) -> const Eigen::Vector2d& { return pos[poly[i]]; };
  // Valid diagonal: inside the interior cone at both ends, touching no other vertex or edge.
  auto in_cone = [&](int a, int b) {
    const Eigen::Vector2d &prev = P((a + n - 1) % n), &at = P(a), &next = P((a + 1) % n), &to = P(b);
    if (orient(prev, at, next) > eps) return orient(at, to, prev) > eps && orient(to, at, next) > eps;
    return !(orient(at, to, next) >= -eps && orient(to, at, prev) >= -eps);
  };
  std::vector<std::vector<char>> diag(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      bool ok = in_cone(i, j) && in_cone(j, i);
      const Eigen::Vector2d d = P(j) - P(i);
      const double len2 = std::max(d.squaredNorm(), kTinyPositive);
      for (int e = 0; e < n && ok; ++e) {
        const int f = (e + 1) % n;
        if (e != i && e != j) {
          // No vertex on or near the diagonal (collinear hanging nodes).
          const double t = (P(e) - P(i)).dot(d) / len2;
          if (t > 0.0 && t < 1.0 && std::abs(orient(P(i), P(j), P(e))) <= eps) ok = false;
        }
        if (e == i || e == j || f == i || f == j) continue;
        double t;
        if (segments_intersect(P(i), P(j), P(e), P(f), t)) ok = false;
      }
      diag[i][j] = diag[j][i] = ok;
    }
  auto edge_ok = [&](int i, int j) { return j == i + 1 || (i == 0 && j == n - 1) || diag[i][j]; };
  std::vector<std::vector<double>> best(n, std::vector<double>(n, -1.0));
  std::vector<std::vector<int>> pick(n, std::vector<int>(n, -1));
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if (!edge_ok(i, j)) continue;
      for (int k = i + 1; k < j; ++k) {
        if (!edge_ok(i, k) || !edge_ok(k, j)) continue;
        if (orient(P(i), P(k), P(j)) <= eps) continue;
        if ((k > i + 1 && best[i][k] < 0.0) || (j > k + 1 && best[k][j] < 0.0)) continue;  // no valid sub-triangulation
        double q = min_angle({P(i), P(k), P(j)});
        if (k > i + 1) q = std::min(q, best[i][k]);
        if (j > k + 1) q = std::min(q, best[k][j]);
        if (q > best[i][j]) best[i][j] = q, pick[i][j] = k;
      }
    }
  if (pick[0][n - 1] < 0) return {};
  std::vector<std::vector<int>> out;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    const int k = pick[i][j];
    out.push_back({poly[i], poly[k], poly[j]});
    if (k > i + 1) todo.emplace_back(i, k);
    if (j > k + 1) todo.emplace_back(k, j);
  }
  return out;
}

}  // namespace

std::vector<std::vector<int>> split_polygon(const std::vector<int>& poly, const std::vector<Eigen::Vector2d>& pos) {
  const std::size_t n = poly.size();
  if (n == 3) return {poly};
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, (pos[poly[i]] - pos[poly[(i + 1) % n]]).squaredNorm());
  const double eps = kSplitRounding * scale;
  if (n == 4) {
    bool convex = true;
    for (std::size_t i = 0; i < 4; ++i) convex &= orient(pos[poly[i]], pos[poly[(i + 1) % 4]], pos[poly[(i + 2) % 4]]) > eps;
    if (convex) return {poly};
  }
  if (n <= 40) {
    auto tri = best_triangulation(poly, pos, eps);
    if (!tri.empty()) return tri;
  }
  // Fallback (very long cells, or rounding defeats the diagonal tests): greedy ear clipping.
  std::vector<int> rest = poly;
  std::vector<std::vector<int>> out;
  while (rest.size() > 3) {
    const std::size_t m = rest.size();
    int best = -1;
    double best_q = -1.0;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector2d& a = pos[rest[(i + m - 1) % m]];
      const Eigen::Vector2d& b = pos[rest[i]];
      const Eigen::Vector2d& c = pos[rest[(i + 1) % m]];
      if (orient(a, b, c) <= eps) continue;
      bool inside = false;
      for (std::size_t j = 0; j < m && !inside; ++j) {
        if (j == i || j == (i + 1) % m || j == (i + m - 1) % m) continue;
        const Eigen::Vector2d& p = pos[rest[j]];
        inside = orient(a, b, p) >= -eps && orient(b, c, p) >= -eps && orient(c, a, p) >= -eps;
      }
      if (inside) continue;
      const double q = min_angle({a, b, c});
      if (q > best_q) best_q = q, best = static_cast<int>(i);
    }
    if (best < 0) return {};  // no valid ear: the caller reports the bad cell
    const std::size_t i = static_cast<std::size_t>(best);
    out.push_back({rest[(i + m - 1) % m], rest[i], rest[(i + 1) % m]});
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (orient(pos[rest[0]], pos[rest[1]], pos[rest[2]]) <= eps) return {};
  out.push_back(rest);
  return out;
}

}  // namespace cbm::section::detail
