// Blade axis mesh and DOF numbering. Hinges split a node: the two halves share translations and the
// locked rotations; released rotations get their own DOF and a spring to the inboard half.
#include "beam_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "cbm/error.hpp"
#include "cbm/core/constants.hpp"

namespace cbm::dyn::detail {
namespace {

struct Release {
  double s = 0.0;  // arc length of the hinge [m]
  bool flap = false, lag = false, pitch = false;
};

std::vector<Vector3d> axis_points(const BladeModel& b) {
  std::vector<Vector3d> pts = b.reference_axis;
  if (pts.empty()) pts = {Vector3d(b.hub_radius, 0, 0), Vector3d(b.radius, 0, 0)};
  // Precone tilts the blade up (toward +Z) about the root point.
  const double beta = deg_to_rad(b.precone_deg);
  Matrix3d Ry;
  Ry << std::cos(beta), 0, -std::sin(beta), 0, 1, 0, std::sin(beta), 0, std::cos(beta);
  const Vector3d root = pts.front();
  for (auto& p : pts) p = root + Ry * (p - root);
  return pts;
}

std::vector<Release> releases(const BladeModel& b) {
  std::vector<Release> out;
  auto at = [&](double e) -> Release& {
    const double s = e - b.hub_radius;
    for (auto& r : out)
      if (std::abs(r.s - s) < 1e-9 * b.radius) return r;
    out.push_back(Release{s});
    return out.back();
  };
  if (b.root.type == RootType::Clamped) {
    // A hingeless rotor's pitch bearing at the blade root.
    if (b.root.pitch_link_stiffness) at(b.hub_radius).pitch = true;
    return out;
  }
  at(b.root.flap_hinge).flap = true;
  if (b.root.lag_released) at(b.root.lag_hinge).lag = true;
  // The pitch bearing sits outboard of the hinges.
  const double outer = b.root.lag_released ? std::max(b.root.flap_hinge, b.root.lag_hinge) : b.root.flap_hinge;
  if (b.root.pitch_link_stiffness) at(outer).pitch = true;
  std::sort(out.begin(), out.end(), [](const Release& a, const Release& c) { return a.s < c.s; });
  return out;
}

}  // namespace

Matrix3d section_frame(const Vector3d& t, double twist_deg) {
  const Vector3d e1 = t.normalized();
  Vector3d e2 = Vector3d::UnitZ().cross(e1);
  if (e2.norm() < 1e-6) throw InputError("", "blade.reference_axis", "axis parallel to the rotor axis");
  e2.normalize();
  const Vector3d e3 = e1.cross(e2);
  const double a = deg_to_rad(twist_deg);
  Matrix3d C;
  C.col(0) = e1;
  C.col(1) = std::cos(a) * e2 + std::sin(a) * e3;
  C.col(2) = -std::sin(a) * e2 + std::cos(a) * e3;
  return C;
}

void build_mesh(const BladeModel& b, const MeshOptions& opt, BeamSystem& sys) {
  const auto pts = axis_points(b);
  std::vector<double> cum{0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) cum.push_back(cum.back() + (pts[i] - pts[i - 1]).norm());
  const double L = cum.back();
  sys.length = L;
  const auto rel = releases(b);

  // Element boundaries: axis vertices and hinges.
  std::vector<double> breaks = cum;
  for (const auto& r : rel) breaks.push_back(r.s);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [&](double x, double y) { return std::abs(x - y) < 1e-9 * L; }),
               breaks.end());
  // Non-structural masses: element boundaries at the ends of each distribution (so that no element
  // straddles a step of the mass) and at each lump; one closer than 0.2 % of the blade to an existing
  // boundary snaps to it (no needle elements).
  for (const NonstructuralMass& n : b.nonstructural)
    for (double r : {n.r0, n.r1}) {
      const double s = r * b.radius - b.hub_radius;
      if (!(s > 0.0 && s < L)) continue;
      bool near = false;
      for (double x : breaks) near = near || std::abs(x - s) < 2e-3 * L;
      if (!near) breaks.push_back(s);
    }
  std::sort(breaks.begin(), breaks.end());

  auto segment_of = [&](double s) {
    std::size_t k = 0;
    while (k + 2 < cum.size() && s > cum[k + 1] - 1e-12 * L) ++k;
    return k;
  };
  double pitch = 0.0;  // collective of the nodes being added: b.collective_deg once past the bearing
  auto add_node = [&](double s, std::size_t seg) {
    const Vector3d t = (pts[seg + 1] - pts[seg]).normalized();
    BeamNode n;
    n.s = s;
    n.position = pts[seg] + (s - cum[seg]) * t;
    n.frame = section_frame(t, interpolate(b, s / L).twist_deg + pitch);
    sys.nodes.push_back(n);
    return static_cast<int>(sys.nodes.size()) - 1;
  };

  sys.nodes.clear();
  sys.elements.clear();
  const int total = std::max<int>(opt.elements, static_cast<int>(breaks.size()) - 1);
  std::vector<std::pair<int, int>> hinge_nodes;  // (inboard, outboard) per release
  int prev_end = -1;
  std::size_t rel_idx = 0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double s0 = breaks[k], s1 = breaks[k + 1];
    const std::size_t seg = segment_of(0.5 * (s0 + s1));
    const int n = std::max(1, static_cast<int>(std::lround(total * (s1 - s0) / L)));
    const double h = (s1 - s0) / n;
    for (int e = 0; e < n; ++e) {
      const double sa = s0 + e * h;
      int start = prev_end;
      if (start < 0) start = add_node(sa, seg);
      if (rel_idx < rel.size() && std::abs(rel[rel_idx].s - sa) < 1e-9 * L) {
        if (rel[rel_idx].pitch) {
          pitch = b.collective_deg;
          sys.first_pitched_element = static_cast<int>(sys.elements.size());
          sys.collective_deg = b.collective_deg;
        }
        const int out = add_node(sa, seg);
        hinge_nodes.emplace_back(start, out);
        start = out;
        ++rel_idx;
      }
      const int mid = add_node(sa + 0.5 * h, seg);
      const int end = add_node(e + 1 == n ? s1 : sa + h, seg);
      sys.elements.push_back(BeamElement{{start, mid, end}});
      prev_end = end;
    }
  }

  // DOF numbering: root node clamped to the hub; hinge outboard halves share the inboard half's
  // translations and locked rotations.
  int next = 0;
  std::size_t h = 0;
  for (std::size_t i = 0; i < sys.nodes.size(); ++i) {
    auto& d = sys.nodes[i].dof;
    if (i == 0) continue;  // stays fixed
    if (h < hinge_nodes.size() && hinge_nodes[h].second == static_cast<int>(i)) {
      const auto& in = sys.nodes[hinge_nodes[h].first].dof;
      const Release& r = rel[h];
      for (int c = 0; c < 3; ++c) d[c] = in[c];
      const bool released[3] = {r.pitch, r.flap, r.lag};  // about X, Y, Z
      for (int c = 0; c < 3; ++c) d[3 + c] = released[c] ? next++ : in[3 + c];
      auto spring = [&](int c, double k, SpringKind kind) {
        if (!released[c]) return;
        sys.springs.push_back(DofSpring{in[3 + c], d[3 + c], k});
        sys.spring_kinds.push_back(kind);
      };
      spring(0, b.root.pitch_link_stiffness.value_or(0.0), SpringKind::Torsion);
      spring(1, b.root.flap_spring, SpringKind::Flap);
      spring(2, b.root.lag_spring, SpringKind::Lag);
      ++h;
      continue;
    }
    for (int c = 0; c < 6; ++c) d[c] = next++;
  }
  sys.dofs = next;
}

}  // namespace cbm::dyn::detail
