// `cbm modes ROTOR.yaml -o DIR [--rpm RPM]`: natural frequencies and mode shapes at one rotor speed
// (the nominal one unless --rpm), written as modes.json (FORMATS.md section 5), modes.csv,
// mode_shapes.csv and mode_shapes.svg.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cbm/rotor/input_checks.hpp"
#include "cbm/rotor/rotor_analysis.hpp"
#include "cbm/error.hpp"
#include "commands.hpp"
#include "rotor_options.hpp"

namespace cbm::cli {

void add_modes(CLI::App& app) {
  struct Options : RotorOptions {
    double rpm_value = 0.0;
    CLI::Option* rpm_option = nullptr;  // not given: the rotor file's nominal speed
    std::optional<double> rpm() const { return rpm_option && *rpm_option ? std::optional(rpm_value) : std::nullopt; }
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("modes", "Natural frequencies and mode shapes at the nominal (or a given) rotor speed");
  add_rotor_options(*cmd, *opt, "modes.json, modes.csv, mode_shapes.csv, mode_shapes.svg",
                    "number of modes, at least 1 (default: the rotor file's fanplot.modes)");
  opt->rpm_option = cmd->add_option("--rpm", opt->rpm_value, "rotor speed [rev/min] (default: the rotor file's speed.rpm)");
  // --rpm is checked as Rotor.modes(rpm=) checks it (check_rpm: finite, >= 0).
  cmd->callback([opt] {
    const auto t0 = std::chrono::steady_clock::now();
    const Progress::Run progress_run = opt->progress.start();
    if (opt->rpm()) check_rpm(*opt->rpm(), "--rpm");  // before the rotor file's sections are solved
    const RotorAnalysis ra = read_rotor_with_sections(*opt);
    const dyn::RotorModel& rotor = ra.rotor;
    const auto t1 = std::chrono::steady_clock::now();
    const std::filesystem::path dir = make_output_dir(opt->outdir);
    RotorModesOptions mo = opt->modes_options();
    mo.rpm_item = "--rpm";
    opt->progress.stage("modes: steady state and eigen solution");
    const ModesAnalysis ma = analyse_modes(rotor, opt->rpm(), mo);
    print_warnings(ma.warnings);
    const dyn::Modes& modes = ma.modes;
    write_modes_outputs(rotor, ma, dir);
    std::cout << fmt::format("{} at {:g} rpm ({}):\n", rotor.name, ma.rpm, opt->no_coriolis ? "no Coriolis" : "with Coriolis");
    std::cout << "           kind      frequency       per rev   damping  motion flap/lag/torsion/axial\n";
    for (std::size_t i = 0; i < modes.modes.size(); ++i) {
      const auto& m = modes.modes[i];
      std::cout << fmt::format("  {:2d} {:8s} {:d}  {:10.4f} Hz  {:7.3f}/rev  {:.4f}   {:.2f} {:.2f} {:.2f} {:.2f}\n", i + 1,
                               dyn::to_string(m.kind), m.order, m.frequency_hz, m.per_rev, m.damping_ratio, m.motion_share[0],
                               m.motion_share[1], m.motion_share[2], m.motion_share[3]);
    }
    const auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    if (const std::string s = summary(ra.sections); !s.empty()) std::cout << s << '\n';
    std::cout << fmt::format("time: rotor file and sections {:.2f} s, modes ({} elements) {:.2f} s\n", secs(t0, t1),
                             opt->elements, ma.seconds);
    std::cout << "wrote " << (dir / "modes.json").string() << ", modes.csv, mode_shapes.csv, mode_shapes.svg\n";
  });
}

}  // namespace cbm::cli
