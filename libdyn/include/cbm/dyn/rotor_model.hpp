#pragma once
// A rotor for dynamics (FORMATS.md section 6): the blade, the number of blades, the nominal speed,
// the fan-plot sweep, and the blades that differ from the nominal one (section 7).
#include <string>
#include <vector>

#include "cbm/dyn/blade_model.hpp"

namespace cbm::dyn {

struct FanPlotSweep {
  double from = 0.2;  // fraction of the nominal speed [-]
  double to = 1.2;    // fraction of the nominal speed [-]
  int steps = 21;     // number of speeds, both ends included
  int modes = 8;      // modes followed
};

/// One blade that differs from the nominal one (FORMATS.md section 7 `blade_differences`): scales on
/// its whole mass (sections, non-structural and tip mass) and on its 6x6 stiffness, and a pitch
/// offset at the pitch bearing (a trim-tab or pitch-link setting: it adds to the control pitch).
struct BladeDifference {
  int blade = 1;                 // 1..blades
  double mass_scale = 1.0;       // [-]
  double stiffness_scale = 1.0;  // [-]
  double pitch_offset_deg = 0.0;
  /// The blade's own stations (a Monte-Carlo sample's per-blade section draws), scaled like the
  /// nominal ones; empty: the nominal blade's.
  std::vector<Station> stations;
};

struct RotorModel {
  std::string name;
  // Legal but suspicious input found while reading (unknown keys, unmodelled damping), each naming
  // the file and the item; the CLI prints them as `cbm section` prints SectionSpec::warnings.
  std::vector<std::string> warnings;
  int blades = 1;
  BladeModel blade;
  double nominal_rpm = 0.0;  // [rev/min]
  FanPlotSweep fanplot;
  /// Blades unlike the nominal one (empty: identical blades, blade 0 shifted in azimuth stands for all).
  std::vector<BladeDifference> differences;
};

/// Checks the blade differences (blade numbers 1..blades, each once; scales positive and finite; the
/// pitch offset finite and within +-10 deg); InputError naming `source` and the entry.
void validate_differences(const RotorModel& rotor, const std::string& source);

/// The difference of blade k (0-based; nominal when it has none).
BladeDifference difference_of(const RotorModel& rotor, int k);

/// The blade with its whole mass (sections, non-structural and tip mass) and its sections' 6x6
/// stiffness scaled.
BladeModel scaled(BladeModel blade, double mass_scale, double stiffness_scale);

/// The blade model of blade k (0-based): the nominal blade (with its own stations when it has them)
/// with its mass and stiffness scaled.
BladeModel blade_of(const RotorModel& rotor, int k);

}  // namespace cbm::dyn
