#pragma once
// Ply stresses, failure indices and strength ratios of a solved section (issue 11).
//
// Stresses and strains come from SectionSolver::recover in the material frame (e1 fibre) at every
// integration point and node of every element. They are linear in the sectional loads, so the
// fields of the six unit loads are recovered once and each load case is their combination.
//
// Each criterion gives an index (its own left-hand side, 1 at failure) and a strength ratio R, the
// factor on the load case at which the criterion reaches failure (R < 1: failed; +inf: that load
// direction never fails by it). Orthotropic and anisotropic materials, material frame stresses
// s1..s6 = (11, 22, 33, 23, 13, 12), X = Xt or Xc by the sign of s1 (Y, Z alike):
//   max stress   f = max(s1/X, s2/Y, s3/Z, |s4|/S23, |s5|/S13, |s6|/S21)       R = 1/f
//   max strain   the same on the strains e1, e2, g23, g13, g12 with the allowables strength / modulus
//                (Xt/E1, Yc/E2, ..., S21/G12: linear elastic to failure)          R = 1/f
//                The through-thickness strain e3 is left out: it is the free Poisson strain of a thin
//                ply, and Zt/E3 would call a ply failed by its own Poisson expansion (AS4/3501-6 under
//                transverse compression: at nu23 Yc/Yt = 46 % of Yc).
//   Tsai-Hill    q = s1^2/X^2 + s2^2/Y^2 + s3^2/Z^2 - s1 (s2 + s3)/X^2 - (1/Y^2 + 1/Z^2 - 1/X^2) s2 s3
//                    + (s4/S23)^2 + (s5/S13)^2 + (s6/S21)^2                       R = 1/sqrt(q)
//                Hill's form of a transversely isotropic ply (G = H = 1/(2 X^2)); at s3 = 0 the
//                plane-stress Tsai-Hill. (Hill's general form with Y = Yt and Z = Zc, say, from mixed
//                signs is indefinite: a ply with slight transverse tension and through-thickness
//                compression would never fail.)
//   Tsai-Wu      a + b, b = F1 s1 + F2 s2 + F3 s3, a = sum Fij si sj            R = 2/(b + sqrt(b^2 + 4a)),
//                (F1 = 1/Xt - 1/Xc, F11 = 1/(Xt Xc), F44 = 1/S23^2, F55 = 1/S13^2, F66 = 1/S21^2,
//                F12 = -sqrt(F11 F22)/2 unless given, F13 and F23 alike)    the positive root of a R^2 + b R = 1
//   Hashin fibre (1980)  s1 >= 0: (s1/Xt)^2 + (s6/S21)^2 + (s5/S13)^2       R = 1/sqrt(q)
//                        s1 < 0:  -s1/Xc                                   R = 1/f
//   Hashin matrix        s2 + s3 >= 0: (s2+s3)^2/Yt^2 + (s4^2 - s2 s3)/S23^2 + (s6/S21)^2 + (s5/S13)^2
//                        s2 + s3 < 0: ((Yc/(2 S23))^2 - 1)(s2+s3)/Yc + (s2+s3)^2/(4 S23^2)
//                                     + (s4^2 - s2 s3)/S23^2 + (s6/S21)^2 + (s5/S13)^2   R as Tsai-Wu
// Scaling the load by R keeps the sign of every stress, so the branch taken at R is the branch at 1.
// Isotropic materials (Xt, Xc, S) are evaluated on the principal stresses sI >= sII >= sIII, which
// makes the result independent of the (arbitrary) material frame of an isotropic layer:
//   max stress   max(sI/Xt, -sIII/Xc, (sI - sIII)/(2 S))   (Rankine and Tresca)
//   max strain   the principal strains against Xt/E, Xc/E and the largest shear strain against S/G
//   Tsai-Hill    von Mises: q = s_vm^2/Xt^2 (the yield form; choosing Xc by the sign of the mean
//                stress would jump at pure shear, where that sign is round-off; Tsai-Wu below is the
//                criterion that tells Xt and Xc apart)
//   Tsai-Wu      F1 (sI + sII + sIII) + s_vm^2/(Xt Xc), the frame-invariant form of Tsai-Wu with
//                F11 = F22 = F33, F12 = -F11/2 (so the shear strength is sqrt(Xt Xc / 3))
//   Hashin       not defined (no fibres): not evaluated.
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cbm/beam/analysis.hpp"

namespace cbm::beam {

enum class Criterion { MaxStress, MaxStrain, TsaiHill, TsaiWu, HashinFibre, HashinMatrix };
inline constexpr int kCriteria = 6;
inline constexpr std::array<Criterion, kCriteria> kAllCriteria = {Criterion::MaxStress,   Criterion::MaxStrain,
                                                                  Criterion::TsaiHill,    Criterion::TsaiWu,
                                                                  Criterion::HashinFibre, Criterion::HashinMatrix};
/// "max_stress", "max_strain", "tsai_hill", "tsai_wu", "hashin_fibre", "hashin_matrix".
const char* to_string(Criterion c);

inline constexpr double kNoFailure = std::numeric_limits<double>::infinity();

/// One criterion at one point.
struct FailureValue {
  double index = std::numeric_limits<double>::quiet_NaN();  // left-hand side of the criterion; NaN: not evaluated
  double ratio = kNoFailure;                                // strength ratio R (load factor to failure)
};
using FailureValues = std::array<FailureValue, kCriteria>;

/// A material's allowables ready for evaluation: strengths with their defaults applied, strain
/// allowables and Tsai-Wu coefficients.
struct FailureModel {
  bool isotropic = false;
  double Xt = 0, Xc = 0, Yt = 0, Yc = 0, Zt = 0, Zc = 0, S21 = 0, S13 = 0, S23 = 0;        // [Pa]
  double e1t = 0, e1c = 0, e2t = 0, e2c = 0, e3t = 0, e3c = 0, g12 = 0, g13 = 0, g23 = 0;  // allowable strains
  double F1 = 0, F2 = 0, F3 = 0;                                                           // [1/Pa]
  double F11 = 0, F22 = 0, F33 = 0, F12 = 0, F13 = 0, F23 = 0;                             // [1/Pa^2]
  double F44 = 0, F55 = 0, F66 = 0;                                                        // [1/Pa^2]
  double E = 0, nu = 0;  // isotropic: Young's modulus [Pa] and Poisson's ratio (principal strains)
  // Reciprocals for the evaluation loop (make_failure_model fills them), by Voigt component (11, 22,
  // 33, 23, 13, 12): allowables in tension (t; the shears too) and compression (c).
  std::array<double, 6> inv_stress_t{}, inv_stress_c{}, inv_strain_t{}, inv_strain_c{};
};

/// The failure model of a material with a complete set of strengths (strength_gaps empty); throws
/// InputError naming the material otherwise, or when validate_strengths fails.
FailureModel make_failure_model(const Material& m);

/// Every criterion at one point from the material-frame stresses [Pa] and strains (Voigt order
/// (11, 22, 33, 23, 13, 12), engineering shear strains).
FailureValues evaluate_failure(const FailureModel& f, const Vector6d& stress, const Vector6d& strain);

/// Principal values of a symmetric tensor given in Voigt order, largest first.
std::array<double, 3> principal_values(const Vector6d& voigt);

/// Which layer (ply, core) each element belongs to, for the per-layer summary and the outputs.
struct StrengthLayers {
  struct Layer {
    std::string name;    // layer name, e.g. "box_0"
    std::string region;  // longer description for messages and the CSV, e.g. "segment 2, layer 0 'box_0'"
  };
  std::vector<int> element_layer;  // layer index of each element
  std::vector<Layer> layers;
};

/// Default grouping when the caller has none: the VABS layer id of each element when every element
/// has one, otherwise the material.
StrengthLayers default_layers(const SectionMesh& mesh);

/// The smallest strength ratio of one criterion over a set of points, and where it is.
struct CriticalPoint {
  double ratio = kNoFailure;
  double index = std::numeric_limits<double>::quiet_NaN();  // index at that point
  int element = -1;                                         // -1: no point of the set evaluates the criterion or fails by it
  int point = -1;                                           // evaluation point (SectionStrength::point_x)
  Vector2d x = Vector2d::Zero();                            // (x2, x3) of the point [m]
};

/// One element's results for one load case: per criterion the smallest ratio over the element's
/// integration points and nodes, and the index at that point.
struct ElementStrength {
  std::array<double, kCriteria> ratio;
  std::array<double, kCriteria> index;
  std::array<int, kCriteria> point;  // evaluation point of that minimum (-1 when not evaluated)
  /// The point of the smallest ratio over all criteria; -1 for a material without strengths (see
  /// SectionStrength::report_point).
  int critical_point = -1;
  bool evaluated = false;  // the material has strengths
};

struct LoadCase {
  Vector6d loads = Vector6d::Zero();                              // (F1, F2, F3, M1, M2, M3) [N, N m] at the section-frame origin
  double azimuth_deg = std::numeric_limits<double>::quiet_NaN();  // where the case comes from (NaN: none)
};

struct LoadCaseStrength {
  LoadCase load;
  std::vector<ElementStrength> elements;                     // empty when only the summary was asked for
  std::array<CriticalPoint, kCriteria> critical;             // over the whole section
  std::vector<std::array<CriticalPoint, kCriteria>> layers;  // per layer (StrengthLayers order)
  /// Smallest ratio over a set of criteria (e.g. both Hashin modes).
  const CriticalPoint& worst(std::span<const Criterion> of) const;
};

/// The failure analysis of one solved section. Built once (six recoveries); each load case is then
/// a combination of the unit-load fields and one pass of the criteria over all points. Thread-safe
/// for concurrent evaluate() calls.
class SectionStrength {
 public:
  /// `layers` empty: default_layers(solver.mesh()). Throws InputError (naming `source`) for invalid
  /// strengths or a layer list that does not match the mesh.
  explicit SectionStrength(const SectionSolver& solver, StrengthLayers layers = {}, const std::string& source = "");
  ~SectionStrength();
  SectionStrength(SectionStrength&&) noexcept;
  SectionStrength& operator=(SectionStrength&&) noexcept;

  /// Per-element results and the summaries. Throws InputError for loads that are not finite.
  LoadCaseStrength evaluate(const LoadCase& load, bool per_element = true) const;
  /// The same for many load cases in one pass over the section (faster than one call per case: the
  /// unit-load fields are read once). Results are those of evaluate() case by case.
  std::vector<LoadCaseStrength> evaluate(std::span<const LoadCase> cases, bool per_element = true) const;

  /// The point whose stresses the outputs report for an element: its critical point, or for a
  /// material without strengths the point with the largest von Mises stress.
  int report_point(const ElementStrength& r, int element, const Vector6d& loads) const;
  /// Strains and stresses (both frames) at one evaluation point for the given loads.
  PointField point_field(const Vector6d& loads, int point) const;
  /// All points, as SectionSolver::recover returns them (gauss then nodes), from the unit fields.
  RecoveredFields fields(const Vector6d& loads) const;

  /// The mesh of the solved section.
  const SectionMesh& mesh() const;
  /// The layers the results are summarised over (given, or default_layers of the mesh).
  const StrengthLayers& layers() const;
  int points() const;  // evaluation points (integration points and nodes)
  /// The element an evaluation point (0 .. points() - 1) belongs to.
  int point_element(int point) const;
  Vector2d point_x(int point) const;   // (x2, x3) [m]
  bool evaluated(int material) const;  // the material has strengths
  /// "material 5 (nickel): no strengths (Xt, Xc, S missing): no failure index", once per material the
  /// mesh uses, and strength_warnings of those that have strengths.
  const std::vector<std::string>& warnings() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The one-call entry point: a solved section and its load cases to per-ply results (per element,
/// per layer and over the section, for every criterion).
std::vector<LoadCaseStrength> analyse_strength(const SectionSolver& solver, std::span<const LoadCase> cases,
                                               const StrengthLayers& layers = {});

/// Smallest ratio per element over all criteria and load cases: what the section picture shows.
struct StrengthEnvelope {
  std::vector<double> ratio;                   // per element (+inf: never fails or not evaluated)
  std::vector<char> evaluated;                 // per element: the material has strengths
  CriticalPoint critical;                      // the overall critical point
  Criterion criterion = Criterion::MaxStress;  // of the critical point
  int load_case = -1;                          // of the critical point
  /// Folds in the results of load case `load_case` (with per-element results): each element's smallest ratio
  /// over the criteria, and the critical point, criterion and case when its ratio is below the one so far.
  void add(const LoadCaseStrength& r, int load_case);
};

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
