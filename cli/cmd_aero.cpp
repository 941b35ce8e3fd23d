// `cbm hover ROTOR.yaml` and `cbm flight ROTOR.yaml` (FORMATS.md section 7): the aeroelastic response
// of the rotor file's blade in hover (collective sweep or thrust targets) and in one trimmed forward-
// flight condition. Analysis in libdyn (cbm/dyn/aeroelastic.hpp); here the options and the printing.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/rotor/aero_outputs.hpp"
#include "cbm/rotor/flight_strength.hpp"
#include "cbm/rotor/rotor_analysis.hpp"
#include "cbm/error.hpp"
#include "commands.hpp"
#include "rotor_options.hpp"

namespace cbm::cli {
namespace {

struct AeroOptions : RotorOptions {
  int harmonics = 0;
  int relinearisations = 2;
  std::string method = "harmonic_balance";
};

void add_aero_options(CLI::App& cmd, AeroOptions& o, const std::string& outputs) {
  add_rotor_options(cmd, o, outputs, "rotating modes kept (default: hinge modes + 5 bending + 3 torsion)");
  cmd.add_option("--harmonics", o.harmonics, "harmonics of the blade response (default 2N + 2)")->check(CLI::Range(1, 60));
  cmd.add_option("--relinearisations", o.relinearisations,
                 "updates of the linearisation point (mean aerodynamic loads, collective); 0: the in-vacuo steady state")
      ->check(CLI::Range(0, 10));
}

dyn::AeroelasticOptions analysis_options(const AeroOptions& o) {
  dyn::AeroelasticOptions a;
  a.elements = o.elements;
  a.modes = o.modes;
  a.harmonics = o.harmonics;
  a.relinearisations = o.relinearisations;
  a.method = o.method == "time_marching" ? dyn::PeriodicMethod::TimeMarching : dyn::PeriodicMethod::HarmonicBalance;
  return a;
}

std::filesystem::path output_dir(const std::string& d) { return make_output_dir(d); }

/// "DEG" or "FROM:TO:STEPS".
std::vector<double> parse_sweep(const std::string& s, const char* option) {
  std::vector<double> v;
  std::stringstream is(s);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(is, part, ':')) parts.push_back(part);
  try {
    if (parts.size() == 1) return {std::stod(parts[0])};
    if (parts.size() == 3) {
      const double a = std::stod(parts[0]), b = std::stod(parts[1]);
      const int n = std::stoi(parts[2]);
      if (n < 1 || (n > 1 && !(b > a))) throw std::invalid_argument(s);
      for (int i = 0; i < n; ++i) v.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
      return v;
    }
  } catch (const std::exception&) {
  }
  throw InputError("", option, fmt::format("'{}' is not a number or FROM:TO:STEPS", s));
}

}  // namespace

void add_hover(CLI::App& app) {
  struct Options : AeroOptions {
    std::string collective;
    std::vector<double> ct;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("hover", "Aeroelastic hover: collective sweep or thrust targets (FORMATS.md section 7)");
  add_aero_options(*cmd, *opt, "hover.json, hover_*.svg");
  cmd->add_option("--collective", opt->collective, "collective theta0 [deg]: DEG or FROM:TO:STEPS (overrides the rotor file)");
  cmd->add_option("--ct", opt->ct, "thrust coefficient target(s), collective trimmed (overrides the rotor file)");
  cmd->callback([opt] {
    const auto t0 = std::chrono::steady_clock::now();
    const Progress::Run progress_run = opt->progress.start();
    const RotorAnalysis ra = read_rotor_with_sections(*opt);
    const dyn::RotorModel& rotor = ra.rotor;
    const AnalysedBlade& sections = ra.sections;
    aeroelastic_inputs(ra, "hover");  // the missing block said before the options are looked at
    if (!opt->collective.empty() && !opt->ct.empty()) throw InputError("", "--collective, --ct", "give one of them");
    dyn::HoverSpec spec;
    if (!opt->collective.empty())
      spec.collective_deg = parse_sweep(opt->collective, "--collective");
    else if (!opt->ct.empty())
      spec.ct = opt->ct;
    else if (ra.hover)
      spec = *ra.hover;
    else
      throw InputError(opt->input, "hover", "missing (give a hover block, --collective or --ct)");
    for (double c : spec.ct)
      if (!(c > 0)) throw InputError("", "--ct", "thrust coefficients must be positive");
    const auto t1 = std::chrono::steady_clock::now();
    opt->progress.stage(fmt::format("hover: solving {} points", spec.ct.empty() ? spec.collective_deg.size() : spec.ct.size()));
    const dyn::HoverResult h = analyse_hover(ra, spec, analysis_options(*opt));
    const std::filesystem::path dir = output_dir(opt->outdir);
    write_hover_outputs(ra, h, dir);
    // vortex_wake inflow: the wake of the last point of the sweep.
    const dyn::HoverPoint* wp = !h.points.empty() && h.points.back().wake ? &h.points.back() : nullptr;
    if (wp)
      dyn::write_wake_files(
          *wp->wake, dir,
          fmt::format("{}: hover wake, collective {:.2f} deg, CT {:.5f}", rotor.name, wp->collective_deg, wp->perf.CT));
    std::cout << fmt::format("{}: hover, {} blades, {:g} rpm, solidity {:.4f}\n", rotor.name, rotor.blades, rotor.nominal_rpm,
                             h.solidity);
    std::cout << fmt::format("  {:>8} {:>8} {:>9} {:>10} {:>7} {:>8} {:>9} {:>9} {:>10}\n", "theta0", "th75", "CT", "CP", "FM",
                             "lambda", "coning", "tip flap", "converged");
    int bad = 0;
    for (const dyn::HoverPoint& p : h.points) {
      std::cout << fmt::format("  {:8.3f} {:8.3f} {:9.6f} {:10.7f} {:7.4f} {:8.5f} {:9.3f} {:9.4f} {:>10}\n", p.collective_deg,
                               p.theta75_deg, p.perf.CT, p.perf.CP, p.figure_of_merit, p.perf.inflow_ratio, p.coning_deg,
                               p.tip_flap_m, p.converged ? "yes" : "NO");
      bad += p.converged ? 0 : 1;
    }
    const auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    if (const std::string s = summary(sections); !s.empty()) std::cout << s << '\n';
    std::cout << fmt::format("time: rotor file and sections {:.2f} s, hover {:.2f} s ({} points)\n", secs(t0, t1), h.seconds,
                             h.points.size());
    if (wp)
      std::cout << fmt::format(
          "  wake: {} free {}, {} turns, {:g} deg; last point: {} updates, inflow change {:.2g}, geometry {:.2g} R, {}\n",
          "vortex_wake", wp->wake->geometry.free, wp->wake->geometry.turns, wp->wake->geometry.azimuth_step_deg,
          wp->wake->iterations, wp->wake->inflow_change, wp->wake->geometry_residual,
          wp->wake->converged ? "converged" : "NOT converged");
    std::cout << "wrote " << (dir / "hover.json").string()
              << ", hover.csv, hover_ct_cp.svg, hover_figure_of_merit.svg, hover_spanwise.svg"
              << (wp ? ", wake.json, wake_geometry.svg" : "") << '\n';
    if (bad)
      throw NumericalError(fmt::format("{}: hover: {} of {} points did not converge (see converged in hover.json)", opt->input,
                                       bad, h.points.size()));
  });
}

void add_flight(CLI::App& app) {
  struct Options : AeroOptions {
    double mu = NAN, shaft = NAN, ct = NAN;
    bool strength = false;
    bool coupled = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "flight", "Aeroelastic forward flight: trim, periodic response, blade and hub loads (FORMATS.md section 7)");
  add_aero_options(*cmd, *opt, "flight.json, flight_*.svg");
  cmd->add_option("--mu", opt->mu, "advance ratio (overrides the rotor file's flight block)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--shaft", opt->shaft, "shaft angle alpha_s [deg], positive nose up (overrides)")->check(finite_number());
  cmd->add_option("--ct", opt->ct, "thrust coefficient target of a wind_tunnel or moments trim (overrides)")
      ->check(finite_number());
  cmd->add_option("--method", opt->method,
                  "periodic solution: harmonic_balance (default) or time_marching (the check; trim none)")
      ->check(CLI::IsMember({"harmonic_balance", "time_marching"}));
  cmd->add_flag("--coupled", opt->coupled,
                "solve the hub's motion with the rotor on the rotor file's airframe (FORMATS.md section 12): "
                "vibration.json, vibration_*.svg beside flight.json");
  cmd->add_flag("--strength", opt->strength,
                "ply strength at the analysed SONATA sections over the revolution (<section>_strength.json/.csv/.svg, "
                "blade_strength.json, spanwise_strength.svg)");
  cmd->callback([opt] {
    const auto t0 = std::chrono::steady_clock::now();
    const Progress::Run progress_run = opt->progress.start();
    const RotorAnalysis ra = read_rotor_with_sections(*opt);
    const dyn::RotorModel& rotor = ra.rotor;
    const AnalysedBlade& sections = ra.sections;
    const dyn::AeroelasticInputs& in = aeroelastic_inputs(ra, "flight");
    if (!ra.flight) throw InputError(opt->input, "flight", "missing (flight condition and trim)");
    dyn::FlightSpec spec = *ra.flight;
    if (!std::isnan(opt->mu)) spec.mu = opt->mu, spec.speed.reset();
    if (!std::isnan(opt->shaft)) spec.shaft_deg = opt->shaft;
    if (!std::isnan(opt->ct)) {
      if (spec.trim.type != dyn::TrimType::WindTunnel && spec.trim.type != dyn::TrimType::Moments)
        throw InputError(opt->input, "--ct",
                         fmt::format("the trim type {} has no thrust target", dyn::to_string(spec.trim.type)));
      if (!(opt->ct > 0)) throw InputError("", "--ct", "must be positive");
      spec.trim.ct = opt->ct;
    }
    dyn::AeroelasticOptions options = analysis_options(*opt);
    if (opt->strength) options.section_load_stations = flight_strength_stations(rotor, sections, opt->input);
    options.coupled = opt->coupled;
    if (opt->coupled && !in.airframe)
      throw InputError(opt->input, "airframe", "--coupled needs the rotor file's `airframe: FILE.yaml` (FORMATS.md section 12)");
    const auto t1 = std::chrono::steady_clock::now();
    opt->progress.stage("flight: trimming and solving the periodic response");
    const dyn::FlightResult f = analyse_flight(ra, spec, options);
    const std::filesystem::path dir = output_dir(opt->outdir);
    write_flight_outputs(ra, f, dir);
    if (f.wake) dyn::write_wake_files(*f.wake, dir, fmt::format("{}: flight wake, mu {:.3f}", rotor.name, f.mu));
    std::cout << fmt::format("{}: forward flight, mu {:.4f} (V {:.1f} m/s), shaft {:.3f} deg, trim {}: {}\n", rotor.name, f.mu,
                             f.speed_mps, f.shaft_deg, dyn::to_string(f.trim_type),
                             f.converged ? fmt::format("converged in {} iterations", f.iterations)
                                         : fmt::format("NOT converged (trim residual {:.3g})", f.trim_residual));
    std::cout << fmt::format("  controls: theta0 {:.4f} deg (0.75R {:.4f}), theta1c {:.4f} deg, theta1s {:.4f} deg\n",
                             f.theta0_deg, f.theta75_deg, f.theta1c_deg, f.theta1s_deg);
    std::cout << fmt::format("  CT {:.6f} (CT/sigma {:.4f}), CP {:.7f}, thrust {:.5g} N, power {:.5g} W, inflow ratio {:.5f}\n",
                             f.perf.CT, f.perf.CT / dyn::solidity(rotor, in.aero), f.perf.CP, f.perf.thrust_N, f.perf.power_W,
                             f.perf.inflow_ratio);
    std::cout << fmt::format("  tip-path plane: beta0 {:.3f} deg, beta1c {:.4f} deg, beta1s {:.4f} deg\n", f.beta0_deg,
                             f.beta1c_deg, f.beta1s_deg);
    std::cout << fmt::format("  {}/rev hub loads: Fx/T {:.5f}, Fy/T {:.5f}, Fz/T {:.5f}, Mx/Q {:.5f}, My/Q {:.5f}, Mz/Q {:.5f}\n",
                             f.blades, f.vibratory[0], f.vibratory[1], f.vibratory[2], f.vibratory[3], f.vibratory[4],
                             f.vibratory[5]);
    if (!f.pitch_link_moment_Nm.empty()) {
      const auto [plo, phi] = std::minmax_element(f.pitch_link_moment_Nm.begin(), f.pitch_link_moment_Nm.end());
      std::cout << fmt::format("  pitch link (blade 1): moment {:.5g} .. {:.5g} N m (nose up on the blade)\n", *plo, *phi);
    }
    if (!f.tracking_tip_flap_m.empty()) {
      std::cout << fmt::format("  track (blade_differences): mean tip flap {:.4f} m per blade, split {:.4f} m\n",
                               fmt::join(f.tracking_tip_flap_m, ", "), dyn::track(f).split_m);
    }
    print_warnings(f.warnings);
    if (f.vibration) {
      std::cout << fmt::format("  airframe {} (coupled; the blades' {:.1f} kg out of its modes), accelerations:\n",
                               f.vibration->airframe, f.vibration->rotor_mass_kg);
      print_vibration(*f.vibration);
    }
    std::cout << "  modes:";
    for (const dyn::ModeSummary& m : f.modes)
      std::cout << fmt::format(" {} {} {:.2f}/rev;", dyn::to_string(m.kind), m.order, m.per_rev);
    std::cout << '\n';
    const auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    if (const std::string s = summary(sections); !s.empty()) std::cout << s << '\n';
    std::cout << fmt::format(
        "time: rotor file and sections {:.2f} s, flight {:.2f} s ({} harmonics, {} azimuths, {} inflow states)\n", secs(t0, t1),
        f.seconds, f.harmonics, f.time_points, f.inflow_states);
    if (f.wake)
      std::cout << fmt::format(
          "  wake: free {}, {} turns, {:g} deg: {} updates, inflow change {:.2g}, geometry {:.2g} R, {} ({:.2f} s)\n",
          f.wake->geometry.free, f.wake->geometry.turns, f.wake->geometry.azimuth_step_deg, f.wake->iterations,
          f.wake->inflow_change, f.wake->geometry_residual, f.wake->converged ? "converged" : "NOT converged", f.wake->seconds);
    std::cout << "wrote " << (dir / "flight.json").string()
              << ", flight_airloads.csv, flight_tip_response.svg, flight_section_loads.svg, flight_hub_loads.svg, "
              << (f.tracking_tip_flap_m.empty() ? "" : "flight_tracking.svg, ") << "flight_disk_alpha.svg, flight_disk_m2cn.svg"
              << (f.wake ? ", wake.json, wake_geometry.svg" : "") << (f.vibration ? ", vibration.json, vibration_*.svg" : "")
              << '\n';
    if (opt->strength && f.converged) {
      const auto t2 = std::chrono::steady_clock::now();
      opt->progress.stage("flight: ply strength over the revolution");
      const BladeStrength bs = write_flight_strength(rotor, sections, f, dir, opt->jobs);
      print_warnings(bs.warnings);
      std::cout << flight_strength_summary(bs) << '\n';
      std::cout << fmt::format("time: strength {:.2f} s ({} stations x {} azimuths)\n",
                               secs(t2, std::chrono::steady_clock::now()), bs.stations.size(), f.psi_deg.size());
      std::cout << "wrote " << (dir / "blade_strength.json").string()
                << ", spanwise_strength.svg, <section>_strength.json/.csv/.svg\n";
    }
    if (!f.converged)
      throw NumericalError(
          fmt::format("{}: flight: trim {} did not converge (trim residual {:.3g}, residual {:.3g}); flight.json has "
                      "converged: false",
                      opt->input, dyn::to_string(f.trim_type), f.trim_residual, f.residual));
  });
}

}  // namespace cbm::cli
