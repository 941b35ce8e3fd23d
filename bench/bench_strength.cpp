// Strength benchmark (issue 11): recovery and all failure criteria on the UH-60A-like 0.40R section
// (layups/uh60a_r040.yaml, mesh_resolution 450, about 9,000 elements) for 100 load cases, beyond the
// sectional solve. Target: at most 0.3 s. Prints the problem size, the sectional solve for reference,
// the set-up (six unit-load recoveries and the failure models), and the load cases with per-element
// results and with the summaries only; wall and thread-CPU time, median of repeated runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <span>
#include <string>
#include <vector>

#include "cbm/beam/analysis.hpp"
#include "cbm/core/threads.hpp"
#include "cbm/beam/strength.hpp"
#include "cbm/cbm/layup.hpp"
#include "cbm/cbm/section_builder.hpp"
#include "cbm/cbm/strength_svg.hpp"
#include "bench_guard.hpp"

namespace {

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Time {
  double wall = 0.0, cpu = 0.0;
};
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int bench_body(int argc, char** argv) {
  cbm::use_single_threaded_blas();  // as the CLI (cli/main.cpp)
  cbm::keep_freed_memory();
  const std::string path = argc > 1 ? argv[1] : std::string(CBM_SOURCE_DIR) + "/layups/uh60a_r040.yaml";
  const int ncases = 100, reps = 5;
  const cbm::SectionSpec spec = cbm::read_layup(path);
  const cbm::SectionModel model = cbm::build_section(spec);
  double w0 = wall_now(), c0 = cpu_now();
  const cbm::SectionSolver solver(model.mesh, path);
  const Time solve{wall_now() - w0, cpu_now() - c0};

  // 100 load cases around a hover-like section load (deterministic, all six components varied).
  std::vector<cbm::LoadCase> cases;
  for (int k = 0; k < ncases; ++k) {
    const double t = 2.0 * 3.14159265358979 * k / ncases;
    cbm::LoadCase c;
    c.loads << 5.0e4 * (1.0 + 0.2 * std::sin(t)), 1.0e3 * std::cos(t), 1.5e3 * std::sin(2 * t), -250.0 * std::cos(t),
        -4.0e3 * (1.0 + 0.5 * std::cos(t)), 1.0e4 * std::sin(t);
    c.azimuth_deg = 360.0 * k / ncases;
    cases.push_back(c);
  }

  std::vector<double> setup_w, setup_c, full_w, full_c, summ_w, summ_c, one_w, one_c;
  int points = 0;
  double checksum = 0.0;
  for (int r = 0; r < reps; ++r) {
    w0 = wall_now(), c0 = cpu_now();
    const cbm::SectionStrength s(solver, cbm::strength_layers(model), path);
    setup_w.push_back(wall_now() - w0), setup_c.push_back(cpu_now() - c0);
    points = s.points();
    // As run_strength (the CLI): blocks of 32 cases, per-element results kept for each block.
    w0 = wall_now(), c0 = cpu_now();
    for (int k0 = 0; k0 < ncases; k0 += 32)
      for (const cbm::LoadCaseStrength& r : s.evaluate(std::span(cases).subspan(k0, std::min(32, ncases - k0))))
        checksum += r.critical[3].ratio;
    full_w.push_back(wall_now() - w0), full_c.push_back(cpu_now() - c0);
    w0 = wall_now(), c0 = cpu_now();
    for (const cbm::LoadCaseStrength& r : s.evaluate(cases, false)) checksum += r.critical[3].ratio;
    summ_w.push_back(wall_now() - w0), summ_c.push_back(cpu_now() - c0);
    w0 = wall_now(), c0 = cpu_now();
    for (const cbm::LoadCase& c : cases) checksum += s.evaluate(c).critical[3].ratio;
    one_w.push_back(wall_now() - w0), one_c.push_back(cpu_now() - c0);
  }
  const double total_c = median(setup_c) + median(full_c), total_w = median(setup_w) + median(full_w);
  std::printf("uh60a_r040: %d elements, %d evaluation points (integration points and nodes), %d materials, %d load cases\n",
              static_cast<int>(model.mesh.elements.size()), points, static_cast<int>(model.mesh.materials.size()), ncases);
  std::printf("  sectional solve (reference, not counted):      wall %.3f s, cpu %.3f s\n", solve.wall, solve.cpu);
  std::printf("  set-up: 6 unit-load recoveries + models:       wall %.3f s, cpu %.3f s\n", median(setup_w), median(setup_c));
  std::printf("  %d cases in blocks of 32, per element + summaries: wall %.3f s, cpu %.3f s (%.2f ms per case)\n", ncases,
              median(full_w), median(full_c), 1e3 * median(full_c) / ncases);
  std::printf("  %d cases, summaries only (one call):          wall %.3f s, cpu %.3f s\n", ncases, median(summ_w),
              median(summ_c));
  std::printf("  %d cases, one call per case (for comparison): wall %.3f s, cpu %.3f s\n", ncases, median(one_w), median(one_c));
  std::printf("  set-up + %d cases: cpu %.3f s, wall %.3f s (median of %d; target <= 0.3 s)  [checksum %.6g]\n", ncases, total_c,
              total_w, reps, checksum);
  return 0;
}

int main(int argc, char** argv) {
  return cbm::bench::guarded(argv[0], [&] { return bench_body(argc, argv); });
}
