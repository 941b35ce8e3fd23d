// Free-wake relaxation (wake_model.hpp): the periodic wake moved to the force-free geometry of the current
// loading.
//
// The markers obey dX/dpsi + dX/dzeta = V(X) (free stream + induced velocity, on Omega R per radian) with
// X(psi, 0) on the lifting line, periodic in psi (Scully's relaxation; Bagai & Leishman, "Rotor free-wake
// modeling using a pseudo-implicit relaxation algorithm", J. Aircraft 32(6), 1995). On the wake's grid
// (equal steps in psi and zeta) a marker of age m at slice s was the marker of age m - 1 at slice s - 1, so
// each iteration integrates along these trajectories with the trapezoidal rule in the velocities of the
// previous geometry,
//     X*(s, m) = X*(s - 1, m - 1) + step / 2 (V(s - 1, m - 1) + V(s, m)),
// from the junction of near and far wake on, and relaxes X <- X + relaxation (X* - X). The near wake moves
// with the induced velocity at the lifting-line edge where it was shed (its own roll-up within a few steps
// is left to the far wake's centroids). Velocities from the wake older than one revolution and from the
// continuation are recomputed every far_field_refresh iterations (their change between iterations is small);
// convergence (RMS of |X* - X| below tolerance) counts only on an iteration with all velocities fresh.
#include <cmath>
#include <limits>

#include "wake_model.hpp"

namespace cbm::aero::wake {
namespace {

// Once the change is this close to the tolerance every iteration refreshes all velocities, so that the
// converged geometry is the one of fresh velocities [-].
constexpr double kRefreshNear = 3.0;

struct LineBuffers {
  Eigen::Matrix3Xd points, recent, old, edge_points, edge_v;
  std::vector<Vector3d> near_new, far_new, junction_v;
};

}  // namespace

Relaxation relax(Model& w, const WakeSpec& spec, int jobs) {
  const Topology& t = w.topo;
  const int L = t.lines, P = t.slices, nf = t.far_lines, J = t.near, M = t.ages, ne = t.edges;
  const int free_ages = M - J;  // ages J + 1 .. M of the far lines
  std::vector<LineBuffers> buf(static_cast<std::size_t>(L * P));
  auto at = [&](int line, int s) -> LineBuffers& { return buf[static_cast<std::size_t>(line * P + s)]; };
  auto slice = [&](int line, int s) -> Slice& {
    return w.slices[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)];
  };
  auto col = [&](int m, int f) { return static_cast<Eigen::Index>((m - J - 1) * nf + f); };
  std::vector<SegmentSet> sets;
  Relaxation out;
  bool have_old = false;
  double last = std::numeric_limits<double>::infinity();
  const int refresh_every = std::max(1, spec.far_field_refresh);

  for (int it = 0; it < spec.max_iterations; ++it) {
    const bool refresh = !have_old || it % refresh_every == 0 || last < kRefreshNear * spec.tolerance;
    all_segments(w, jobs, sets);
    std::vector<Evaluation> edges, recent, old;
    for (int line = 0; line < L; ++line)
      for (int s = 0; s < P; ++s) {
        LineBuffers& b = at(line, s);
        const Slice& sl = slice(line, s);
        b.edge_points.resize(3, ne);
        for (int e = 0; e < ne; ++e) b.edge_points.col(e) = sl.near_at(t, 0, e);
        b.edge_v.setZero(3, ne);
        edges.push_back({s, &b.edge_points, &b.edge_v, blade_of_line(t, line)});
        b.points.resize(3, free_ages * nf);
        for (int m = J + 1; m <= M; ++m)
          for (int f = 0; f < nf; ++f) b.points.col(col(m, f)) = sl.far_at(t, m, f);
        b.recent.setZero(3, free_ages * nf);
        recent.push_back({s, &b.points, &b.recent, -1});
        if (refresh) {
          b.old.setZero(3, free_ages * nf);
          old.push_back({s, &b.points, &b.old, -1});
        }
      }
    evaluate(sets, edges, SegmentRange::All, jobs);
    evaluate(sets, recent, SegmentRange::Recent, jobs);
    if (refresh) evaluate(sets, old, SegmentRange::Old, jobs), have_old = true;
    for (int line = 0; line < L; ++line)
      for (int s = 0; s < P; ++s) {
        Slice& sl = slice(line, s);
        sl.edge_velocity.resize(static_cast<std::size_t>(ne));
        for (int e = 0; e < ne; ++e) sl.edge_velocity[static_cast<std::size_t>(e)] = at(line, s).edge_v.col(e);
      }

    // New geometry: near wake and junction, then the far wake age by age over all slices.
    for (int line = 0; line < L; ++line)
      for (int s = 0; s < P; ++s) {
        LineBuffers& b = at(line, s);
        b.near_new.assign(static_cast<std::size_t>((J + 1) * ne), Vector3d::Zero());
        b.far_new.assign(static_cast<std::size_t>((M - J + 1) * nf), Vector3d::Zero());
        b.junction_v.assign(static_cast<std::size_t>(nf), Vector3d::Zero());
        const Slice& sl = slice(line, s);
        for (int e = 0; e < ne; ++e) b.near_new[static_cast<std::size_t>(e)] = sl.near_at(t, 0, e);
        std::vector<Vector3d> v_shed(static_cast<std::size_t>(ne));
        for (int m = 1; m <= J; ++m) {
          const Slice& from = slice(line, earlier_slice(t, s, m));
          const double rot = earlier_rotation(t, m);
          for (int e = 0; e < ne; ++e) {
            const Vector3d v = w.free_stream + rotate_z(from.edge_velocity[static_cast<std::size_t>(e)], rot);
            b.near_new[static_cast<std::size_t>(m * ne + e)] = rotate_z(from.near_at(t, 0, e), rot) + (m * t.dpsi) * v;
            if (m == J) v_shed[static_cast<std::size_t>(e)] = v;
          }
        }
        const Loading& Lj = w.loading[static_cast<std::size_t>(line)][static_cast<std::size_t>(t.shed_time(s, J))];
        for (int f = 0; f < nf; ++f)
          for (const auto& [e, weight] : Lj.weights[static_cast<std::size_t>(f)]) {
            b.far_new[static_cast<std::size_t>(f)] += weight * b.near_new[static_cast<std::size_t>(J * ne + e)];
            b.junction_v[static_cast<std::size_t>(f)] += weight * v_shed[static_cast<std::size_t>(e)];
          }
      }
    auto velocity = [&](int line, int s, int m, int f) -> Vector3d {
      const LineBuffers& b = at(line, s);
      if (m == J) return b.junction_v[static_cast<std::size_t>(f)];
      return w.free_stream + b.recent.col(col(m, f)) + b.old.col(col(m, f));
    };
    const double half = 0.5 * t.dpsi;
    for (int m = J + 1; m <= M; ++m)
      for (int line = 0; line < L; ++line)
        for (int s = 0; s < P; ++s) {
          const int sp = earlier_slice(t, s, 1);
          const double rot = earlier_rotation(t, 1);
          LineBuffers& b = at(line, s);
          const LineBuffers& bp = at(line, sp);
          for (int f = 0; f < nf; ++f) {
            const Vector3d x0 = rotate_z(bp.far_new[static_cast<std::size_t>((m - 1 - J) * nf + f)], rot);
            const Vector3d v0 = rotate_z(velocity(line, sp, m - 1, f), rot);
            b.far_new[static_cast<std::size_t>((m - J) * nf + f)] = x0 + half * (v0 + velocity(line, s, m, f));
          }
        }

    // Change, relaxation, continuation.
    double sum2 = 0.0, worst = 0.0;
    long long count = 0;
    const double a = spec.relaxation;
    for (int line = 0; line < L; ++line)
      for (int s = 0; s < P; ++s) {
        LineBuffers& b = at(line, s);
        Slice& sl = slice(line, s);
        for (int m = 1; m <= J; ++m)
          for (int e = 0; e < ne; ++e) {
            Vector3d& x = sl.near_at(t, m, e);
            const Vector3d d = b.near_new[static_cast<std::size_t>(m * ne + e)] - x;
            sum2 += d.squaredNorm(), worst = std::max(worst, d.norm()), ++count;
            x += a * d;
          }
        for (int m = J; m <= M; ++m)
          for (int f = 0; f < nf; ++f) {
            Vector3d& x = sl.far_at(t, m, f);
            const Vector3d d = b.far_new[static_cast<std::size_t>((m - J) * nf + f)] - x;
            sum2 += d.squaredNorm(), worst = std::max(worst, d.norm()), ++count;
            x += a * d;
          }
      }
    extend(w, spec);
    const double rms = std::sqrt(sum2 / static_cast<double>(std::max<long long>(count, 1)));
    out.history.push_back(rms);
    out.rms = rms, out.max = worst, out.iterations = it + 1;
    if (!std::isfinite(rms)) break;
    last = rms;
    if (refresh && rms < spec.tolerance) {
      out.converged = true;
      break;
    }
  }
  return out;
}

}  // namespace cbm::aero::wake
