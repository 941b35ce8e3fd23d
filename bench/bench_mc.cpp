// Monte-Carlo benchmark (issue 12 target: sections + fan plot of the UH-60A-like blade at most 0.3 s
// per sample on 2 cores). Prints the problem size, where one sample's time goes (CPU time of the
// thread per phase: reused-factorisation sections split into assembly, numeric factorisation and
// solve, a fresh solve for comparison, the fan plot) and the throughput of `threads` workers over
// `samples` samples without the database. Wall times are best of the runs; on a shared machine the
// CPU times are the figures that do not include waiting for a core.
// Usage: bench_mc [STUDY.yaml] [SAMPLES] [THREADS]   (default: layups/uh60a_mc_material.yaml 20 2)
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "cbm/beam/analysis.hpp"
#include "cbm/core/threads.hpp"
#include "cbm/beam/reanalysis.hpp"
#include "cbm/dyn/fanplot.hpp"
#include "cbm/mc/design.hpp"
#include "cbm/mc/evaluate.hpp"
#include "cbm/mc/run.hpp"
#include "cbm/mc/stage.hpp"
#include "bench_guard.hpp"

namespace {

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

int bench_body(int argc, char** argv) {
  using namespace cbm;
  const std::string file = argc > 1 ? argv[1] : std::string(CBM_SOURCE_DIR) + "/layups/uh60a_mc_material.yaml";
  const int samples = argc > 2 ? std::atoi(argv[2]) : 20;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  use_single_threaded_blas();
  keep_freed_memory();
  cbm::single_threaded_openmp();  // as run_study's workers (run.hpp)
  mc::Study study = mc::read_study(file);
  study.samples = std::max(study.samples, samples);
  const mc::Baseline b = mc::load_baseline(study, threads);
  const mc::Design d = mc::make_design(study, b);
  const auto stages = mc::make_stages(study, b);
  std::printf("%s: %zu stations, %zu random dimensions, stages", file.c_str(), b.stations.size(), d.dims.size());
  for (auto k : study.stages) std::printf(" %s", mc::to_string(k));
  std::printf("\nbaseline: read, meshed and solved in %.2f s (%d threads)\n", b.seconds, threads);

  // ---- one sample, phase by phase, one thread --------------------------------------------------
  std::vector<SectionReanalysis> re;
  for (const auto& s : b.stations) re.emplace_back(s.model.mesh);
  double asm_s = 0, fac_s = 0, sol_s = 0, sec_s = 0, fresh_s = 0, fan_s = 0;
  const int reps = 3;
  for (int rep = 0; rep < reps; ++rep) {
    const auto in = mc::station_inputs(study, b, d, rep);
    std::vector<SectionProperties> props;
    double t0 = cpu_now();
    for (std::size_t k = 0; k < re.size(); ++k) {
      std::vector<double> theta3;
      if (in[k].angles_changed) {
        const auto& el = b.stations[k].model.mesh.elements;
        for (std::size_t e = 0; e < el.size(); ++e)
          theta3.push_back(el[e].theta3 + (b.stations[k].element_layer[e] >= 0
                                               ? in[k].orientation_offset[b.stations[k].element_layer[e]]
                                               : 0.0));
      }
      props.push_back(re[k].solve(in[k].materials, theta3));
      asm_s += re[k].timings().assemble_s, fac_s += re[k].timings().factorize_s, sol_s += re[k].timings().solve_s;
    }
    sec_s += cpu_now() - t0;
    t0 = cpu_now();
    for (std::size_t k = 0; k < re.size(); ++k) {
      SectionMesh m = b.stations[k].model.mesh;
      m.materials = in[k].materials;
      (void)analyse(m);
    }
    fresh_s += cpu_now() - t0;
    dyn::RotorModel rotor = b.rotor;
    for (std::size_t k = 0; k < props.size(); ++k) {
      rotor.blade.stations[b.first_section + k].stiffness = props[k].timoshenko;
      rotor.blade.stations[b.first_section + k].mass = props[k].mass;
    }
    t0 = cpu_now();
    mc::Outputs out;
    const mc::SampleModel model{rotor, props, b};
    for (const auto& st : stages)
      if (st->kind() == mc::StageKind::Fanplot) st->run(model, out);
    fan_s += cpu_now() - t0;
  }
  for (std::size_t k = 0; k < re.size(); ++k)
    std::printf("  station %s: %d nodes, %d elements, %ld dofs, %ld factor nonzeros\n", b.stations[k].label.c_str(),
                b.stations[k].props.nodes, b.stations[k].props.elements, re[k].timings().dofs, re[k].timings().factor_nonzeros);
  std::printf("one sample, CPU time of one thread (mean of %d):\n", reps);
  std::printf("  sections, reused factorisation: %.3f s (assembly %.3f, numeric factorisation %.3f, solve %.3f, other %.3f)\n",
              sec_s / reps, asm_s / reps, fac_s / reps, sol_s / reps, (sec_s - asm_s - fac_s - sol_s) / reps);
  std::printf("  sections, fresh solve instead:  %.3f s (reuse saves %.0f %%)\n", fresh_s / reps,
              100.0 * (1.0 - sec_s / fresh_s));
  std::printf("  fan plot (%zu speeds, %d modes, 40 elements, nonlinear steady state): %.3f s\n",
              dyn::sweep_speeds_rpm(b.rotor).size(), b.rotor.fanplot.modes, fan_s / reps);
  std::printf("  sample: %.3f s of CPU\n", (sec_s + fan_s) / reps);

  // ---- throughput: `threads` evaluators over `samples` samples ----------------------------------
  double best = 1e300;
  for (int rep = 0; rep < 2; ++rep) {
    std::atomic<int> next{0};
    const double t0 = wall_now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        cbm::single_threaded_openmp();
        mc::Evaluator ev(study, b, d, stages);
        (void)ev.sections(0);  // kept factorisations built before the clock matters for the steady rate
        for (int id = next++; id < samples; id = next++) (void)ev.run(id);
      });
    for (auto& th : pool) th.join();
    best = std::min(best, wall_now() - t0);
  }
  std::printf(
      "throughput: %d samples, %d threads: %.2f s, %.3f s per sample (target 0.3 s on 2 cores), 1000 samples in %.1f min\n",
      samples, threads, best, best / samples, best / samples * 1000 / 60);
  return 0;
}

int main(int argc, char** argv) {
  return cbm::bench::guarded(argv[0], [&] { return bench_body(argc, argv); });
}
