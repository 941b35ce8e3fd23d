#pragma once
// cbm/rotor/aero_outputs.hpp - hover.json and flight.json as `cbm hover`, `cbm flight` and the Python
// calls give them: libdyn's documents (FORMATS.md section 7, keys as they are) plus what makes them
// say what they are: `units` (the unit of every value), `models` (inflow, air, airfoil sources, tip
// loss, compressibility, unsteady model, gravity, each marked `default: true` where the rotor file
// gave none) and, in flight.json, the per-azimuth `airloads` (M^2 cn, M^2 cm, M^2 cc at the
// lifting-line stations); CSV files beside them.
// Offers: hover_document, flight_document, models_json, write_hover_outputs, write_flight_outputs.
#include <filesystem>
#include <string>
#include <vector>

#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/rotor/rotor_analysis.hpp"

namespace cbm::rotor {

/// The documents as JSON text (indent as nlohmann's dump: 1 for files, -1 compact).
std::string hover_document(const RotorAnalysis& rotor, const dyn::HoverResult& hover, int indent = 1);
std::string flight_document(const RotorAnalysis& rotor, const dyn::FlightResult& flight, int indent = 1);

/// The `models` block alone, as JSON text (summary.json of a study records its baseline rotor's);
/// "{}" for a rotor without aerodynamics.
std::string models_json(const RotorAnalysis& rotor);
/// The same from the parts (libmc's baseline keeps them): `aeroelastic` null for none.
std::string models_json(const dyn::AeroelasticInputs* aeroelastic, const AeroDefaultsUsed& defaults,
                        const std::filesystem::path& rotor_file);

/// hover.json, hover.csv (one row per point) and the hover pictures in `dir` (created if needed).
void write_hover_outputs(const RotorAnalysis& rotor, const dyn::HoverResult& hover, const std::filesystem::path& dir);
/// flight.json, flight_airloads.csv (one row per station and azimuth) and the flight pictures.
void write_flight_outputs(const RotorAnalysis& rotor, const dyn::FlightResult& flight, const std::filesystem::path& dir);

}  // namespace cbm::rotor
