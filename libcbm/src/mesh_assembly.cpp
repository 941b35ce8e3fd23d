#include "mesh_assembly.hpp"

#include <algorithm>
#include <cmath>

#include "cbm/cbm/geometry.hpp"
#include "cbm/error.hpp"
#include "polygon_split.hpp"

namespace cbm::section::detail {
namespace {
// A mitre ray longer than a unit normal by this is a real mitre (its square is 1 + tan^2 of the half
// corner: 1e-6 is a corner of 0.1 deg), not a rounded unit vector [-].
constexpr double kMitreStretch = 1e-6;
// An element whose smallest Jacobian is below this fraction of its size squared is inverted or
// degenerate (rounding of a well-shaped element's Jacobian is 1e-15 of it) [-].
constexpr double kInvertedJacobian = 1e-12;

using Eigen::Vector2d;

// Representative of each node after merging coincident nodes: nodes at the same depth of one ray
// (different layer stacks reach the same depth at a ply drop) and nodes closer than `tol` anywhere
// (trimmed corners put crossing points onto existing nodes up to rounding).
std::vector<int> merge_nodes(NodeStore& store, double tol) {
  std::vector<int> rep(store.pos.size());
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (rep[x] != x) x = rep[x] = rep[rep[x]];
    return x;
  };
  auto unite = [&](int a, int b) {
    a = find(a), b = find(b);
    if (a != b) rep[std::max(a, b)] = std::min(a, b);
  };
  for (Ray& r : store.rays) {
    std::sort(r.nodes.begin(), r.nodes.end());
    for (std::size_t i = 1; i < r.nodes.size(); ++i)
      if (r.nodes[i].first - r.nodes[i - 1].first <= tol) unite(r.nodes[i - 1].second, r.nodes[i].second);
  }
  std::vector<int> order(store.pos.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return store.pos[a].x() < store.pos[b].x() || (store.pos[a].x() == store.pos[b].x() && a < b); });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && store.pos[order[j]].x() - store.pos[order[i]].x() <= tol; ++j)
      if ((store.pos[order[j]] - store.pos[order[i]]).norm() <= tol) unite(order[i], order[j]);
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = find(static_cast<int>(i));
  return rep;
}

// Needle edges: where a station's offset lands a fraction of a micrometre from a corner's mitre
// point (station spacing = layer depth by coincidence), the cells there get an edge a thousand
// times shorter than their next shortest edge (below 1 %); their triangles would be needles. Such an edge is
// collapsed onto the node on a corner (mitre) ray, else the older node. Thin but regular cells
// (t x h strips: two short edges of similar length) are never touched.
void collapse_needles(const NodeStore& store, const std::vector<Cell>& cells, std::vector<int>& rep) {
  auto find = [&](int x) {
    while (rep[x] != x) x = rep[x];
    return x;
  };
  auto on_corner_ray = [&](int v) {
    for (int r : store.rays_of[v])
      if (store.rays[r].dir.squaredNorm() > 1.0 + kMitreStretch) return true;
    return false;
  };
  for (const Cell& cell : cells) {
    std::vector<int> nodes;
    for (int v : cell.nodes)
      if (nodes.empty() || find(v) != nodes.back()) nodes.push_back(find(v));
    while (nodes.size() > 1 && nodes.back() == nodes.front()) nodes.pop_back();
    const std::size_t n = nodes.size();
    if (n < 3) continue;
    std::vector<double> len(n);
    for (std::size_t i = 0; i < n; ++i) len[i] = (store.pos[nodes[(i + 1) % n]] - store.pos[nodes[i]]).norm();
    std::vector<double> sorted = len;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n; ++i) {
      if (!(len[i] < 3e-2 * sorted[1]) || len[i] != sorted[0]) continue;
      int a = find(nodes[i]), b = find(nodes[(i + 1) % n]);
      if (a == b) continue;
      const bool ca = on_corner_ray(a), cb = on_corner_ray(b);
      if (cb && !ca)
        std::swap(a, b);
      else if (ca == cb && b < a)
        std::swap(a, b);
      rep[b] = a;
      break;
    }
  }
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = find(static_cast<int>(i));
}

// Curved geometry of quadratic elements in the segment-0 laminate (OuterStations): between the
// rays of stations i and i + 1 the laminate is the image of x(sigma, d) = C(sigma) + d n(sigma), so
// the mid-side node of any edge from ray i to ray i + 1 (along a ply, or across a ply-drop step) is
// the image of its parametric midpoint: the straight midpoint plus the bulge at the mean depth.
// Edges and nodes anywhere else stay as they are.
class CurvedEdges {
 public:
  CurvedEdges(const NodeStore& store, const std::vector<int>& rep, const OuterStations* outer) : outer_(outer) {
    if (!outer_) return;
    const int n = static_cast<int>(outer_->bulge.size());
    // Nodes a trim-mass overlay added after `rep` was made lie on no ray and stay where they are.
    rays_.resize(rep.size());
    for (std::size_t v = 0; v < rep.size(); ++v)
      for (int r : store.rays_of[v])
        if (r < n)
          for (const auto& [d, w] : store.rays[r].nodes)
            if (w == static_cast<int>(v)) rays_[rep[v]].emplace_back(r, d);
    for (int i = 0; i < n; ++i) {
      const double chord = (store.rays[(i + 1) % n].origin - store.rays[i].origin).norm();
      kappa_.push_back(chord > 0.0 ? 8.0 * outer_->bulge[i].norm() / (chord * chord) : 0.0);
      const Vector2d dir = store.rays[i].dir;
      // Mitres of more than 1 % (a turn above ~16 deg between edges) are left alone: there the
      // polyline is a corner, not a sampled curve.
      const bool smooth = !outer_->corner[i] && dir.norm() < 1.01;
      unit_shift_.push_back(smooth ? Vector2d(dir / dir.norm() - dir) : Vector2d::Zero());
    }
  }

  // Move of node v (a representative) from the mitre to the offset curve [m].
  // No outer stations (linear order): no rays recorded. Nodes added after `rep` lie on no ray.
  Vector2d shift(int v) const {
    if (v >= static_cast<int>(rays_.size())) return Vector2d::Zero();
    for (const auto& [r, d] : rays_[v]) return d * unit_shift_[r];
    return Vector2d::Zero();
  }

  // Move of the mid-side node of edge (a, b) off the straight midpoint [m].
  Vector2d bulge(int a, int b) const {
    if (a >= static_cast<int>(rays_.size()) || b >= static_cast<int>(rays_.size())) return Vector2d::Zero();
    const int n = static_cast<int>(outer_->bulge.size());
    for (const auto& [ra, da] : rays_[a])
      for (const auto& [rb, db] : rays_[b]) {
        const int i = rb == (ra + 1) % n ? ra : ra == (rb + 1) % n ? rb : -1;
        if (i >= 0) return std::max(0.0, 1.0 - 0.5 * (da + db) * kappa_[i]) * outer_->bulge[i];
      }
    return Vector2d::Zero();
  }

 private:
  const OuterStations* outer_;
  std::vector<std::vector<std::pair<int, double>>> rays_;  // per representative node: (outer ray, depth [m])
  std::vector<double> kappa_;                              // [1/m]
  std::vector<Vector2d> unit_shift_;                       // per unit depth [-]
};

}  // namespace

void assemble_mesh(const AssemblyInput& in, SectionMesh& mesh, std::vector<int>& element_region) {
  NodeStore& store = *in.store;
  const double tol = in.tol.length;
  std::vector<int> rep = merge_nodes(store, tol);
  collapse_needles(store, *in.cells, rep);

  // Depth of each node on each of its rays, for the hanging-node search.
  auto depth_on = [&](int node, int ray) {
    for (const auto& [d, nd] : store.rays[ray].nodes)
      if (nd == node) return d;
    return 0.0;
  };

  // Loose nodes (NodeStore::loose) by the cell edges they lie on: within `tol` of the edge and
  // strictly between its ends.
  auto loose_on = [&](int u, int v, std::vector<std::pair<double, int>>& between) {
    const Vector2d a = store.pos[u], dir = store.pos[v] - a;
    const double len2 = dir.squaredNorm();
    if (!(len2 > 0.0)) return;
    for (int w : store.loose) {
      if (rep[w] == rep[u] || rep[w] == rep[v]) continue;
      const double t = (store.pos[w] - a).dot(dir) / len2;
      if (t <= 0.0 || t >= 1.0) continue;
      if ((a + t * dir - store.pos[w]).norm() <= tol) between.emplace_back(t * len2, rep[w]);
    }
  };
  PolygonSet ps;
  for (const Cell& cell : *in.cells) {
    std::vector<int> nodes;
    const std::size_t n = cell.nodes.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int u = cell.nodes[i], v = cell.nodes[(i + 1) % n];
      const int ru = rep[u];
      if (nodes.empty() || nodes.back() != ru) nodes.push_back(ru);
      // Hanging nodes on a common ray, strictly between the end depths, in order from u to v.
      std::vector<std::pair<double, int>> between;
      for (int r : store.rays_of[u]) {
        if (std::find(store.rays_of[v].begin(), store.rays_of[v].end(), r) == store.rays_of[v].end()) continue;
        const double du = depth_on(u, r), dv = depth_on(v, r);
        const double lo = std::min(du, dv) + tol, hi = std::max(du, dv) - tol;
        for (const auto& [d, w] : store.rays[r].nodes)
          if (d > lo && d < hi && rep[w] != ru && rep[w] != rep[v]) between.emplace_back(du < dv ? d : -d, rep[w]);
      }
      if (in.edge_splits) {
        const auto it = in.edge_splits->find({std::min(u, v), std::max(u, v)});
        if (it != in.edge_splits->end()) {
          const Vector2d a = store.pos[u], dir = store.pos[v] - a;
          for (int w : it->second) between.emplace_back((store.pos[w] - a).dot(dir), rep[w]);
        }
      }
      if (!store.loose.empty()) loose_on(u, v, between);
      std::sort(between.begin(), between.end());
      for (const auto& [d, w] : between)
        if (nodes.back() != w && w != rep[v] && std::find(nodes.begin(), nodes.end(), w) == nodes.end()) nodes.push_back(w);
    }
    while (nodes.size() > 1 && nodes.back() == nodes.front()) nodes.pop_back();
    if (nodes.size() < 3) continue;
    std::vector<Vector2d> q;
    for (int v : nodes) q.push_back(store.pos[v]);
    const double a = signed_area(q);
    if (std::abs(a) <= in.tol.area) continue;
    if (a < 0.0) std::reverse(nodes.begin(), nodes.end());
    ps.nodes.push_back(nodes);
    ps.region.push_back(cell.region);
    ps.theta1.push_back(cell.theta1);
    ps.theta3.push_back(cell.theta3);
  }
  if (in.overlay) overlay_disc(*in.overlay, store, ps, in.source);
  const auto& polys = ps.nodes;

  // Split, then number nodes in order of first use (deterministic, no unused nodes).
  std::vector<int> number(store.pos.size(), -1), store_node;
  std::vector<Vector2d> used;
  const CurvedEdges curved(store, rep, in.order == MeshOrder::Quadratic ? in.outer : nullptr);
  auto id = [&](int v) {
    if (number[v] < 0) {
      number[v] = static_cast<int>(used.size());
      used.push_back(store.pos[v]);
      store_node.push_back(v);
    }
    return number[v];
  };
  mesh.elements.clear();
  element_region.clear();
  for (std::size_t k = 0; k < polys.size(); ++k) {
    const auto pieces = split_polygon(polys[k], store.pos);
    if (pieces.empty()) {
      const Vector2d c = store.pos[polys[k][0]];
      throw InputError(in.source, describe((*in.regions)[ps.region[k]]),
                       "the offset folds at a corner near (" + std::to_string(c.x()) + ", " + std::to_string(c.y()) +
                           "); the layer is too thick for the corner at this mesh_resolution (try a coarser one)");
    }
    for (const auto& piece : pieces) {
      Element e;
      e.type = piece.size() == 4 ? ElementType::Quad4 : ElementType::Tri3;
      for (std::size_t i = 0; i < piece.size(); ++i) e.nodes[i] = id(piece[i]);
      e.material = (*in.regions)[ps.region[k]].material;
      e.theta1 = ps.theta1[k];
      e.theta3 = ps.theta3[k];
      mesh.elements.push_back(e);
      element_region.push_back(ps.region[k]);
    }
  }
  if (in.order == MeshOrder::Quadratic) {
    // Mid-side nodes shared by the two elements of an edge.
    std::map<std::pair<int, int>, int> mid;
    std::vector<std::pair<int, int>> ends;  // per mid-side node: its edge's corner nodes
    const int corners = static_cast<int>(used.size());
    for (Element& e : mesh.elements) {
      const int nc = e.type == ElementType::Quad4 ? 4 : 3;
      for (int i = 0; i < nc; ++i) {
        const int a = e.nodes[i], b = e.nodes[(i + 1) % nc];
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        auto it = mid.find(key);
        if (it == mid.end()) {
          it = mid.emplace(key, corners + static_cast<int>(ends.size())).first;
          ends.push_back(key);
        }
        e.nodes[nc + i] = it->second;
      }
      e.type = nc == 3 ? ElementType::Tri6 : ElementType::Quad8;
    }
    // Curved where the laminate follows the outer curve. Moving nodes by a fraction of a ply can
    // flip a sliver that the linear mesh only just keeps valid (nearly collinear nodes where rays
    // converge under a thick leading-edge laminate); such elements stay straight-sided, with their
    // corners where the linear mesh has them, and the check repeats until every element is valid.
    std::vector<char> frozen(corners, 0), straight(ends.size(), 0);
    const std::vector<Vector2d> linear(used.begin(), used.end());
    used.resize(corners + ends.size());
    mesh.nodes.resize(2, static_cast<Eigen::Index>(used.size()));
    for (int pass = 0;; ++pass) {
      const bool flat = pass == 6;  // the last resort: the straight-sided mesh, valid as the linear one
      for (int v = 0; v < corners; ++v)
        used[v] = linear[v] + (flat || frozen[v] ? Vector2d::Zero() : curved.shift(store_node[v]));
      for (std::size_t m = 0; m < ends.size(); ++m) {
        const auto [a, b] = ends[m];
        const bool bent = !flat && !straight[m];
        used[corners + m] = 0.5 * (used[a] + used[b]) + (bent ? curved.bulge(store_node[a], store_node[b]) : Vector2d::Zero());
      }
      for (std::size_t i = 0; i < used.size(); ++i) mesh.nodes.col(static_cast<Eigen::Index>(i)) = used[i];
      if (flat) break;
      bool valid = true;
      for (const Element& e : mesh.elements) {
        if (min_jacobian(mesh, e) > kInvertedJacobian * element_scale(mesh, e)) continue;
        valid = false;
        const int nc = e.type == ElementType::Quad8 ? 4 : 3;
        for (int i = 0; i < nc; ++i) frozen[e.nodes[i]] = 1, straight[e.nodes[nc + i] - corners] = 1;
      }
      if (valid) break;
    }
    return;
  }
  mesh.nodes.resize(2, static_cast<Eigen::Index>(used.size()));
  for (std::size_t i = 0; i < used.size(); ++i) mesh.nodes.col(static_cast<Eigen::Index>(i)) = used[i];
}

}  // namespace cbm::section::detail
