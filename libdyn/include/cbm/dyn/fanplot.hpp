#pragma once
// Fan (Campbell) diagram: modes followed across rotor speed by shape correlation (MAC).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "cbm/dyn/modes.hpp"
#include "cbm/dyn/rotor_model.hpp"

namespace cbm::dyn {

struct TrackedMode {
  // Label of the branch: kind and order of its mode at the speed nearest to nominal, as solve_modes
  // labels the modes of that speed (label_modes), so `cbm modes` gives the same mode the same name.
  ModeKind kind = ModeKind::Coupled;
  int order = 1;
  std::vector<double> frequency_hz;                 // per speed [Hz]
  std::vector<double> per_rev;                      // per speed [-]
  std::vector<double> damping_ratio;                // per speed [-]
  std::vector<std::array<double, 4>> motion_share;  // per speed: Mode::motion_share (flap, lag, torsion, axial)
  std::vector<std::array<double, 4>> energy_share;  // per speed: Mode::energy_share
};

struct FanPlot {
  std::string name;
  int blades = 0;  // blades of the rotor; 0 when not known (no (N-1), N, (N+1)/rev emphasis) [-]
  double nominal_rpm = 0.0;
  std::vector<double> speeds_rpm;
  std::vector<TrackedMode> modes;
  // How the frequencies were computed, so the picture can state it (in vacuo always: libdyn has no
  // aerodynamics yet).
  EigenProblem problem = EigenProblem::Gyroscopic;  // with or without Coriolis
  SteadyModel steady = SteadyModel::Nonlinear;      // steady state the modes are linearised about
  int elements = 0;                                 // beam elements of the model actually built
};

struct FanPlotOptions {
  std::vector<double> speeds_rpm;  // the sweep [rev/min]
  int modes = 8;
  EigenProblem problem = EigenProblem::Gyroscopic;
  /// Nonlinear: the steady state of each speed starts from the previous speed's (continuation).
  SteadyModel steady = SteadyModel::Nonlinear;
  SteadyOptions steady_options{};
  MeshOptions mesh;
};

/// Speeds of the rotor file's sweep [rev/min].
std::vector<double> sweep_speeds_rpm(const RotorModel& rotor);

/// The blade's modes at every speed of options.speeds_rpm [rev/min], each branch followed from speed to speed by the
/// best mass-weighted MAC and the branches listed in ascending frequency at the speed nearest to nominal. Throws
/// InputError for no speeds or fewer than one mode, NumericalError when a speed gives fewer modes than asked.
FanPlot compute_fanplot(const RotorModel& rotor, const FanPlotOptions& options);

/// Writes fanplot_json(fp) to `file`; InputError naming the file when it cannot be written.
void write_fanplot_json(const FanPlot& fp, const std::filesystem::path& file);
/// The fanplot.json document as text (the library and Python calls).
std::string fanplot_json(const FanPlot& fp, int indent = 2);
/// One row per speed: speed_rpm, then per branch its frequency [Hz], per-rev frequency and damping ratio [-], motion
/// and energy shares; InputError naming the file when it cannot be written.
void write_fanplot_csv(const FanPlot& fp, const std::filesystem::path& file);
/// Frequency against speed: title and subtitle stating the analysis (rotor, in vacuo, Coriolis or
/// not, steady model, elements), per-rev lines kP from 1P until one leaves through the top before the
/// nominal speed, labelled at their ends, (N-1)P, NP, (N+1)P emphasised for N >= 2 blades, nominal
/// speed marked, colours by mode kind, line style by order, legend and the per-rev values at nominal.
void write_fanplot_svg(const FanPlot& fp, const std::filesystem::path& file);

}  // namespace cbm::dyn
