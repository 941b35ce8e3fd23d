#include "trim_overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "cbm/cbm/geometry.hpp"
#include "cbm/core/constants.hpp"
#include "cbm/error.hpp"
#include "core_mesh.hpp"
#include "geom_tolerance.hpp"
#include "polyline.hpp"

namespace cbm::section::detail {
namespace {

using Eigen::Vector2d;

// Non-zero winding number of a counterclockwise polygon around q (q on an edge: either answer).
bool inside_polygon(const std::vector<int>& poly, const std::vector<Vector2d>& pos, const Vector2d& q) {
  int wind = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector2d& u = pos[poly[i]];
    const Vector2d& v = pos[poly[(i + 1) % poly.size()]];
    if (u.y() <= q.y() && v.y() > q.y() && orient(u, v, q) > 0) ++wind;
    if (u.y() > q.y() && v.y() <= q.y() && orient(u, v, q) < 0) --wind;
  }
  return wind != 0;
}

// The disc polygon (convex, counterclockwise) with a distance tolerance for "on the circle".
struct Disc {
  std::vector<Vector2d> p;
  double eps = 0.0;  // [m]
  Vector2d lo, hi;   // bounding box [m]

  // Signed distance of q to the line of edge i, positive inside.
  double side(std::size_t i, const Vector2d& q) const {
    const Vector2d& a = p[i];
    const Vector2d& b = p[(i + 1) % p.size()];
    return orient(a, b, q) / (b - a).norm();
  }
  bool strictly_inside(const Vector2d& q) const {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (side(i, q) <= eps) return false;
    return true;
  }
  bool inside_closed(const Vector2d& q) const {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (side(i, q) < -eps) return false;
    return true;
  }
};

// Crossing of segments [a, b] and [c, d] at a + t (b - a) = c + u (d - c), both in [0, 1] up to
// rounding; parallel segments do not cross here (a circle polygon is never collinear with an edge
// over a length, and touching end points are caught by the vertex tests).
// Relative rounding of the crossing parameters (the cross products of a few coordinates of the
// section's size): a sine of 1e-12 is parallel, and parameters within 1e-12 of [0, 1] are on it.
constexpr double kCrossingRounding = 1e-12;

bool crossing(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d, double& t, double& u) {
  const Vector2d r = b - a, q = d - c, ac = c - a;
  const double denom = r.x() * q.y() - r.y() * q.x();
  if (std::abs(denom) <= kCrossingRounding * r.norm() * q.norm()) return false;
  t = (ac.x() * q.y() - ac.y() * q.x()) / denom;
  u = (ac.x() * r.y() - ac.y() * r.x()) / denom;
  const double e = kCrossingRounding;
  return t >= -e && t <= 1.0 + e && u >= -e && u <= 1.0 + e;
}

double polygon_area(const std::vector<int>& poly, const std::vector<Vector2d>& pos) {
  std::vector<Vector2d> q;
  for (int v : poly) q.push_back(pos[v]);
  return signed_area(q);
}

double distance_to_segment(const Vector2d& q, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), kTinyPositive), 0.0, 1.0);
  return (a + t * ab - q).norm();
}

bool touches(const std::vector<int>& poly, const std::vector<Vector2d>& pos, const Disc& d) {
  Vector2d lo = pos[poly[0]], hi = lo;
  for (int v : poly) lo = lo.cwiseMin(pos[v]), hi = hi.cwiseMax(pos[v]);
  if ((lo.array() > d.hi.array() + d.eps).any() || (hi.array() < d.lo.array() - d.eps).any()) return false;
  for (int v : poly)
    if (d.inside_closed(pos[v])) return true;
  if (inside_polygon(poly, pos, d.p[0])) return true;
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (std::size_t j = 0; j < d.p.size(); ++j) {
      double t, u;
      if (crossing(pos[poly[i]], pos[poly[(i + 1) % poly.size()]], d.p[j], d.p[(j + 1) % d.p.size()], t, u)) return true;
    }
  return false;
}

// Crossings of a segment: (parameter along it, node) pairs.
using Cuts = std::vector<std::pair<double, int>>;

/// overlay_disc's phases over one disc and one polygon set: the patch of polygons it touches, the
/// roles of the patch's edges, the crossings with the circle, the constraints and points of the new
/// triangulation, the triangles with their attributes, and the patch replaced.
class DiscCut {
 public:
  DiscCut(const DiscOverlay& in, NodeStore& store, PolygonSet& polys, const std::string& source)
      : in_(in), store_(store), polys_(polys), pos_(store.pos), source_(source) {}

  void run() {
    make_disc();
    find_patch();
    classify_edges();
    place_disc_nodes();
    cut_edges();
    build_constraints();
    collect_points();
    PolygonSet added = triangulate_patch();
    replace_patch(std::move(added));
  }

 private:
  // Edges of the patch: shared by two patch polygons (inside the patch) or by one (its boundary:
  // conformity makes an edge that meets the disc belong to patch polygons on both sides, so a
  // boundary edge that meets the disc is a boundary of the section, kept whole). An inside edge
  // between polygons of one region with the same angles (core triangles, one ply's cells) is free:
  // the triangulation may drop it, which spares the slivers its crossings with the circle would make.
  enum class Role { Boundary, Interface, Free };
  using Edge = std::pair<int, int>;  // node indices, smaller first

  void make_disc() {
    d_.p = in_.circle;
    if (signed_area(d_.p) < 0.0) std::reverse(d_.p.begin(), d_.p.end());
    d_.lo = d_.hi = d_.p[0];
    for (const auto& q : d_.p) d_.lo = d_.lo.cwiseMin(q), d_.hi = d_.hi.cwiseMax(q);
    d_.eps = GeomTolerance::of_size((d_.hi - d_.lo).norm()).length;
    np_ = d_.p.size();
  }

  void find_patch() {
    for (std::size_t k = 0; k < polys_.nodes.size(); ++k)
      if (touches(polys_.nodes[k], pos_, d_)) patch_.push_back(static_cast<int>(k));
    if (patch_.empty()) throw InputError(source_, "section.trim_mass", "the disc lies outside the section");
    for (int k : patch_) patch_area_ += polygon_area(polys_.nodes[k], pos_);
  }

  void classify_edges() {
    std::map<Edge, int> first;  // edge -> first patch polygon seen with it
    for (int k : patch_) {
      const auto& poly = polys_.nodes[k];
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Edge e{std::min(poly[i], poly[(i + 1) % poly.size()]), std::max(poly[i], poly[(i + 1) % poly.size()])};
        const auto [it, fresh] = first.emplace(e, k);
        if (fresh) {
          role_[e] = Role::Boundary;
          continue;
        }
        const int o = it->second;
        const bool same =
            polys_.region[o] == polys_.region[k] && polys_.theta1[o] == polys_.theta1[k] && polys_.theta3[o] == polys_.theta3[k];
        role_[e] = same ? Role::Free : Role::Interface;
      }
    }
    for (const auto& [e, role] : role_)
      if (role != Role::Free) held_.insert(e.first), held_.insert(e.second);
  }

  bool inside_patch(const Vector2d& q) const {
    for (int k : patch_)
      if (inside_polygon(polys_.nodes[k], pos_, q)) return true;
    return false;
  }

  /// Disc vertices become nodes; one that falls on a patch node is that node.
  void place_disc_nodes() {
    disc_node_.assign(np_, -1);
    for (std::size_t j = 0; j < np_; ++j) {
      for (const auto& [e, role] : role_)
        for (int v : {e.first, e.second})
          if (disc_node_[j] < 0 && (pos_[v] - d_.p[j]).norm() <= d_.eps) disc_node_[j] = v;
      if (disc_node_[j] < 0) disc_node_[j] = store_.add(d_.p[j]);
    }
  }

  /// Crossings of the patch's kept edges with the disc's edges, as (parameter, node) on both; a
  /// crossing within the tolerance of an end is that end.
  void cut_edges() {
    disc_cuts_.assign(np_, {});
    for (const auto& [e, role] : role_) {
      if (role == Role::Free) continue;
      Cuts& cuts = edge_cuts_[e];
      const Vector2d a = pos_[e.first], b = pos_[e.second];
      for (std::size_t j = 0; j < np_; ++j) {
        const std::size_t j1 = (j + 1) % np_;
        double t, u;
        if (!crossing(a, b, d_.p[j], d_.p[j1], t, u)) continue;
        const double len_e = (b - a).norm(), len_d = (d_.p[j1] - d_.p[j]).norm();
        int node;
        if (u * len_d <= d_.eps)
          node = disc_node_[j];
        else if ((1.0 - u) * len_d <= d_.eps)
          node = disc_node_[j1];
        else if (t * len_e <= d_.eps)
          node = e.first;
        else if ((1.0 - t) * len_e <= d_.eps)
          node = e.second;
        else
          node = store_.add(a + t * (b - a));
        cuts.emplace_back(t, node);
        disc_cuts_[j].emplace_back(u, node);
      }
    }
  }

  /// The pieces of segment a-b between its cuts, those outside the disc (all with keep_inside_disc).
  void add_pieces(int a, int b, Cuts cuts, bool keep_inside_disc) {
    cuts.emplace_back(0.0, a);
    cuts.emplace_back(1.0, b);
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const int u = cuts[i].second, v = cuts[i + 1].second;
      if (u == v) continue;
      const Vector2d mid = 0.5 * (pos_[u] + pos_[v]);
      if (keep_inside_disc || !d_.strictly_inside(mid)) pieces_.push_back({u, v});
    }
  }

  /// Constraints: patch edges outside the disc (boundary edges whole) and the disc inside the patch.
  void build_constraints() {
    for (const auto& [e, role] : role_)
      if (role != Role::Free) add_pieces(e.first, e.second, edge_cuts_[e], role == Role::Boundary);
    for (std::size_t j = 0; j < np_; ++j) {
      const std::size_t before = pieces_.size();
      add_pieces(disc_node_[j], disc_node_[(j + 1) % np_], disc_cuts_[j], true);
      // Disc pieces outside the material (beyond the outer curve, in a hollow cavity) are dropped.
      pieces_.erase(
          std::remove_if(pieces_.begin() + static_cast<std::ptrdiff_t>(before), pieces_.end(),
                         [&](const std::array<int, 2>& sg) { return !inside_patch(0.5 * (pos_[sg[0]] + pos_[sg[1]])); }),
          pieces_.end());
    }
  }

  void use(int v) {
    if (seen_.insert(v).second) nodes_.push_back(v);
  }

  /// Points: the ends of the constraints, the patch nodes outside the disc, and a triangular lattice
  /// of spacing `size` inside the disc kept size/2 clear of every constraint (a bare circle polygon
  /// would triangulate into a fan of slivers).
  void collect_points() {
    const double h = in_.size;
    for (const auto& sg : pieces_) use(sg[0]), use(sg[1]);
    // A node only on free edges is dropped inside the disc and close to it (a third of an element):
    // kept, it would pin a sliver against the circle.
    auto near_circle = [&](const Vector2d& q) {
      for (std::size_t j = 0; j < np_; ++j)
        if (distance_to_segment(q, d_.p[j], d_.p[(j + 1) % np_]) < h / 3.0) return true;
      return false;
    };
    for (const auto& [e, role] : role_)
      for (int v : {e.first, e.second})
        if (!d_.strictly_inside(pos_[v]) && (held_.count(v) || !near_circle(pos_[v]))) use(v);
    if (h > 0.0) add_lattice(h);
  }

  void add_lattice(double h) {
    const Vector2d centre = 0.5 * (d_.lo + d_.hi);
    const double dy = h * std::sqrt(3.0) / 2.0;
    const long rows = static_cast<long>(0.5 * (d_.hi.y() - d_.lo.y()) / dy) + 1;
    const long cols = static_cast<long>(0.5 * (d_.hi.x() - d_.lo.x()) / h) + 1;
    for (long r = -rows; r <= rows; ++r)
      for (long c = -cols; c <= cols; ++c) {
        const Vector2d q = centre + Vector2d((c + 0.5 * (std::abs(r) % 2)) * h, r * dy);
        if (!d_.strictly_inside(q) || !inside_patch(q)) continue;
        bool clear = true;
        for (const auto& sg : pieces_) clear = clear && distance_to_segment(q, pos_[sg[0]], pos_[sg[1]]) >= 0.5 * h;
        if (clear) use(store_.add(q));
      }
  }

  /// Each triangle takes the attributes of the polygon around its centroid, or the trim mass inside
  /// the disc; triangles outside every patch polygon (convex-hull fill) are dropped. The triangles
  /// must cover the patch exactly: anything else would silently change areas.
  PolygonSet triangulate_patch() {
    std::vector<Vector2d> pts;
    std::map<int, int> local;
    for (int v : nodes_) local.emplace(v, static_cast<int>(pts.size())), pts.push_back(pos_[v]);
    std::vector<std::array<int, 2>> cons;
    for (const auto& sg : pieces_) cons.push_back({local[sg[0]], local[sg[1]]});
    const Triangulation tri = triangulate(pts, cons);
    for (const auto& q : tri.extra) nodes_.push_back(store_.add(q));

    PolygonSet added;
    double added_area = 0.0, trim_area = 0.0;
    for (const auto& t : tri.triangles) {
      std::vector<int> poly{nodes_[t[0]], nodes_[t[1]], nodes_[t[2]]};
      const double a = polygon_area(poly, pos_);
      // Rounding puts a crossing on a boundary edge a hair outside it; the hull then closes the
      // gap with a zero-area triangle (below kSliverArea times its longest edge squared). Those are
      // not material.
      double longest = 0.0;
      for (int i = 0; i < 3; ++i) longest = std::max(longest, (pos_[poly[(i + 1) % 3]] - pos_[poly[i]]).squaredNorm());
      if (!(a > kSliverArea * longest)) continue;
      const Vector2d g = (pos_[poly[0]] + pos_[poly[1]] + pos_[poly[2]]) / 3.0;
      int owner = -1;
      for (int k : patch_)
        if (owner < 0 && inside_polygon(polys_.nodes[k], pos_, g)) owner = k;
      if (owner < 0) continue;
      const bool trim = d_.strictly_inside(g);
      added.nodes.push_back(poly);
      added.region.push_back(trim ? in_.region : polys_.region[owner]);
      added.theta1.push_back(trim ? in_.theta1 : polys_.theta1[owner]);
      added.theta3.push_back(trim ? 0.0 : polys_.theta3[owner]);
      added_area += a;
      if (trim) trim_area += a;
    }
    if (!(trim_area > 0.0))
      throw InputError(source_, "section.trim_mass", "the disc overlaps no material (it lies in a hollow cavity)");
    if (std::abs(added_area - patch_area_) > GeomTolerance::kRelative * patch_area_)
      throw InputError(source_, "section.trim_mass",
                       "cutting the disc into the mesh failed (patch area " + std::to_string(patch_area_) + " m^2, triangles " +
                           std::to_string(added_area) + " m^2); move or resize the trim mass slightly");
    return added;
  }

  void replace_patch(PolygonSet added) {
    PolygonSet out;
    std::vector<bool> drop(polys_.nodes.size(), false);
    for (int k : patch_) drop[k] = true;
    auto append = [&](PolygonSet& from, std::size_t k) {
      out.nodes.push_back(std::move(from.nodes[k]));
      out.region.push_back(from.region[k]);
      out.theta1.push_back(from.theta1[k]);
      out.theta3.push_back(from.theta3[k]);
    };
    for (std::size_t k = 0; k < polys_.nodes.size(); ++k)
      if (!drop[k]) append(polys_, k);
    for (std::size_t k = 0; k < added.nodes.size(); ++k) append(added, k);
    polys_ = std::move(out);
  }

  // A triangle whose area is below this fraction of its longest edge squared is a rounding sliver
  // (its height 1e-10 of that edge; real elements are above 1e-3).
  static constexpr double kSliverArea = 1e-10;

  const DiscOverlay& in_;
  NodeStore& store_;
  PolygonSet& polys_;
  const std::vector<Vector2d>& pos_;
  const std::string& source_;
  Disc d_;
  std::size_t np_ = 0;
  std::vector<int> patch_;  // indices of the polygons the disc touches
  double patch_area_ = 0.0;
  std::map<Edge, Role> role_;
  std::set<int> held_;  // nodes at the end of a boundary or interface edge: never dropped
  std::vector<int> disc_node_;
  std::map<Edge, Cuts> edge_cuts_;
  std::vector<Cuts> disc_cuts_;
  std::vector<std::array<int, 2>> pieces_;
  std::vector<int> nodes_;
  std::set<int> seen_;
};

}  // namespace

void overlay_disc(const DiscOverlay& in, NodeStore& store, PolygonSet& polys, const std::string& source) {
  DiscCut(in, store, polys, source).run();
}

}  // namespace cbm::section::detail
