#pragma once
// Recovered 3-D strains and stresses as CSV (`cbm solve --stresses`): one row per integration point,
// element (1-based), x2, x3 [m], then strains and stresses in the beam frame and in the material
// frame, Voigt order (11, 22, 33, 23, 13, 12), engineering shear strains, stresses [Pa].
#include <ostream>
#include <string>

#include "cbm/beam/analysis.hpp"

namespace cbm::beam {

/// Writes the header row and one row per gauss point of `fields` (the columns above) to `out`.
void write_recovery_csv(const RecoveredFields& fields, std::ostream& out);
/// Throws InputError naming the file when it cannot be written.
void write_recovery_csv(const RecoveredFields& fields, const std::string& path);

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
