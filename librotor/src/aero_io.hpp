#pragma once
// Reader of the rotor file's aerodynamic blocks (FORMATS.md section 7): `aero`, `air`, `inflow`,
// `hover`, `flight` and `rotation`. Called by read_rotor; errors name the file and the key path.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cbm/core/strict_yaml.hpp"
#include "cbm/rotor/rotor_io.hpp"

namespace cbm::rotor::detail {

/// The top-level `gravity` [m/s^2] when given (checked: finite, not negative; a warning when it is
/// not Earth's).
std::optional<double> read_gravity(const YAML::Node& doc, const StrictYaml& y);

/// True when the document has any of the aerodynamic blocks (gravity alone is not one).
bool has_aero_blocks(const YAML::Node& doc);

/// The top-level keys this reader interprets.
const std::vector<std::string>& aero_keys();

/// The keys of the blocks at every level, for the rotor reader's unknown-key check.
void declare_aero_keys(KeySchema& schema);

/// Reads the blocks into `out` (aeroelastic, hover, flight); `dir` resolves table paths. Legal but
/// suspicious input (missing air or inflow: the defaults are used and said) goes to y's warnings.
void read_aero_blocks(const YAML::Node& doc, const StrictYaml& y, const std::filesystem::path& dir, RotorFile& out);

}  // namespace cbm::rotor::detail
