// `cbm vibration AIRFRAME.yaml --hub-loads FLIGHT.json|LOADS.csv [--rpm RPM] [-o DIR]` (FORMATS.md
// section 12): the airframe's forced response to the rotor's hub loads (NASA TM 102794). Analysis in
// libdyn (cbm/dyn/airframe.hpp); here the options and the printing.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cbm/dyn/airframe.hpp"
#include "commands.hpp"
#include "rotor_options.hpp"

namespace cbm::cli {
namespace {

struct Options {
  std::string airframe, hub_loads, outdir = ".", flight;
  std::optional<double> rpm;
  std::vector<int> harmonics;
};

void print_modes(const dyn::AirframeModel& m, const dyn::VibrationResult& r) {
  int rigid = 0;
  for (bool b : r.modes.rigid) rigid += b ? 1 : 0;
  std::cout << fmt::format("{}: {} modes ({} rigid), rotor mass {:g} kg removed (the modes hold {:.6g} kg at the hub)\n", m.name,
                           m.modes(), rigid, m.rotor_mass_kg, r.modes.hub_apparent_mass_kg);
  std::cout << "  elastic modes [Hz] with the rotor -> without (damping):";
  int shown = 0;
  for (Eigen::Index j = 0; j < r.modes.freq_hz.size(); ++j) {
    if (r.modes.rigid[static_cast<std::size_t>(j)]) continue;
    std::cout << (shown++ % 5 == 0 ? "\n   " : "")
              << fmt::format(" {:>2}: {:6.2f} -> {:6.2f} ({:.3g});", r.modes.file_mode[static_cast<std::size_t>(j)],
                             r.freq_hz_with_rotor(j), r.modes.freq_hz(j), r.modes.damping(j));
  }
  std::cout << '\n';
}

}  // namespace

void print_vibration(const dyn::VibrationResult& r) {
  std::cout << fmt::format("  {:<16} {:>5} {:>10} {:>10} {:>10}   largest modal parts of z\n", "point", "n/rev", "x [g]", "y [g]",
                           "z [g]");
  for (const dyn::PointResponse& p : r.points)
    for (std::size_t k = 0; k < r.harmonics.size(); ++k) {
      const dyn::PointHarmonic& h = p.harmonics[k];
      std::vector<std::size_t> order(h.modal_g.size());
      for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
      std::sort(order.begin(), order.end(),
                [&](std::size_t a, std::size_t b) { return h.modal_g[a][2].amplitude() > h.modal_g[b][2].amplitude(); });
      std::string parts;
      for (std::size_t j = 0; j < std::min<std::size_t>(3, order.size()); ++j)
        parts += fmt::format(" mode {} {:.3g};", r.modes.file_mode[order[j]], h.modal_g[order[j]][2].amplitude());
      std::cout << fmt::format("  {:<16} {:>5} {:>10.4f} {:>10.4f} {:>10.4f}  {}\n", p.name, r.harmonics[k],
                               h.accel_g[0].amplitude(), h.accel_g[1].amplitude(), h.accel_g[2].amplitude(), parts);
    }
}

void add_vibration(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("vibration",
                                     "Airframe forced response to the rotor's hub loads (FORMATS.md section 12, NASA TM 102794)");
  cmd->add_option("airframe", opt->airframe, "airframe file: modes, damping, rotor mass, hub_to_airframe (FORMATS.md section 12)")
      ->required();
  cmd->add_option("--hub-loads", opt->hub_loads, "hub loads: a flight.json of `cbm flight` or a CSV of harmonics (hub frame)")
      ->required();
  cmd->add_option("--rpm", opt->rpm, "rotor speed [rev/min] (needed for a CSV; a flight.json gives its own)");
  cmd->add_option("--flight", opt->flight, "CSV with a flight column: the rows of this flight");
  cmd->add_option("--harmonics", opt->harmonics,
                  "harmonics to solve, e.g. 3,6 (default: a CSV's rows, a flight.json's N/rev multiples)")
      ->delimiter(',');
  add_output_dir_option(*cmd, opt->outdir, "vibration.json, vibration_accel.svg, vibration_phasors_<point>.svg");
  cmd->callback([opt] {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> warnings;
    const dyn::AirframeModel model = dyn::read_airframe(opt->airframe, &warnings);
    print_warnings(warnings);
    dyn::HubLoadsOptions lo;
    lo.rpm = opt->rpm;
    lo.flight = opt->flight;
    lo.harmonics = opt->harmonics;
    const dyn::HubLoads loads = dyn::read_hub_loads(opt->hub_loads, lo);
    const auto t1 = std::chrono::steady_clock::now();
    const dyn::VibrationResult r = dyn::airframe_response(model, loads);
    const auto t2 = std::chrono::steady_clock::now();
    const std::filesystem::path dir = make_output_dir(opt->outdir);
    dyn::write_vibration_json(r, dir / "vibration.json");
    const std::vector<std::filesystem::path> svgs = dyn::write_vibration_svgs(r, dir);
    print_modes(model, r);
    std::cout << fmt::format("hub loads {}{}: {:g} rpm, harmonics", opt->hub_loads,
                             opt->flight.empty() ? std::string() : " (flight " + opt->flight + ")", r.rpm);
    for (int n : r.harmonics) std::cout << ' ' << n;
    std::cout << "; accelerations (amplitudes, airframe frame):\n";
    print_vibration(r);
    const auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    std::cout << fmt::format("time: reading {:.4f} s, response {:.5f} s\n", secs(t0, t1), secs(t1, t2));
    std::cout << "wrote " << (dir / "vibration.json").string();
    for (const auto& f : svgs) std::cout << ", " << f.filename().string();
    std::cout << '\n';
  });
}

}  // namespace cbm::cli
