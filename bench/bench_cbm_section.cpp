// libcbm benchmark (issue 3): UH-60A-like 0.40R section (layups/uh60a_r040.yaml) at mesh_resolution
// 450: topology + mesh time (target <= 0.5 s) and topology + mesh + sectional solve (target <= 1 s).
// Median of repeated runs; prints the problem size.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "cbm/beam/analysis.hpp"
#include "cbm/core/threads.hpp"
#include "cbm/cbm/blade.hpp"
#include "cbm/cbm/layup.hpp"
#include "cbm/cbm/section_builder.hpp"
#include "bench_guard.hpp"

int bench_body(int argc, char** argv) {
  cbm::use_single_threaded_blas();  // as the CLI: one BLAS thread per solve, stations in parallel
  cbm::keep_freed_memory();
  const std::string path = argc > 1 ? argv[1] : std::string(CBM_SOURCE_DIR) + "/layups/uh60a_r040.yaml";
  const int reps = 7;
  using clock = std::chrono::steady_clock;
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  for (int res : {450, 1000}) {
    std::vector<double> mesh_s, total_s;
    cbm::MeshQuality q;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = clock::now();
      const cbm::SectionSpec spec = cbm::read_layup(path);
      cbm::MeshOptions o;
      o.mesh_resolution = res;
      const cbm::SectionModel m = cbm::build_section(spec, o);
      const auto t1 = clock::now();
      const cbm::SectionProperties p = cbm::analyse(m.mesh, path);
      const auto t2 = clock::now();
      mesh_s.push_back(std::chrono::duration<double>(t1 - t0).count());
      total_s.push_back(std::chrono::duration<double>(t2 - t0).count());
      q = m.quality;
    }
    std::printf("uh60a_r040 mesh_resolution %d: %d nodes, %d elements (%d quads, %d triangles), min angle %.1f deg\n", res,
                q.nodes, q.elements, q.quads, q.triangles, q.min_angle_deg);
    std::printf("  read + topology + mesh: %.3f s (median of %d; target at 450 <= 0.5 s)\n", median(mesh_s), reps);
    std::printf("  + sectional solve:      %.3f s (target at 450 <= 1 s)\n", median(total_s));
  }
  // The five-station UH-60A-like blade, stations shared between 1 or 2 threads (as cbm blade --jobs).
  const std::string blade_path = std::string(CBM_SOURCE_DIR) + "/layups/uh60a_blade.yaml";
  for (int jobs : {1, 2}) {
    std::vector<double> times;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = clock::now();
      const cbm::BladeSpec blade = cbm::read_blade(blade_path);
      std::vector<std::thread> pool;
      for (int j = 0; j < jobs; ++j)
        pool.emplace_back([&, j] {
          for (std::size_t i = j; i < blade.stations.size(); i += jobs) {
            const cbm::SectionModel m = cbm::build_section(blade.stations[i].section);
            cbm::analyse(m.mesh, blade_path);
          }
        });
      for (auto& th : pool) th.join();
      times.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    }
    std::printf("uh60a_blade: %zu stations mesh + solve with %d thread(s): %.3f s (median of 3; target with 2 <= 3 s)\n",
                cbm::read_blade(blade_path).stations.size(), jobs, median(times));
  }
  return 0;
}

int main(int argc, char** argv) {
  return cbm::bench::guarded(argv[0], [&] { return bench_body(argc, argv); });
}
