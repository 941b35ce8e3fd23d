// Induced velocity of the wake at points (wake_model.hpp): markers, lifting-line edges and stations.
// The points of all slices are cut into chunks handed to the toolkit's one thread pool
// (cbm::parallel_for); each chunk sums its segments in a fixed order, so the result does not depend on the
// number of threads.
#include <algorithm>
#include <array>
#include <utility>

#include "cbm/core/threads.hpp"
#include "wake_model.hpp"

namespace cbm::aero::wake {
namespace {

// Points per task of the thread pool: large enough that a task outweighs its hand-out, small enough to
// balance slices of different sizes on two cores.
constexpr Eigen::Index kChunk = 48;

struct Task {
  std::size_t evaluation;
  Eigen::Index begin, end;
};

}  // namespace

void evaluate(const std::vector<SegmentSet>& sets, const std::vector<Evaluation>& evaluations, SegmentRange range, int jobs) {
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Eigen::Index n = evaluations[i].points->cols();
    for (Eigen::Index b = 0; b < n; b += kChunk) tasks.push_back({i, b, std::min(n, b + kChunk)});
  }
  parallel_for(tasks.size(), jobs, [&](std::size_t k, int) {
    const Task& task = tasks[k];
    const Evaluation& ev = evaluations[task.evaluation];
    const SegmentSet& set = sets[static_cast<std::size_t>(ev.slice)];
    // The range asked for, less the excluded bound vortex and near-wake lattice (both inside the recent part).
    std::size_t lo = range == SegmentRange::Old ? set.recent_end : 0;
    std::size_t hi = range == SegmentRange::Recent ? set.recent_end : set.segments.size();
    std::array<std::pair<std::size_t, std::size_t>, 4> cut{};
    int cuts = 0;
    if (ev.exclude_sheet) {
      cut[static_cast<std::size_t>(cuts++)] = {set.sheet_recent[0], set.sheet_recent[1]};
      cut[static_cast<std::size_t>(cuts++)] = {set.sheet_old[0], set.sheet_old[1]};
    }
    if (ev.exclude_bound >= 0) {
      const std::size_t b0 = set.bound_per_blade * static_cast<std::size_t>(ev.exclude_bound);
      cut[static_cast<std::size_t>(cuts++)] = {b0, b0 + set.bound_per_blade};
    }
    const int near_cut = ev.exclude_near >= 0 ? ev.exclude_near : ev.own_near;
    if (near_cut >= 0)
      cut[static_cast<std::size_t>(cuts++)] = {set.near_begin[static_cast<std::size_t>(near_cut)],
                                               set.near_end[static_cast<std::size_t>(near_cut)]};
    const bool own = ev.exclude_near < 0 && ev.own_near >= 0 && range != SegmentRange::Old;
    std::sort(cut.begin(), cut.begin() + cuts);
    std::array<std::pair<std::size_t, std::size_t>, 5> ranges{};
    int count = 0;
    std::size_t from = lo;
    for (int c = 0; c < cuts; ++c) {
      const auto [a, b] = cut[static_cast<std::size_t>(c)];
      if (a > from && from < hi) ranges[static_cast<std::size_t>(count++)] = {from, std::min(a, hi)};
      from = std::max(from, b);
    }
    if (hi > from) ranges[static_cast<std::size_t>(count++)] = {from, hi};
    for (Eigen::Index i = task.begin; i < task.end; ++i) {
      const Vector3d p = ev.points->col(i);
      Vector3d v = Vector3d::Zero();
      for (int r = 0; r < count; ++r)
        if (ranges[static_cast<std::size_t>(r)].second > ranges[static_cast<std::size_t>(r)].first)
          v += induced_at(set.segments, ranges[static_cast<std::size_t>(r)].first, ranges[static_cast<std::size_t>(r)].second, p,
                          ev.min_core);
      if (own)
        v += induced_at(set.segments, set.near_begin[static_cast<std::size_t>(ev.own_near)],
                        set.near_end[static_cast<std::size_t>(ev.own_near)], p);
      ev.velocity->col(i) += v;
    }
  });
}

std::vector<std::vector<Eigen::Matrix3Xd>> station_velocities(const Model& w, const std::vector<SegmentSet>& sets, int jobs) {
  const Topology& t = w.topo;
  std::vector<std::vector<Eigen::Matrix3Xd>> points(static_cast<std::size_t>(t.lines)), out(points.size());
  std::vector<Evaluation> evals;
  for (int line = 0; line < t.lines; ++line) {
    points[static_cast<std::size_t>(line)].resize(static_cast<std::size_t>(t.slices));
    out[static_cast<std::size_t>(line)].resize(static_cast<std::size_t>(t.slices));
  }
  for (int line = 0; line < t.lines; ++line)
    for (int s = 0; s < t.slices; ++s) {
      const Slice& sl = w.slices[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)];
      Eigen::Matrix3Xd& p = points[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)];
      p.resize(3, t.stations);
      for (int i = 0; i < t.stations; ++i) p.col(i) = sl.stations[static_cast<std::size_t>(i)];
      Eigen::Matrix3Xd& v = out[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)];
      v.setZero(3, t.stations);
      evals.push_back({s, &p, &v, blade_of_line(t, line), -1, false, w.lifting_line_core, blade_of_line(t, line)});
    }
  evaluate(sets, evals, SegmentRange::All, jobs);
  return out;
}

void station_influence(const Model& w, int jobs, Eigen::MatrixXd& D) {
  const Topology& t = w.topo;
  const int n = t.stations, times = static_cast<int>(w.loading.front().size());
  std::vector<SegmentSet> unit(static_cast<std::size_t>(t.slices));
  parallel_for(unit.size(), jobs,
               [&](std::size_t s, int) { build_segments(w, static_cast<int>(s), unit[s], SegmentUse::Influence); });
  // Every row is written whole below. The velocity buffers are each worker's own (per row they were
  // three allocations of a segment count each, hundreds of kB: fresh pages every row).
  D.resize(t.lines * t.slices * n, t.lines * times * n);
  struct Buffers {
    std::vector<double> vx, vy, vz;
  };
  std::vector<Buffers> buffers(static_cast<std::size_t>(std::max(1, jobs)));
  parallel_for(static_cast<std::size_t>(D.rows()), jobs, [&](std::size_t row, int worker) {
    const int i = static_cast<int>(row) % n, ls = static_cast<int>(row) / n;
    const int line = ls / t.slices, s = ls % t.slices;
    const SegmentSet& set = unit[static_cast<std::size_t>(s)];
    const Vector3d& p =
        w.slices[static_cast<std::size_t>(line)][static_cast<std::size_t>(s)].stations[static_cast<std::size_t>(i)];
    const std::size_t all = set.segments.size();
    Buffers& buf = buffers[static_cast<std::size_t>(worker)];
    buf.vx.resize(all), buf.vy.resize(all), buf.vz.resize(all);
    double *vx = buf.vx.data(), *vy = buf.vy.data(), *vz = buf.vz.data();
    // As station_velocities: the lifting-line core floor for all but the own near-wake lattice.
    const std::size_t own = static_cast<std::size_t>(blade_of_line(t, line));
    const std::size_t n0 = set.near_begin[own], n1 = set.near_end[own];
    segment_contributions(set.segments, 0, n0, p, vx, vy, vz, w.lifting_line_core);
    segment_contributions(set.segments, n0, n1, p, vx + n0, vy + n0, vz + n0);
    segment_contributions(set.segments, n1, all, p, vx + n1, vy + n1, vz + n1, w.lifting_line_core);
    const std::size_t b0 = set.bound_per_blade * own;
    // Summed into a row of its own, then stored: D is column-major, and the terms' columns jump about
    // (a store into D per term was a cache miss per term, most of the map's time).
    Eigen::RowVectorXd acc = Eigen::RowVectorXd::Zero(D.cols());
    for (std::size_t j = 0; j < all; ++j) {
      if (j >= b0 && j < b0 + set.bound_per_blade) continue;  // the own bound vortex
      for (const StrengthTerm& term : set.terms[j])
        if (term.index >= 0 && term.coef != 0.0) acc(term.index) += term.coef * vz[j];
    }
    D.row(static_cast<Eigen::Index>(row)) = acc;
  });
}

}  // namespace cbm::aero::wake
