#pragma once
// Variational-asymptotic / Giavotto sectional analysis of a meshed cross-section.
//
// The warping problem is solved once (sparse Cholesky of the in-plane operator, CHOLMOD) and the
// solution kept, so that 3-D recovery for any number of load cases costs only a few vector
// operations. The heavy solver types stay in the implementation (pimpl).
#include <memory>
#include <string>
#include <vector>

#include "cbm/beam/section_mesh.hpp"
#include "cbm/beam/section_properties.hpp"

namespace cbm::beam {

/// CPU time of the calling thread per phase (equal to wall time on an idle core).
struct AnalysisTimings {
  double assemble_s = 0.0;   // element loop and sparse assembly [s]
  double factorize_s = 0.0;  // symbolic + numeric Cholesky [s]
  double solve_s = 0.0;      // back-substitutions and small dense algebra [s]
  long dofs = 0;             // warping unknowns
  long nonzeros = 0;         // nonzeros of the assembled operator (both triangles)
  long factor_nonzeros = 0;  // nonzeros of the Cholesky factor
};

/// Strains and stresses at one point of the section. Voigt order (11, 22, 33, 23, 13, 12) with
/// engineering shear strains, x1 the beam axis. Beam frame: (x1, x2, x3); material frame: (e1, e2, e3).
struct PointField {
  int element = 0;                // element index
  Vector2d x = Vector2d::Zero();  // (x2, x3) [m]
  Vector6d strain_beam = Vector6d::Zero();
  Vector6d stress_beam = Vector6d::Zero();  // [Pa]
  Vector6d strain_material = Vector6d::Zero();
  Vector6d stress_material = Vector6d::Zero();  // [Pa]
};

struct RecoveredFields {
  std::vector<PointField> gauss;     // at every integration point of every element
  std::vector<PointField> nodes;     // at the nodes of every element (element by element, discontinuous)
  std::vector<double> gauss_weight;  // integration weight (times Jacobian) of each gauss point [m^2]
};

class SectionSolver {
 public:
  /// Validates the mesh (throws InputError naming `source`), assembles, factorises and solves.
  explicit SectionSolver(SectionMesh mesh, const std::string& source = "");
  ~SectionSolver();
  SectionSolver(SectionSolver&&) noexcept;
  SectionSolver& operator=(SectionSolver&&) noexcept;

  /// The sectional properties of the mesh.
  const SectionProperties& properties() const;
  /// CPU times and sizes of the assembly, factorisation and solution.
  const AnalysisTimings& timings() const;
  /// The mesh the solver was built from.
  const SectionMesh& mesh() const;

  /// 3-D strains and stresses for the sectional loads (F1, F2, F3, M1, M2, M3) [N, N m] acting at
  /// the section-frame origin, from the Saint-Venant (central) solution.
  RecoveredFields recover(const Vector6d& loads) const;

  struct Impl;  // defined in analysis.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

/// Convenience: analyse and return the properties only.
SectionProperties analyse(const SectionMesh& mesh, const std::string& source = "");

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
