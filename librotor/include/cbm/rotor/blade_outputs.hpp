#pragma once
// The outputs of a blade analysis as library calls: beam_properties.json (cbm/dyn/beam_properties.hpp
// writes and reads it), the BeamDyn blade file and the Dymore property block with one eta mapping,
// the spanwise plots, the section pictures; and all of them at once, as `cbm blade` writes them.
// Each takes the solved blade as rotor::BladeProperties (cbm::blade_properties of an analysed blade,
// or rotor::read_beam_properties of a written one), then the destination.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "cbm/core/types.hpp"
#include "cbm/cbm/blade_analysis.hpp"
#include "cbm/cbm/section_analysis.hpp"
#include "cbm/rotor/beam_properties.hpp"
#include "cbm/rotor/beamdyn_io.hpp"

namespace cbm::rotor {

/// The one eta mapping of the BeamDyn and Dymore exports: eta 0 at the first section, 1 at the last,
/// each station's eta its normalised arc length along the blade file's reference axis (the meaning
/// BeamDyn's and the rotor file's station coordinates have); without a usable axis the normalised
/// r/R. Throws InputError (naming the source) for fewer than two stations.
struct BladeEta {
  std::vector<double> eta;  // per station, 0 .. 1 [-]
  /// The span the exports describe (SONATA positions, and distances from the rotation axis when the
  /// axis is known): written into the BeamDyn title so that a rotor file reading it is checked.
  rotor::BladeSpan span;
  /// The axis from the first section to the last in the rotor's blade frame [m]: what a rotor file
  /// reading the BeamDyn file back gives as blade.reference_axis; empty when straight and radial or
  /// unknown.
  std::vector<Vector3d> axis;
  std::vector<std::string> warnings;  // an unusable axis (the span is then given in r/R only)
};
/// The mapping of the blade's stations: eta of the first forced to 0 and of the last to 1 (InputError(source,
/// "internal_structure_2d_fem.sections") for fewer than two stations).
BladeEta blade_eta(const rotor::BladeProperties& blade);

/// BeamDyn blade file of the stations at blade_eta, the span in its title (rotor::BladeSpan).
BladeEta write_blade_beamdyn(const rotor::BladeProperties& blade, const std::filesystem::path& file);

/// Dymore @BEAM_PROPERTY_DEFINITION block of the stations at blade_eta (twist in the 6x6).
BladeEta write_blade_dymore(const rotor::BladeProperties& blade, std::ostream& out);
BladeEta write_blade_dymore(const rotor::BladeProperties& blade, const std::filesystem::path& file);

/// Spanwise plots against r/R (SVG text): mass per length; mass, tension and shear centres (x2);
/// the Timoshenko stiffness diagonal (logarithmic).
struct SpanwisePlots {
  std::string mass, centres, stiffness;
};
/// The three plots of the blade's stations (the centres in [mm]; the stiffness: EA, GA2, GA3, GJ, EI flap, EI lag).
SpanwisePlots spanwise_plots(const rotor::BladeProperties& blade);
/// Writes DIR/spanwise_mass.svg, spanwise_centres.svg, spanwise_stiffness.svg.
void write_spanwise_plots(const rotor::BladeProperties& blade, const std::filesystem::path& dir);

/// Everything `cbm blade` writes into `dir` (created if needed): beam_properties.json,
/// <station>.svg, <name>_beamdyn.dat and <name>_dymore.dat (two stations or more), spanwise_*.svg.
struct BladeOutputs {
  std::vector<std::filesystem::path> files;  // written, in that order
  bool beam_files = false;                   // the BeamDyn and Dymore files were written
  BladeEta eta;                              // their mapping (empty for one station)
  std::vector<std::string> warnings;         // one section: no beam files; unusable axis
};
/// Writes them for an analysed blade (one section: no beam files, and a warning saying so); InputError naming the
/// directory or file that cannot be written.
BladeOutputs write_blade_outputs(const AnalysedBlade& blade, const std::filesystem::path& dir);

}  // namespace cbm::rotor

namespace cbm {
using namespace cbm::rotor;  // the rotor layer's names are reachable as cbm::X too
}  // namespace cbm
