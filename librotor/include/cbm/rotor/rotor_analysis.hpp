#pragma once
// Rotor files through libdyn in one call each, as `cbm modes`, `cbm fanplot`, `cbm hover` and
// `cbm flight` run them: the rotor read with every blade source (SONATA blades meshed and solved
// here), the mode-count checks, and the analyses with their outputs.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cbm/cbm/blade_analysis.hpp"
#include "cbm/rotor/rotor_io.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/beam_system.hpp"
#include "cbm/dyn/fanplot.hpp"
#include "cbm/dyn/modes.hpp"
#include "cbm/dyn/rotor_model.hpp"
#include "cbm/dyn/steady_state.hpp"

namespace cbm::rotor {

/// A rotor file (FORMATS.md sections 6 and 7) read with every blade source available: inline
/// stations, BeamDyn files, beam_properties.json (blade.properties), and SONATA blade files meshed and
/// solved here with `jobs` threads. rotor.warnings holds the blade file's warnings, then the rotor
/// reader's.
struct RotorAnalysis : RotorFile {
  AnalysedBlade sections;      // the SONATA blade's stations when the rotor file has one (else empty)
  std::filesystem::path file;  // the rotor file read
};
/// `on_station` (BladeAnalysisOptions::on_station) reports each SONATA section solved.
RotorAnalysis read_rotor(const std::filesystem::path& rotor_file, int jobs = default_jobs(),
                         const std::function<void(std::size_t, std::size_t, double)>& on_station = {});

/// The rotor file's aerodynamics; InputError naming the file when it has no aero block (`what`:
/// the analysis that needs it, for the message).
const dyn::AeroelasticInputs& aeroelastic_inputs(const RotorAnalysis& rotor, const std::string& what);

/// Hover and forward flight of a rotor file's rotor (dyn::analyse_hover, dyn::analyse_flight with the
/// file's aerodynamics), after the checks of input_checks.hpp on the condition and the options.
dyn::HoverResult analyse_hover(const RotorAnalysis& rotor, const dyn::HoverSpec& spec,
                               const dyn::AeroelasticOptions& options = {});
dyn::FlightResult analyse_flight(const RotorAnalysis& rotor, const dyn::FlightSpec& spec,
                                 const dyn::AeroelasticOptions& options = {});
/// The same for a rotor and aerodynamics built elsewhere (a Monte-Carlo sample's): the same checks,
/// messages naming `source`.
dyn::HoverResult analyse_hover(const dyn::RotorModel& rotor, const dyn::AeroelasticInputs& in, const dyn::HoverSpec& spec,
                               const dyn::AeroelasticOptions& options, const std::string& source);
dyn::FlightResult analyse_flight(const dyn::RotorModel& rotor, const dyn::AeroelasticInputs& in, const dyn::FlightSpec& spec,
                                 const dyn::AeroelasticOptions& options, const std::string& source);
/// A manoeuvre from the rotor file's flight condition (dyn::analyse_manoeuvre).
dyn::ManoeuvreResult analyse_manoeuvre(const RotorAnalysis& rotor, const dyn::FlightSpec& flight,
                                       const dyn::ManoeuvreSpec& manoeuvre, const dyn::AeroelasticOptions& options = {},
                                       const dyn::ManoeuvreOptions& march = {});

/// Options shared by the modes and the fan plot (the `cbm modes` / `cbm fanplot` options).
struct RotorModesOptions {
  int modes = 0;      // modes asked for; 0: the rotor file's fanplot.modes
  int elements = 40;  // beam elements along the blade
  dyn::SteadyModel steady = dyn::SteadyModel::Nonlinear;
  dyn::EigenProblem problem = dyn::EigenProblem::Gyroscopic;
  /// What asked for the modes, for messages ("--modes"); empty: "<rotor file>: fanplot.modes" or
  /// "modes" as the count came from the file or the caller.
  std::string modes_item;
  std::string rpm_item = "rpm";  // what gave the rotor speed, for messages ("--rpm")
};

/// Refuses more modes than the beam model can resolve (InputError naming `what`) and returns a
/// warning when the highest asked for are poorly resolved (dyn::mode_resolution).
std::vector<std::string> check_mode_count(const dyn::BeamSystem& sys, int modes, const std::string& what);

struct ModesAnalysis {
  dyn::BeamSystem system;
  dyn::Modes modes;
  double rpm = 0.0;                   // [rev/min]
  std::vector<std::string> warnings;  // poorly resolved modes
  double seconds = 0.0;               // beam model and eigen solution [s]
};
/// Modes at `rpm` [rev/min] (none: the rotor file's nominal speed). A given speed must be finite and
/// >= 0 (InputError naming options.rpm_item); modes at 0 Hz where the blade has no rigid motion are a
/// NumericalError (check_modes_result).
ModesAnalysis analyse_modes(const dyn::RotorModel& rotor, std::optional<double> rpm = std::nullopt,
                            const RotorModesOptions& options = {});
/// modes.json, modes.csv, mode_shapes.csv and mode_shapes.svg in `dir` (created if needed).
void write_modes_outputs(const dyn::RotorModel& rotor, const ModesAnalysis& modes, const std::filesystem::path& dir);

struct FanPlotAnalysis {
  dyn::FanPlot fanplot;
  int elements = 0;
  std::vector<std::string> warnings;
  double seconds = 0.0;  // [s]
};
/// The fan plot over `speeds_rpm` [rev/min] (empty: the rotor file's fanplot block).
FanPlotAnalysis analyse_fanplot(const dyn::RotorModel& rotor, const std::vector<double>& speeds_rpm = {},
                                const RotorModesOptions& options = {});
/// fanplot.json, fanplot.csv and fanplot.svg in `dir` (created if needed).
void write_fanplot_outputs(const dyn::FanPlot& fanplot, const std::filesystem::path& dir);

/// `from`..`to` in `steps` equal steps, both ends included (steps 1: `from` only). InputError naming
/// `item` unless steps >= 1 and, for steps > 1, to > from.
std::vector<double> linear_sweep(double from, double to, int steps, const std::string& item);

}  // namespace cbm::rotor

namespace cbm {
using namespace cbm::rotor;  // the rotor layer's names are reachable as cbm::X too
}  // namespace cbm
