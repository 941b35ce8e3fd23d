#pragma once
// VABS homogenisation input files (*.sg): new format (format_flag 1, layers) and old format
// (format_flag 0, material and angles per element). Reading validates the mesh.
#include <iosfwd>
#include <string>

#include "cbm/beam/section_mesh.hpp"

namespace cbm::beam {

enum class VabsFormat { Old, New };

/// Reads a VABS input file (the file at `path`, or the stream `in` with `source` naming it in messages) into a
/// validated mesh named after the file. Throws InputError(file, item, ...) for a file that cannot be opened,
/// malformed or unsupported content (curved, oblique, trapeze, Vlasov or thermal analyses) and invalid meshes.
SectionMesh read_vabs(const std::string& path);
SectionMesh read_vabs(std::istream& in, const std::string& source);
/// Writes `mesh` as a VABS input file in the new (layers: one per distinct material and ply angle) or old
/// format, to the file `path` (InputError(path, "output", ...) when it cannot be written) or to `out`.
void write_vabs(const SectionMesh& mesh, const std::string& path, VabsFormat format = VabsFormat::New);
void write_vabs(const SectionMesh& mesh, std::ostream& out, VabsFormat format = VabsFormat::New);

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
