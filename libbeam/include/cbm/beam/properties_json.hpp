#pragma once
// JSON form of SectionProperties (FORMATS.md section 4).
#include <string>

#include "cbm/beam/section_properties.hpp"

namespace cbm::beam {

/// The properties as a JSON document (FORMATS.md section 4: name, area, mass and stiffness matrices, centres,
/// mesh size and order, and a `units` block), indented by `indent` spaces per level.
std::string to_json(const SectionProperties& p, int indent = 2);
/// Reads the JSON written by to_json (used by round-trip tests and by libdyn's stations).
SectionProperties properties_from_json(const std::string& text, const std::string& source);

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
