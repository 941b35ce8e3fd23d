#pragma once
// Rotor file reader (FORMATS.md section 6). The blade comes from inline stations, a BeamDyn blade
// file, or a SONATA blade file; the last needs the sectional analysis of libcbm, which libdyn must not
// depend on, so it is supplied by the caller as a callback.
//
// Station coordinates have one meaning each:
//  - inline `r` and BeamDyn eta: normalised arc length along the structural blade, 0 at the root
//    (hub_radius) and 1 at the tip, along blade.reference_axis or the straight radial axis;
//  - SONATA `position` (and blade.inboard_stations r): where the section sits on the SONATA blade's
//    own reference axis (r/R when the file has none: a straight radial axis from the rotation axis to
//    `radius`). The rotor places each section on the structural blade by its arc length from the
//    root, the point where that axis is hub_radius from the rotation axis (place_sonata_stations).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cbm/rotor/blade_axis.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/manoeuvre.hpp"
#include "cbm/dyn/rotor_model.hpp"

namespace cbm::rotor {

using dyn::BladeModel;
using dyn::RotorModel;
using dyn::Station;

/// What a SONATA blade file gives the rotor.
struct SonataBlade {
  SonataBlade() = default;
  /// Stations only (a blade file without reference axis); keeps plain station callbacks working.
  SonataBlade(std::vector<Station> s) : stations(std::move(s)) {}  // NOLINT(google-explicit-constructor)

  /// One per section, r = its SONATA position [-], VABS order, about the beam reference axis.
  std::vector<Station> stations;
  /// The blade file's beam axis (BladeAxis of libcbm, blade frame [m]); no points: none given.
  PositionedAxis axis;
  std::string axis_key;      // where it was read, "<file>: components.blade.outer_shape_bem.reference_axis"
  std::string axis_problem;  // non-empty: the axis is given but unusable (why)
  /// A windIO file (blade.windio): its axis starts at the blade root (x = 0), not at the rotation
  /// axis, and its components.hub may give the hub radius and the cone.
  bool windio = false;
  std::optional<double> hub_radius;  // windIO components.hub.diameter / 2 [m]
  std::optional<double> cone_deg;    // windIO components.hub.cone_angle [deg]
};

/// Turns a SONATA blade file (absolute path) into its sections and axis. Throws cbm::InputError on
/// bad input.
using SonataStationSource = std::function<SonataBlade(const std::filesystem::path& blade_file)>;

/// What a rotor file describes (FORMATS.md sections 6 and 7): the structure, speed and fan-plot sweep
/// for the dynamics, and, when the file has the aeroelastic blocks, the rotor's aerodynamics and its
/// hover and flight conditions.
/// Which aerodynamic choices the rotor file left to their defaults: hover.json, flight.json and
/// summary.json record them beside the values used (the defaults change the answer).
struct AeroDefaultsUsed {
  bool density = false, speed_of_sound = false;                      // air: ISA sea level
  bool inflow = false;                                               // inflow: uniform momentum
  bool tip_loss = false, compressibility = false, unsteady = false;  // aero.*: none, true, quasi_steady
  bool gravity = false;                                              // gravity: none
};

struct RotorFile {
  dyn::RotorModel rotor;
  std::optional<dyn::AeroelasticInputs> aeroelastic;  // blocks aero, air, inflow, rotation
  AeroDefaultsUsed aero_defaults;                     // with aeroelastic
  std::optional<dyn::HoverSpec> hover;
  std::optional<dyn::FlightSpec> flight;
  std::optional<dyn::ManoeuvreSpec> manoeuvre;  // starts from `flight`
};

/// Reads and validates a rotor file. Paths inside are relative to the rotor file. Throws
/// cbm::InputError naming the file and the key path (or station index) on bad input; legal but
/// suspicious input (unknown keys, unmodelled damping) becomes rotor.warnings. SONATA blade files
/// (blade.sonata) go through `sonata`; without one they are an error (rotor_analysis.hpp's
/// read_rotor supplies the sectional analysis).
RotorFile read_rotor_file(const std::filesystem::path& file, const SonataStationSource& sonata = {});

/// Where the sections of a SONATA blade go on the structural blade of a rotor (hub_radius to the tip
/// at `radius`): r of each station becomes its normalised arc length from the root along the SONATA
/// axis (straight radial when the blade file has none), and `axis` the part of that axis from the
/// root to the tip (empty when it is straight and radial). `inboard` are the rotor file's
/// blade.inboard_stations (positions on the same axis, inboard of the first section). Throws
/// cbm::InputError (source: the rotor file) naming the rotor-file keys to change when the sections
/// do not start at the root, do not reach the tip, or the axis does not end at `radius`.
struct PlacedBlade {
  std::vector<Station> stations;
  std::vector<Vector3d> axis;
};
/// The placement (above) of `blade`'s sections after the `inboard` stations, for a blade from hub_radius [m] to
/// radius [m]: r becomes 0 at the root and 1 at the tip. InputError(source, key, ...) as described above.
PlacedBlade place_sonata_stations(const SonataBlade& blade, const std::vector<Station>& inboard, double hub_radius, double radius,
                                  const std::string& source);

}  // namespace cbm::rotor

namespace cbm {
using namespace cbm::rotor;  // the rotor layer's names are reachable as cbm::X too
}  // namespace cbm
