// Aeroelastic UH-60A benchmark (issue 8 targets): layups/uh60a_rotor.yaml read and its five SONATA
// sections meshed and solved once; then, on one core, (1) the trimmed forward flight of its flight
// block (propulsive trim, Peters-He 4 harmonics, 40 beam elements, the default modes and harmonics,
// two linearisation updates; target 1 s) and (2) its 13-point hover collective sweep (target 1 s); and
// (3) the whole `cbm flight` process, sections included (target 5 s); (4) the flight with the file's
// unsteady model off (quasi-steady) for comparison (issue 17: Leishman-Beddoes flight target 1 s) and
// (5) its manoeuvre block (target 10 s); (6) the flight with four different blades (blade_differences,
// target 4x the identical blades'); (7) the flight coupled to a 20-mode airframe (`--coupled`, target 2x the
// uncoupled time; the SA349/2 SAMCEF model stands in for an airframe of that size: no UH-60A airframe
// model is in the repository, and the solve's cost depends on the modes, not on whose they are). Wall-clock times, best of 3 (the
// machine is shared), with problem sizes. Usage: bench_aero_uh60a [ROTOR.yaml].
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cbm/core/threads.hpp"
#include "cbm/dyn/airframe.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/manoeuvre.hpp"
#include "cbm/rotor/rotor_io.hpp"
#include "cbm/cbm/blade_analysis.hpp"
#include "cbm/rotor/blade_dyn.hpp"
#include "bench_guard.hpp"

int bench_body(int argc, char** argv) {
  using clock = std::chrono::steady_clock;
  auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  const std::string file = argc > 1 ? argv[1] : std::string(CBM_SOURCE_DIR) + "/layups/uh60a_rotor.yaml";
  cbm::use_single_threaded_blas();
  cbm::AnalysedBlade blade;
  const auto t0 = clock::now();
  const cbm::RotorFile rf = cbm::rotor::read_rotor_file(file, cbm::sonata_station_source({.jobs = 2}, &blade));
  const cbm::dyn::RotorModel& rotor = rf.rotor;
  const auto t1 = clock::now();
  std::printf("%s (%.2f s)\n", cbm::summary(blade).c_str(), secs(t0, t1));
  if (!rf.aeroelastic || !rf.flight || !rf.hover) {
    std::fprintf(stderr, "%s: needs aero, flight and hover blocks\n", file.c_str());
    return 2;
  }
  double best_flight = 1e30, best_hover = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const auto a = clock::now();
    const cbm::dyn::FlightResult f = cbm::dyn::analyse_flight(rotor, *rf.aeroelastic, *rf.flight);
    const auto b = clock::now();
    const cbm::dyn::HoverResult h = cbm::dyn::analyse_hover(rotor, *rf.aeroelastic, *rf.hover);
    const auto c = clock::now();
    if (rep == 0) {
      std::printf(
          "flight: mu %.3f, trim %s %s in %d Newton steps, %d harmonics, %d azimuths, %zu modes, %d inflow states, "
          "unsteady %s (%d delta-airloads solutions)\n",
          f.mu, cbm::dyn::to_string(f.trim_type), f.converged ? "converged" : "NOT converged", f.iterations, f.harmonics,
          f.time_points, f.modes.size(), f.inflow_states, cbm::aero::to_string(f.unsteady).c_str(), f.unsteady_iterations);
      std::printf("hover: %zu collectives\n", h.points.size());
    }
    std::printf("run %d: trimmed flight %.3f s, hover sweep %.3f s\n", rep + 1, secs(a, b), secs(b, c));
    best_flight = std::min(best_flight, secs(a, b));
    best_hover = std::min(best_hover, secs(b, c));
  }
  // Quasi-steady for comparison, and the manoeuvre.
  cbm::dyn::AeroelasticInputs qs = *rf.aeroelastic;
  qs.aero.lifting_line.unsteady = cbm::aero::UnsteadyModel::QuasiSteady;
  double best_qs = 1e30, best_man = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const auto a = clock::now();
    (void)cbm::dyn::analyse_flight(rotor, qs, *rf.flight);
    best_qs = std::min(best_qs, secs(a, clock::now()));
  }
  if (rf.manoeuvre) {
    for (int rep = 0; rep < 2; ++rep) {
      const auto a = clock::now();
      const cbm::dyn::ManoeuvreResult m = cbm::dyn::analyse_manoeuvre(rotor, *rf.aeroelastic, *rf.flight, *rf.manoeuvre);
      const double t = secs(a, clock::now());
      if (rep == 0)
        std::printf("manoeuvre: %.2f s of flight, %d steps after a %d-revolution lead-in, %d blades, %zu modes: %.3f s\n",
                    rf.manoeuvre->duration_s, m.steps, m.lead_in_revolutions, rotor.blades, m.trim.modes.size(), t);
      best_man = std::min(best_man, t);
    }
  }
  // Four different blades (issue 19: at most 4x the identical-blade time): the file's blade with
  // scales and pitch offsets on every blade, quasi-steady and with the file's model.
  double best_dis_qs = 1e30, best_dis = 1e30;
  {
    cbm::dyn::RotorModel dis = rotor;
    dis.differences = {{1, 1.02, 0.97, 0.0, {}}, {2, 1.0, 1.0, 0.2, {}}, {3, 0.99, 1.03, -0.1, {}}, {4, 1.01, 1.0, 0.0, {}}};
    for (int rep = 0; rep < 2; ++rep) {
      auto a = clock::now();
      (void)cbm::dyn::analyse_flight(dis, qs, *rf.flight);
      best_dis_qs = std::min(best_dis_qs, secs(a, clock::now()));
      a = clock::now();
      (void)cbm::dyn::analyse_flight(dis, *rf.aeroelastic, *rf.flight);
      best_dis = std::min(best_dis, secs(a, clock::now()));
    }
    std::printf("four different blades: trimmed flight quasi-steady %.3f s (%.1fx the identical blades'), %s %.3f s (%.1fx)\n",
                best_dis_qs, best_dis_qs / best_qs, cbm::aero::to_string(rf.aeroelastic->aero.lifting_line.unsteady).c_str(),
                best_dis, best_dis / best_flight);
  }
  // Coupled to an airframe (issue 19: at most 2x the uncoupled time).
  {
    cbm::dyn::AeroelasticInputs cq = qs, cu = *rf.aeroelastic;
    const auto af = std::make_shared<const cbm::dyn::AirframeModel>(
        cbm::dyn::read_airframe(std::string(CBM_SOURCE_DIR) + "/examples/airframes/sa349_samcef.yaml"));
    cq.airframe = cu.airframe = af;
    cbm::dyn::AeroelasticOptions o;
    o.coupled = true;
    double best_cq = 1e30, best_cu = 1e30;
    cbm::dyn::FlightResult f;
    for (int rep = 0; rep < 2; ++rep) {
      auto a = clock::now();
      f = cbm::dyn::analyse_flight(rotor, cq, *rf.flight, o);
      best_cq = std::min(best_cq, secs(a, clock::now()));
      a = clock::now();
      (void)cbm::dyn::analyse_flight(rotor, cu, *rf.flight, o);
      best_cu = std::min(best_cu, secs(a, clock::now()));
    }
    std::printf(
        "coupled to %d airframe modes (%s): trimmed flight quasi-steady %.3f s (%.1fx the uncoupled), %s %.3f s (%.1fx)\n",
        af->modes(), f.converged ? "converged" : "NOT converged", best_cq, best_cq / best_qs,
        cbm::aero::to_string(rf.aeroelastic->aero.lifting_line.unsteady).c_str(), best_cu, best_cu / best_flight);
  }
  // The whole command, as a user runs it.
  double best_cmd = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const auto a = clock::now();
    const std::string cmd = std::string(CBM_EXE) + " flight " + file + " -o /tmp/bench_aero_uh60a > /dev/null";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "cbm flight failed\n");
      return 1;
    }
    best_cmd = std::min(best_cmd, secs(a, clock::now()));
  }
  std::printf(
      "best of 3: trimmed flight %.3f s (target 1 s, one core; quasi-steady %.3f s), hover sweep %.3f s (target 1 s), "
      "whole cbm flight %.3f s (target 5 s), manoeuvre %.3f s (target 10 s)\n",
      best_flight, best_qs, best_hover, best_cmd, rf.manoeuvre ? best_man : 0.0);
  return best_flight <= 1.0 && best_hover <= 1.0 && best_cmd <= 5.0 && (!rf.manoeuvre || best_man <= 10.0) ? 0 : 1;
}

int main(int argc, char** argv) {
  return cbm::bench::guarded(argv[0], [&] { return bench_body(argc, argv); });
}
