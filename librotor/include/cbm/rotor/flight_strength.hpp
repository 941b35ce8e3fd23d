#pragma once
// Strength over a revolution (issue 11; `cbm flight --strength`): the section loads of the periodic
// response at the analysed SONATA stations, every output azimuth a load case, through the blade
// strength of cbm/cbm/blade_strength.hpp. The minimum strength ratio over the revolution, with its
// station, azimuth, layer and criterion, is in blade_strength.json.
//
// Loads: libdyn's section loads (F1..M3 in the deflected section axes, about the beam axis point,
// the outboard part's action) are the loads the sectional analysis takes (beam frame about the
// section origin): the beam axis of a SONATA blade is its sections' origin, and its sections are
// already in the blade frame (to_dyn_stations: twist 0).
#include <filesystem>
#include <string>
#include <vector>

#include "cbm/beam/strength_io.hpp"
#include "cbm/cbm/blade_analysis.hpp"
#include "cbm/cbm/blade_strength.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/rotor_model.hpp"

namespace cbm::rotor {

/// Where the flight's section loads are wanted for the strength (AeroelasticOptions::
/// section_load_stations): each analysed station's position in the rotor model (normalised arc
/// length). The tip section is left out: nothing lies outboard of it, its loads are zero. InputError
/// naming `source` (empty: the rotor's name) when the rotor has no analysed SONATA sections
/// (blade.sonata) to evaluate.
std::vector<double> flight_strength_stations(const dyn::RotorModel& rotor, const AnalysedBlade& sections,
                                             const std::string& source = "");

/// The flight's station_loads (computed at flight_strength_stations) as load cases: one per station
/// and output azimuth (r = the station's SONATA position, azimuth_deg set).
std::vector<StationLoadCase> flight_load_cases(const dyn::RotorModel& rotor, const AnalysedBlade& sections,
                                               const dyn::FlightResult& flight);

/// Every station's <name>_strength.json/.svg (all azimuths; the CSV has the critical azimuth only),
/// blade_strength.json and spanwise_strength.svg in `dir` (which must exist), `jobs` threads.
BladeStrength write_flight_strength(const dyn::RotorModel& rotor, const AnalysedBlade& sections, const dyn::FlightResult& flight,
                                    const std::filesystem::path& dir, int jobs);

/// Where the blade is closest to failure over the revolution, per summary criterion (max_stress,
/// max_strain, tsai_wu, tsai_hill, hashin) and overall: the first entry is the smallest ratio.
struct StrengthMinimum {
  std::string criterion;      // summary criterion key
  double ratio = kNoFailure;  // smallest strength ratio [-] (+inf: nothing evaluated fails)
  double r = 0.0;             // station r/R [-]
  std::string station, layer, material;
  double psi_deg = 0.0;  // azimuth [deg] (NaN for load cases without one)
  int element = -1;
};
/// One entry per summary criterion (from blade_strength_json's minima over stations and load cases), sorted by
/// ratio, smallest first; a criterion nothing evaluates keeps ratio +inf and no location.
std::vector<StrengthMinimum> strength_minima(const BladeStrength& strength);

/// "minimum strength ratio 2.95 (tsai_wu) at r/R 0.400 'sec_040', psi 135 deg, layer 'box_0'
/// (im_carbon), element 1234", then one line per criterion; "no material has strengths" if so.
std::string flight_strength_summary(const BladeStrength& strength);

}  // namespace cbm::rotor

namespace cbm {
using namespace cbm::rotor;  // the rotor layer's names are reachable as cbm::X too
}  // namespace cbm
