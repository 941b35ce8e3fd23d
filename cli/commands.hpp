#pragma once
// Subcommand registration. Each command lives in its own cmd_<name>.cpp.
namespace CLI {
class App;
}
namespace cbm::dyn {
struct VibrationResult;
}

namespace cbm::cli {
void add_solve(CLI::App& app);
void add_fanplot(CLI::App& app);
void add_modes(CLI::App& app);
void add_section(CLI::App& app);
void add_blade(CLI::App& app);
void add_hover(CLI::App& app);
void add_flight(CLI::App& app);
void add_mc(CLI::App& app);
void add_vibration(CLI::App& app);
void add_airfoil(CLI::App& app);
void add_manoeuvre(CLI::App& app);
/// The point accelerations of an airframe response, one line per point and harmonic (cmd_vibration.cpp).
void print_vibration(const dyn::VibrationResult& r);
}  // namespace cbm::cli
