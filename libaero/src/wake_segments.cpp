// The vortex segments of the whole rotor at one time slice (wake_model.hpp): every blade's bound vortex,
// near-wake lattice, far-wake lines and rings, and continuation, with their circulation and core.
//
// Rings. Near wake: ring (m, i) between ages m and m + 1 and edges i, i + 1 carries the bound circulation
// of panel i at the time it was shed (m steps ago); its front at age 0 is the bound vortex. The segments
// are the rings' sums: trailed t_e = Gamma_{e-1} - Gamma_e along the age direction, shed Gamma_i(m) -
// Gamma_i(m - 1) across it, and at the junction age the near rings close while the far rings (between far
// lines, wake_loading.cpp) open, so that no vorticity is lost between near and far wake. The wake's open end
// (the continuation's last point) carries no closing segment: the wake continues to infinity.
// Orientation: the bound vortex runs root to tip (lift up for a counterclockwise rotor), the tip vortex
// from the blade into the wake.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "cbm/core/threads.hpp"
#include "wake_model.hpp"

namespace cbm::aero::wake {
namespace {

// Segments whose circulation is below this fraction of the largest bound circulation are left out (the
// shed vorticity of a steady wake is zero to round-off) [-].
constexpr double kNegligibleStrength = 1e-12;

struct Emitter {
  VortexSegments* out;
  double rotation;
  double floor;
  void add(const Vector3d& a, const Vector3d& b, double gamma, double rc, bool always = false) const {
    if (!always && std::abs(gamma) <= floor) return;
    out->add(rotate_z(a, rotation), rotate_z(b, rotation), gamma, rc);
  }
};

double line_core(const Model& w, const Loading& L, int f, int twice_age) {
  const double rc = w.core_at_half(twice_age);
  return f == w.topo.tip_line() ? rc : std::max(rc, L.sheet_core[static_cast<std::size_t>(f)]);
}

/// The segments of one blade's wake of ages in [from, to) (and the continuation when `continuation`).
void emit_wake(const Model& w, const Slice& sl, int line, int s, const Emitter& em, int from, int to,
               bool continuation) {
  const Topology& t = w.topo;
  const int n = t.stations;
  const std::vector<Loading>& loads = w.loading[static_cast<std::size_t>(line)];
  auto load = [&](int m) -> const Loading& { return loads[static_cast<std::size_t>(t.shed_time(s, m))]; };
  auto G = [&](int m, int i) { return load(m).gamma[static_cast<std::size_t>(i)]; };
  auto trailed = [&](int m, int e) { return (e > 0 ? G(m, e - 1) : 0.0) - (e < n ? G(m, e) : 0.0); };

  // Near wake.
  for (int m = std::max(from, 0); m < std::min(to, t.near); ++m)
    for (int e = 0; e < t.edges; ++e)
      em.add(sl.near_at(t, m, e), sl.near_at(t, m + 1, e), trailed(m, e), w.core_at_half(2 * m + 1));
  for (int m = std::max(from, 1); m < std::min(to, t.near); ++m)
    for (int i = 0; i < n; ++i)
      em.add(sl.near_at(t, m, i), sl.near_at(t, m, i + 1), G(m, i) - G(m - 1, i), w.core_at_half(2 * m));
  if (from <= t.near && t.near < to) {
    for (int i = 0; i < n; ++i)
      em.add(sl.near_at(t, t.near, i), sl.near_at(t, t.near, i + 1), -G(t.near - 1, i), w.core_at_half(2 * t.near));
    const Loading& L = load(t.near);
    for (int f = 0; f + 1 < t.far_lines; ++f)
      em.add(sl.far_at(t, t.near, f), sl.far_at(t, t.near, f + 1), L.ring[static_cast<std::size_t>(f)],
             std::max(line_core(w, L, f, 2 * t.near), line_core(w, L, f + 1, 2 * t.near)));
  }
  // Far wake: lines, and the rings' shed sides.
  for (int m = std::max(from, t.near); m < std::min(to, t.ages); ++m) {
    const Loading& L = load(m);
    for (int f = 0; f < t.far_lines; ++f)
      em.add(sl.far_at(t, m, f), sl.far_at(t, m + 1, f), L.line[static_cast<std::size_t>(f)],
             line_core(w, L, f, 2 * m + 1));
  }
  // The rings' back at the last computed age only when the continuation carries the rings on.
  const int last_shed = continuation && sl.ext_count > 0 ? t.ages + 1 : t.ages;
  for (int m = std::max(from, t.near + 1); m < std::min(to, last_shed); ++m) {
    const Loading& L = load(m);
    const Loading& P = load(m - 1);
    for (int f = 0; f + 1 < t.far_lines; ++f)
      em.add(sl.far_at(t, m, f), sl.far_at(t, m, f + 1),
             L.ring[static_cast<std::size_t>(f)] - P.ring[static_cast<std::size_t>(f)],
             std::max(line_core(w, L, f, 2 * m), line_core(w, L, f + 1, 2 * m)));
  }
  if (!continuation) return;
  // Continuation: line segments from age `ages` on, rings' shed sides at every point.
  for (int j = 1; j <= sl.ext_count; ++j) {
    const int m0 = t.ages + (j - 1) * t.ext_factor, m1 = t.ages + j * t.ext_factor;
    const Loading& L = load(m0);
    const Loading& P = load(m1);
    for (int f = 0; f < t.far_lines; ++f) {
      const Vector3d& a = j == 1 ? sl.far_at(t, t.ages, f) : sl.ext_at(t, j - 1, f);
      em.add(a, sl.ext_at(t, j, f), L.line[static_cast<std::size_t>(f)], line_core(w, L, f, m0 + m1));
    }
    if (j == sl.ext_count) continue;  // open end
    for (int f = 0; f + 1 < t.far_lines; ++f)
      em.add(sl.ext_at(t, j, f), sl.ext_at(t, j, f + 1),
             P.ring[static_cast<std::size_t>(f)] - L.ring[static_cast<std::size_t>(f)],
             std::max(line_core(w, P, f, 2 * m1), line_core(w, P, f + 1, 2 * m1)));
  }
}

}  // namespace

BladeSlice blade_slice(const Topology& t, int blade, int s) {
  if (t.lines > 1) return {blade, s, 0.0};
  if (t.slices == 1) return {0, 0, blade * 2.0 * std::numbers::pi / t.blades};
  return {0, (s + blade * t.slices / t.blades) % t.slices, 0.0};
}

void build_segments(const Model& w, int s, SegmentSet& out) {
  const Topology& t = w.topo;
  double scale = 0.0;
  for (const std::vector<Loading>& line : w.loading)
    for (const Loading& L : line)
      for (double g : L.gamma) scale = std::max(scale, std::abs(g));
  const double floor = kNegligibleStrength * scale;
  out.segments.clear();
  out.bound_per_blade = static_cast<std::size_t>(t.stations);
  // Bound vortices first, every panel (so that blade k's are exactly [k n, (k + 1) n)).
  for (int k = 0; k < t.blades; ++k) {
    const BladeSlice b = blade_slice(t, k, s);
    const Slice& sl = w.slices[static_cast<std::size_t>(b.line)][static_cast<std::size_t>(b.slice)];
    const Loading& L = w.loading[static_cast<std::size_t>(b.line)][static_cast<std::size_t>(t.shed_time(b.slice, 0))];
    const Emitter em{&out.segments, b.rotation, floor};
    for (int i = 0; i < t.stations; ++i)
      em.add(sl.near_at(t, 0, i), sl.near_at(t, 0, i + 1), L.gamma[static_cast<std::size_t>(i)], w.core_at_half(0),
             true);
  }
  // Wake younger than one revolution, then the rest.
  for (int part = 0; part < 2; ++part) {
    for (int k = 0; k < t.blades; ++k) {
      const BladeSlice b = blade_slice(t, k, s);
      const Slice& sl = w.slices[static_cast<std::size_t>(b.line)][static_cast<std::size_t>(b.slice)];
      const Emitter em{&out.segments, b.rotation, floor};
      if (part == 0) emit_wake(w, sl, b.line, b.slice, em, 0, t.steps, false);
      else emit_wake(w, sl, b.line, b.slice, em, t.steps, t.ages + 1, true);
    }
    if (part == 0) out.recent_end = out.segments.size();
  }
}

void all_segments(const Model& w, int jobs, std::vector<SegmentSet>& sets) {
  sets.resize(static_cast<std::size_t>(w.topo.slices));
  parallel_for(sets.size(), jobs, [&](std::size_t s, int) { build_segments(w, static_cast<int>(s), sets[s]); });
}

}  // namespace cbm::aero::wake
