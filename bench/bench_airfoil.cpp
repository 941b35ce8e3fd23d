// Unsteady airfoil models (issue 17 part 1): the cost of one UnsteadyAirfoil::step() in ns for each
// model on the built-in NACA 0012, the C81 table tests/aero/data/naca0012.c81 and two airfoils blended
// in r, in attached flow and through dynamic stall; a rotor's worth of it (80 stations x 360 steps a
// revolution, Mach varying over the revolution); the construction of one station's model; the
// periodic response of a station; and `cbm airfoil` (run_pitching_airfoil, 720 steps a cycle) per cycle,
// with the whole process when the cbm binary is at hand. Best of repeated runs (the machine is shared).
// Usage: bench_airfoil [REPEATS]   (default 7)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "cbm/aero/airfoil_run.hpp"
#include "cbm/aero/unsteady.hpp"

namespace {

using namespace cbm::aero;
using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi, kDeg = kPi / 180.0;
constexpr double kSound = 340.3;  // [m/s]
constexpr double kChord = 0.53;   // [m]

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

template <class F>
double best_of(int repeats, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds(t0, Clock::now()));
  }
  return best;
}

/// Inputs of a section pitching mean + amplitude sin at reduced frequency k, Mach M: n samples a cycle.
std::vector<SectionInput> pitching(double mean_deg, double amp_deg, double k, double mach, int n) {
  const double V = mach * kSound, w = 2.0 * k * V / kChord;
  std::vector<SectionInput> in;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi / w * i / n;
    const double q = amp_deg * kDeg * w * std::cos(w * t) * kChord / V;
    in.push_back({(mean_deg + amp_deg * std::sin(w * t)) * kDeg + 0.5 * q, q, V, mach});
  }
  return in;
}

volatile double sink = 0.0;  // keeps the results alive

/// ns per step() over `cycles` cycles of the inputs.
double ns_per_step(const UnsteadyAirfoil& a, const std::vector<SectionInput>& in, double dt, int cycles, int repeats) {
  const double t = best_of(repeats, [&] {
    UnsteadyState s = a.initial(in[0]);
    double acc = 0.0;
    for (int c = 0; c < cycles; ++c)
      for (std::size_t i = 1; i <= in.size(); ++i) acc += a.step(s, in[i % in.size()], dt).cn;
    sink = acc;
  });
  return 1e9 * t / (static_cast<double>(cycles) * static_cast<double>(in.size()));
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
  if (repeats < 1) {
    std::fprintf(stderr, "bench_airfoil: error: the argument is the number of repeats (a whole number >= 1), not '%s'\n",
                 argv[1]);
    return 2;
  }
  const std::filesystem::path table_file = std::filesystem::path(CBM_SOURCE_DIR) / "tests/aero/data/naca0012.c81";
  const C81Table table = read_c81(table_file);
  AirfoilDistribution blend;
  blend.r = {0.0, 1.0};
  blend.models = {Naca0012Model{}, table};
  struct Airfoil {
    const char* name;
    AirfoilDistribution d;
  };
  const Airfoil airfoils[] = {{"naca0012 built-in", AirfoilDistribution{{0.0}, {Naca0012Model{}}}},
                              {"naca0012.c81", AirfoilDistribution{{0.0}, {table}}},
                              {"blend of the two (r 0.5)", blend}};
  struct Flow {
    const char* name;
    double mean, amp;
  };
  const Flow flows[] = {{"attached 2 + 4 sin", 2.0, 4.0}, {"dynamic stall 10 + 10 sin", 10.0, 10.0}};
  const int n = 360, cycles = 20;
  const double M = 0.3, V = M * kSound, k = 0.1, period = 2.0 * kPi / (2.0 * k * V / kChord);

  std::printf("UnsteadyAirfoil::step(), M 0.3, k 0.1, %d steps a cycle, %d cycles (best of %d) [ns a step]\n", n, cycles,
              repeats);
  std::printf("  %-26s %-26s %12s %12s %16s\n", "airfoil", "flow", "quasi_steady", "theodorsen", "leishman_beddoes");
  for (const Airfoil& a : airfoils) {
    const std::vector<DynamicStallTable> constants(a.d.models.size(), naca0012_dynamic_stall());
    for (const Flow& f : flows) {
      const std::vector<SectionInput> in = pitching(f.mean, f.amp, k, M, n);
      double ns[3];
      int i = 0;
      for (UnsteadyModel m : {UnsteadyModel::QuasiSteady, UnsteadyModel::Theodorsen, UnsteadyModel::LeishmanBeddoes})
        ns[i++] = ns_per_step(UnsteadyAirfoil(m, a.d, 0.5, constants, kChord, kSound), in, period / n, cycles, repeats);
      std::printf("  %-26s %-26s %12.0f %12.0f %16.0f\n", a.name, f.name, ns[0], ns[1], ns[2]);
    }
  }

  // A rotor's revolution: 80 stations from 0.2 R to R of a 8.18 m blade at 27 rad/s in forward flight
  // (mu 0.3): speed and Mach vary with azimuth, pitch 8 - 6 sin(psi) deg (a retreating-side stall).
  {
    const int stations = 80, azimuths = 360;
    const double omega = 27.0, R = 8.18, mu = 0.3;
    std::vector<UnsteadyAirfoil> models;
    const auto t0 = Clock::now();
    for (int j = 0; j < stations; ++j)
      models.emplace_back(UnsteadyModel::LeishmanBeddoes, Naca0012Model{}, naca0012_dynamic_stall(), kChord, kSound);
    const double build = seconds(t0, Clock::now());
    std::vector<std::vector<SectionInput>> in(static_cast<std::size_t>(stations));
    for (int j = 0; j < stations; ++j) {
      const double r = R * (0.2 + 0.8 * (j + 0.5) / stations);
      for (int i = 0; i < azimuths; ++i) {
        const double psi = 2.0 * kPi * i / azimuths;
        const double V = std::abs(omega * r + mu * omega * R * std::sin(psi));
        const double theta = (8.0 - 6.0 * std::sin(psi)) * kDeg, theta_dot = -6.0 * kDeg * omega * std::cos(psi);
        in[static_cast<std::size_t>(j)].push_back({theta, theta_dot * kChord / std::max(V, 1.0), V, V / kSound});
      }
    }
    const double dt = 2.0 * kPi / omega / azimuths;
    const double t = best_of(repeats, [&] {
      double acc = 0.0;
      for (int j = 0; j < stations; ++j) {
        const UnsteadyAirfoil& a = models[static_cast<std::size_t>(j)];
        const std::vector<SectionInput>& s = in[static_cast<std::size_t>(j)];
        UnsteadyState st = a.initial(s[0]);
        for (int i = 1; i <= azimuths; ++i) acc += a.step(st, s[static_cast<std::size_t>(i % azimuths)], dt).cn;
      }
      sink = acc;
    });
    std::printf(
        "rotor revolution, leishman_beddoes on the built-in NACA 0012: %d stations x %d steps = %d steps in %.2f ms "
        "(%.0f ns a step); %d station models built in %.2f ms (%.0f us each)\n",
        stations, azimuths, stations * azimuths, 1e3 * t, 1e9 * t / (stations * azimuths), stations, 1e3 * build,
        1e6 * build / stations);
    int cycles_used = 0;
    const double tp = best_of(repeats, [&] {
      const PeriodicResponse r = periodic_response(models[40], in[40], 2.0 * kPi / omega, PeriodicSettings{});
      cycles_used = r.cycles;
    });
    std::printf("periodic response of one station (r 0.6 R, %d azimuths): %d revolutions, %.3f ms\n", azimuths, cycles_used,
                1e3 * tp);
  }

  // cbm airfoil: the VALIDATION.md F case, 720 steps a cycle, marched until periodic.
  {
    PitchingAirfoilSpec spec;
    AirfoilRun run;
    const double t = best_of(repeats, [&] { run = run_pitching_airfoil(spec); });
    std::printf(
        "run_pitching_airfoil (cbm airfoil naca0012 --mach 0.3 --alpha 10:10 --k 0.1): %d cycles of %d steps, %.2f ms "
        "in all, march %.3f ms a cycle\n",
        run.cycles, spec.steps_per_cycle, 1e3 * t, 1e3 * run.seconds / run.cycles);
#ifdef CBM_EXE
    const std::string out = (std::filesystem::temp_directory_path() / "cbm_bench_airfoil").string();
    const std::string cmd =
        std::string(CBM_EXE) + " airfoil naca0012 --mach 0.3 --alpha 10:10 --k 0.1 -o " + out + " > /dev/null";
    const double tc = best_of(repeats, [&] {
      if (std::system(cmd.c_str()) != 0) std::printf("  cbm airfoil failed\n");
    });
    std::printf("cbm airfoil as a whole process (json and svg written): %.1f ms\n", 1e3 * tc);
    std::filesystem::remove_all(out);
#endif
  }
  return 0;
}
