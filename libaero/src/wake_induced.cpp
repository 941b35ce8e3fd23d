// Induced velocity of the wake at points (wake_model.hpp): markers, lifting-line edges and stations.
// The points of all slices are cut into chunks handed to the toolkit's one thread pool
// (cbm::parallel_for); each chunk sums its segments in a fixed order, so the result does not depend on the
// number of threads.
#include <algorithm>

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

void evaluate(const std::vector<SegmentSet>& sets, const std::vector<Evaluation>& evaluations, SegmentRange range,
              int jobs) {
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Eigen::Index n = evaluations[i].points->cols();
    for (Eigen::Index b = 0; b < n; b += kChunk) tasks.push_back({i, b, std::min(n, b + kChunk)});
  }
  parallel_for(tasks.size(), jobs, [&](std::size_t k, int) {
    const Task& task = tasks[k];
    const Evaluation& ev = evaluations[task.evaluation];
    const SegmentSet& set = sets[static_cast<std::size_t>(ev.slice)];
    const std::size_t all = set.segments.size();
    // Ranges to sum: recent [0, recent_end) without the excluded bound vortex, old [recent_end, all).
    std::size_t ranges[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    int count = 0;
    if (range != SegmentRange::Old) {
      if (ev.exclude_blade >= 0) {
        const std::size_t b0 = set.bound_per_blade * static_cast<std::size_t>(ev.exclude_blade);
        const std::size_t b1 = b0 + set.bound_per_blade;
        ranges[count][0] = 0, ranges[count][1] = b0, ++count;
        ranges[count][0] = b1, ranges[count][1] = set.recent_end, ++count;
      } else {
        ranges[count][0] = 0, ranges[count][1] = set.recent_end, ++count;
      }
    }
    if (range != SegmentRange::Recent) ranges[count][0] = set.recent_end, ranges[count][1] = all, ++count;
    for (Eigen::Index i = task.begin; i < task.end; ++i) {
      const Vector3d p = ev.points->col(i);
      Vector3d v = Vector3d::Zero();
      for (int r = 0; r < count; ++r) v += induced_at(set.segments, ranges[r][0], ranges[r][1], p);
      ev.velocity->col(i) += v;
    }
  });
}

std::vector<std::vector<Eigen::Matrix3Xd>> station_velocities(const Model& w, const std::vector<SegmentSet>& sets,
                                                               int jobs) {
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
      evals.push_back({s, &p, &v, blade_of_line(t, line)});
    }
  evaluate(sets, evals, SegmentRange::All, jobs);
  return out;
}

}  // namespace cbm::aero::wake
