// The vortex-wake inflow in the UH-60A rotor analysis (issue 18 section 4 targets): layups/uh60a_rotor.yaml
// read and its sections solved once, its inflow replaced by `vortex_wake` (FORMATS.md section 7 defaults:
// free, 4 turns, 10 deg, core 0.1 chords), then with the project's thread pool on the machine's cores:
//  1. hover, free wake, at the flight block's weight coefficient (collective trimmed to CT = W / (rho pi R^2
//     (Omega R)^2)): target 5 s;
//  2. the 13-point hover collective sweep of the hover block, free wake: target 30 s;
//  3. the trimmed forward flight of the flight block (C8513-like, propulsive trim), free wake: target 60 s;
//  4. the same with the prescribed wake: target 10 s;
// each beside the file's own inflow (Peters-He) for the figures of docs/aeroelastic.md. Wall-clock times,
// problem sizes (stations, azimuths, wake markers) and the coupling's residuals are printed.
// Usage: bench_wake_rotor [ROTOR.yaml] [--quick] (--quick: cases 1 and 4 only).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "cbm/cbm/blade_analysis.hpp"
#include "cbm/core/threads.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/rotor/blade_dyn.hpp"
#include "cbm/rotor/rotor_io.hpp"
#include "bench_guard.hpp"

namespace {

using clock_type = std::chrono::steady_clock;
double secs(clock_type::time_point a, clock_type::time_point b) { return std::chrono::duration<double>(b - a).count(); }

void print_wake(const cbm::dyn::WakeCouplingReport& w) {
  std::printf(
      "    wake: %s, %d turns, %g deg: %d updates, inflow change %.2e, geometry %.2e R, trim %.2e, %s; "
      "wake updates %.2f s\n",
      w.geometry.free ? "free" : "prescribed", w.geometry.turns, w.geometry.azimuth_step_deg, w.iterations, w.inflow_change,
      w.geometry_residual, w.trim_residual, w.converged ? "converged" : "NOT converged", w.seconds);
}

void print_flight(const char* what, const cbm::dyn::FlightResult& f, double t) {
  std::printf(
      "  %-22s %6.2f s  %s  theta0 %.3f (0.75R %.3f) theta1c %.3f theta1s %.3f shaft %.3f deg, beta0 %.3f deg, "
      "power %.1f kW\n",
      what, t, f.converged ? "converged" : "NOT converged", f.theta0_deg, f.theta75_deg, f.theta1c_deg, f.theta1s_deg,
      f.shaft_deg, f.beta0_deg, f.perf.power_W / 1e3);
  std::printf("    %d/rev hub loads: Fx/T %.4f Fy/T %.4f Fz/T %.4f Mx/Q %.4f My/Q %.4f Mz/Q %.4f; %d azimuths, %zu stations\n",
              f.blades, f.vibratory[0], f.vibratory[1], f.vibratory[2], f.vibratory[3], f.vibratory[4], f.vibratory[5],
              f.time_points, f.disk.r.size());
  if (f.wake) print_wake(*f.wake);
}

}  // namespace

int bench_body(int argc, char** argv) {
  std::string file = std::string(CBM_SOURCE_DIR) + "/layups/uh60a_rotor.yaml";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else
      file = argv[i];
  }
  cbm::use_single_threaded_blas();
  cbm::AnalysedBlade blade;
  const auto t0 = clock_type::now();
  const cbm::RotorFile rf = cbm::rotor::read_rotor_file(file, cbm::sonata_station_source({.jobs = 2}, &blade));
  std::printf("%s (%.2f s); %d threads (cbm::default_jobs)\n", cbm::summary(blade).c_str(), secs(t0, clock_type::now()),
              cbm::default_jobs());
  if (!rf.aeroelastic || !rf.flight || !rf.hover) {
    std::fprintf(stderr, "%s: needs aero, flight and hover blocks\n", file.c_str());
    return 2;
  }
  const cbm::dyn::RotorModel& rotor = rf.rotor;
  const cbm::dyn::AeroelasticInputs& base = *rf.aeroelastic;
  cbm::dyn::AeroelasticInputs free_wake_in = base, prescribed_in = base;
  cbm::dyn::AeroelasticInputs& free_wake = free_wake_in;
  cbm::dyn::AeroelasticInputs& prescribed = prescribed_in;
  free_wake.aero.inflow.kind = prescribed.aero.inflow.kind = cbm::aero::InflowKind::VortexWake;
  prescribed.aero.wake.free = false;
  const double R = rotor.blade.radius, OR = rotor.nominal_rpm * 2 * std::numbers::pi / 60 * R;
  const double ct_w = rf.flight->trim.weight_N / (base.aero.air.density * std::numbers::pi * R * R * OR * OR);
  const double sigma = cbm::dyn::solidity(rotor, base.aero);

  // 1. Hover at the weight coefficient.
  cbm::dyn::HoverSpec at_weight;
  at_weight.ct = {ct_w};
  for (const auto* in : {&base, static_cast<const cbm::dyn::AeroelasticInputs*>(&free_wake)}) {
    const auto a = clock_type::now();
    const cbm::dyn::HoverResult h = cbm::dyn::analyse_hover(rotor, *in, at_weight);
    const double t = secs(a, clock_type::now());
    const cbm::dyn::HoverPoint& p = h.points.at(0);
    std::printf(
        "hover at CT %.5f (CT/sigma %.4f), %s: %.2f s, %s, 0.75R collective %.3f deg, CP %.3e, FM %.4f, coning %.3f deg\n", ct_w,
        ct_w / sigma, in == &base ? cbm::aero::to_string(base.aero.inflow.kind) : "free wake", t,
        p.converged ? "converged" : "NOT converged", p.theta75_deg, p.perf.CP, p.figure_of_merit, p.coning_deg);
    if (p.wake) print_wake(*p.wake);
  }
  // 2. The 13-point sweep.
  if (!quick)
    for (const auto* in : {&base, static_cast<const cbm::dyn::AeroelasticInputs*>(&free_wake)}) {
      const auto a = clock_type::now();
      const cbm::dyn::HoverResult h = cbm::dyn::analyse_hover(rotor, *in, *rf.hover);
      const double t = secs(a, clock_type::now());
      int ok = 0;
      for (const auto& p : h.points) ok += p.converged ? 1 : 0;
      std::printf("hover sweep, %zu collectives, %s: %.2f s, %d converged\n", h.points.size(),
                  in == &base ? cbm::aero::to_string(base.aero.inflow.kind) : "free wake", t, ok);
      std::printf("    %8s %9s %10s %7s\n", "th75", "CT/sigma", "CP/sigma", "FM");
      for (const auto& p : h.points)
        std::printf("    %8.3f %9.5f %10.6f %7.4f%s\n", p.theta75_deg, p.perf.CT / sigma, p.perf.CP / sigma, p.figure_of_merit,
                    p.converged ? "" : " (not converged)");
    }
  // 3, 4. Trimmed forward flight.
  std::printf("forward flight, %s trim:\n", cbm::dyn::to_string(rf.flight->trim.type));
  for (const auto* in : {&base, static_cast<const cbm::dyn::AeroelasticInputs*>(&prescribed),
                         static_cast<const cbm::dyn::AeroelasticInputs*>(&free_wake)}) {
    if (quick && in == &free_wake) continue;
    const auto a = clock_type::now();
    const cbm::dyn::FlightResult f = cbm::dyn::analyse_flight(rotor, *in, *rf.flight);
    print_flight(in == &base         ? cbm::aero::to_string(base.aero.inflow.kind)
                 : in == &prescribed ? "prescribed wake"
                                     : "free wake",
                 f, secs(a, clock_type::now()));
  }
  return 0;
}

int main(int argc, char** argv) {
  return cbm::bench::guarded(argv[0], [&] { return bench_body(argc, argv); });
}
