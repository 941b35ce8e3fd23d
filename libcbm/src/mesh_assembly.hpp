#pragma once
// Private: from element polygons to the final SectionMesh: coincident ray nodes merged, hanging
// nodes inserted on every edge they lie on (conformity), polygons split, unused nodes dropped,
// optional quadratic mid-side nodes.
#include <map>
#include <string>
#include <vector>

#include "cbm/beam/section_mesh.hpp"
#include "cbm/cbm/section_builder.hpp"
#include "geom_tolerance.hpp"
#include "mesh_store.hpp"
#include "trim_overlay.hpp"

namespace cbm::section::detail {

/// Rays 0..n-1 start at the outer-curve stations (segment 0, layering.hpp). For quadratic elements
/// the nodes of segment 0 on the rays of smooth stations move onto the offset curve (depth along the
/// unit normal instead of the mitre) and the mid-side nodes of edges between rays i and i + 1 (mean
/// depth d) move by bulge[i] (1 - d kappa), the sagitta of the offset curve.
struct OuterStations {
  std::vector<Eigen::Vector2d> bulge;  // curve point halfway in s to the next station minus the straight midpoint [m]
  std::vector<bool> corner;            // station on a corner of the curve: the mitre stays
};

struct AssemblyInput {
  NodeStore* store = nullptr;
  std::vector<Cell>* cells = nullptr;
  /// Extra nodes lying on an edge (u, v), u < v, not on a common ray (web end points on strip edges).
  std::map<std::pair<int, int>, std::vector<int>>* edge_splits = nullptr;
  const std::vector<Region>* regions = nullptr;
  /// Quadratic elements follow the outer curve (see OuterStations).
  const OuterStations* outer = nullptr;
  /// A trim mass that overlaps more than one core: cut into the finished polygons.
  const DiscOverlay* overlay = nullptr;
  MeshOrder order = MeshOrder::Linear;
  std::string source;
  GeomTolerance tol;  // the section's geometric tolerance
};

/// Fills mesh.nodes and mesh.elements (materials from the regions) and element_region.
void assemble_mesh(const AssemblyInput& in, SectionMesh& mesh, std::vector<int>& element_region);

}  // namespace cbm::section::detail
