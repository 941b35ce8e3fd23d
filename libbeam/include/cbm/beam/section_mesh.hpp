#pragma once
// The meshed cross-section: the value type between the preprocessor (libcbm, VABS files) and the
// sectional analysis. Coordinates are (x2, x3) of the beam frame [m].
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cbm/beam/material.hpp"

namespace cbm::beam {

/// Element kinds with the VABS node numbering: corners counterclockwise in the (x2, x3) plane;
/// Tri6 mid-side nodes 4 (1-2), 5 (2-3), 6 (3-1) in our 0-based storage (VABS columns 5, 6, 7 with
/// column 4 = 0); Quad8/Quad9 mid-side nodes 4 (1-2), 5 (2-3), 6 (3-4), 7 (4-1) and Quad9 centre 8.
enum class ElementType { Tri3, Tri6, Quad4, Quad8, Quad9 };

/// Nodes of an element of this type (3, 6, 4, 8, 9).
int node_count(ElementType t);
/// Corner nodes of an element of this type (3 for triangles, 4 for quadrilaterals).
int corner_count(ElementType t);
/// True for the quadratic types (Tri6, Quad8, Quad9).
bool is_quadratic(ElementType t);
/// The name used in messages, e.g. "6-node triangle".
const char* to_string(ElementType t);

struct Element {
  ElementType type = ElementType::Tri3;
  std::array<int, 9> nodes{};  // 0-based node indices, first node_count(type) used
  int material = 0;            // index into SectionMesh::materials
  double theta1 = 0.0;         // [deg] layer-plane angle (DESIGN.md section 3)
  double theta3 = 0.0;         // [deg] ply angle
  int layer = -1;              // optional layer id (VABS new format), -1 when none
};

struct SectionMesh {
  std::string name;        // used for output names and messages
  Eigen::Matrix2Xd nodes;  // column j = (x2, x3) of node j [m]
  std::vector<Element> elements;
  std::vector<Material> materials;
};

/// Smallest Jacobian of the element's map over its integration points and nodes [m^2 per unit
/// reference area]; a valid counterclockwise element has min_jacobian > 1e-12 element_scale.
double min_jacobian(const SectionMesh& mesh, const Element& e);
/// Squared longest distance from the first corner to another corner [m^2].
double element_scale(const SectionMesh& mesh, const Element& e);

/// Checks indices, repeated nodes, element orientation/area (positive Jacobian at every
/// integration point), materials and connectivity. Throws InputError naming `source` and the item.
void validate_mesh(const SectionMesh& mesh, const std::string& source);

/// Quadratic version of a mesh: Tri3 -> Tri6, Quad4 -> Quad9 with straight-sided mid-side and
/// centre nodes shared between neighbours (deterministic numbering: new nodes after the old ones,
/// in order of first use). Quadratic elements are kept as they are.
SectionMesh to_quadratic(const SectionMesh& mesh);

/// Signed area of one element [m^2] (exact for straight-sided and curved isoparametric elements).
double element_area(const SectionMesh& mesh, const Element& e);

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
