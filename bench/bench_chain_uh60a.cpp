// Whole UH-60A-like chain benchmark (issue 4 target: at most 5 s on 2 cores): layups/uh60a_rotor.yaml
// read, its SONATA blade's five sections meshed (libcbm) and solved (libbeam) two at a time, then
// the fan plot of the rotor file's sweep (21 speeds, 0.2..1.2 of 258 rpm, its 6 modes, 40 beam
// elements, with Coriolis, linear steady state as tests/chain uses). Wall-clock times, best of 3
// (the machine is shared), with problem sizes. Usage: bench_chain_uh60a [ROTOR.yaml] [THREADS].
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cbm/core/threads.hpp"
#include "cbm/dyn/fanplot.hpp"
#include "cbm/rotor/rotor_io.hpp"
#include "cbm/cbm/blade_analysis.hpp"
#include "cbm/rotor/blade_dyn.hpp"
#include "bench_guard.hpp"

int bench_body(int argc, char** argv) {
  using clock = std::chrono::steady_clock;
  const std::string file = argc > 1 ? argv[1] : std::string(CBM_SOURCE_DIR) + "/layups/uh60a_rotor.yaml";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  cbm::use_single_threaded_blas();  // one BLAS thread per section solve, sections in parallel
  double best_sections = 1e30, best_fan = 1e30, best_total = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = clock::now();
    cbm::AnalysedBlade blade;
    const cbm::dyn::RotorModel rotor =
        cbm::rotor::read_rotor_file(file, cbm::sonata_station_source({.jobs = threads}, &blade)).rotor;
    const auto t1 = clock::now();
    cbm::dyn::FanPlotOptions fo;
    fo.speeds_rpm = cbm::dyn::sweep_speeds_rpm(rotor);
    fo.modes = rotor.fanplot.modes;
    fo.steady = cbm::dyn::SteadyModel::Linear;
    fo.mesh.elements = 40;
    const cbm::dyn::FanPlot fp = cbm::dyn::compute_fanplot(rotor, fo);
    const auto t2 = clock::now();
    const double s = std::chrono::duration<double>(t1 - t0).count(), f = std::chrono::duration<double>(t2 - t1).count();
    if (rep == 0) {
      std::printf("%s\n", cbm::summary(blade).c_str());
      for (const auto& st : blade.stations)
        std::printf("  r/R %.2f: %d nodes, %d elements\n", st.r, st.model.quality.nodes, st.model.quality.elements);
      std::printf("fan plot: %zu blade stations, %d beam elements, %zu speeds, %zu modes\n", rotor.blade.stations.size(),
                  fo.mesh.elements, fp.speeds_rpm.size(), fp.modes.size());
    }
    std::printf("run %d: sections %.3f s, fan plot %.3f s, chain %.3f s\n", rep + 1, s, f, s + f);
    best_sections = std::min(best_sections, s), best_fan = std::min(best_fan, f), best_total = std::min(best_total, s + f);
  }
  std::printf("best of 3 (%d threads): sections %.3f s, fan plot %.3f s, whole chain %.3f s (target 5 s)\n", threads,
              best_sections, best_fan, best_total);
  return best_total <= 5.0 ? 0 : 1;
}

int main(int argc, char** argv) {
  return cbm::bench::guarded(argv[0], [&] { return bench_body(argc, argv); });
}
