#pragma once
// The pitching-airfoil driver of `cbm airfoil` and `cbm.airfoil()` (FORMATS.md section 11): one 2-D
// section pitching about its quarter chord, alpha(t) = mean + amplitude sin(omega t), reduced frequency
// k = omega c / (2 V), through an unsteady model (cbm/aero/unsteady.hpp); loops of the last cycle beside
// the static curves.
// Offers: read_airfoil_argument(text) -> AirfoilModel; run_pitching_airfoil(spec) -> AirfoilRun;
//         airfoil_json(run); write_airfoil_svg(run, file)
#include <filesystem>
#include <string>
#include <vector>

#include "cbm/aero/airfoil.hpp"
#include "cbm/aero/unsteady.hpp"

namespace cbm::aero {

/// `naca0012` (built-in), `linear` or `linear:LIFT_SLOPE` [1/rad] (thin airfoil, 2 pi when not given;
/// both with Prandtl-Glauert), or the path of a C81 table. InputError naming `text` otherwise.
AirfoilModel read_airfoil_argument(const std::string& text);

struct PitchingAirfoilSpec {
  std::string airfoil = "naca0012";  // as read_airfoil_argument takes it
  std::string constants_file;        // dynamic-stall constants (YAML, FORMATS.md section 7 form); "" none
  UnsteadyModel model = UnsteadyModel::LeishmanBeddoes;
  double mach = 0.3;                  // (0, 1) [-]
  double alpha_mean_deg = 10.0;       // [deg]
  double alpha_amplitude_deg = 10.0;  // >= 0 [deg]
  double k = 0.1;                     // reduced frequency omega c / (2 V) > 0 [-]
  int cycles = 0;                     // cycles marched, the last reported; 0: until the cycle repeats
  int steps_per_cycle = 720;          // time steps (and output samples) a cycle
  double speed_of_sound = 340.3;      // [m/s]; with the Mach number it sets V, the results are non-dimensional
  double chord = 1.0;                 // [m]; the coefficients do not depend on it (time counts in semichords)
};

struct AirfoilRun {
  PitchingAirfoilSpec spec;
  std::string airfoil;    // what it is, for outputs ("naca0012", "linear 6.28 /rad", the table's title)
  std::string constants;  // where the dynamic-stall constants came from ("" when the model needs none)
  // The last cycle, one sample per step from alpha = mean upward: geometric angle of attack [deg]; cl
  // and cd relative to the free stream; cm about the quarter chord, nose up; cn, cc; separation point.
  std::vector<double> alpha_deg;
  std::vector<double> cl, cd, cm, cn, cc, f;
  // The static table at the Mach number over the loop's range of alpha (and 2 deg beyond) [deg], [-].
  std::vector<double> static_alpha_deg, static_cl, static_cd, static_cm, static_cn, static_cc, static_f;
  int cycles = 0;          // cycles marched
  bool converged = false;  // the last cycle repeated the one before (cycles = 0), or the cycles asked for were run
  double change = 0.0;     // largest change of cn, cc, cm over the last cycle [-]
  double seconds = 0.0;    // wall time of the march [s]
  std::vector<std::string> warnings;
};

/// Runs the pitching airfoil. InputError (one line naming the argument: k, mach, alpha, cycles,
/// constants, or the airfoil) for k <= 0, Mach outside (0, 1) or beyond a C81 table's Mach range, alpha
/// beyond a table's alpha range, a negative amplitude, constants out of range or missing for a table
/// airfoil run with leishman_beddoes.
AirfoilRun run_pitching_airfoil(const PitchingAirfoilSpec& spec);

/// The airfoil.json document of FORMATS.md section 11: its keys, and `units`.
std::string airfoil_json(const AirfoilRun& run, int indent = 1);
/// airfoil_loops.svg: cl, cd, cm (and cn, cc, separation point) against alpha, the loop's upstroke and
/// downstroke beside the static curve.
void write_airfoil_svg(const AirfoilRun& run, const std::filesystem::path& file);

}  // namespace cbm::aero
