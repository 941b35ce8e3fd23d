#pragma once
// The design of a study: every draw of every sample, fixed by the seed before any sample runs, and
// what one sample's draws mean for each station.
//
// Non-positive constants are refused, not clipped: every drawn value is checked when the design is
// made, and a draw that makes a modulus, a density or a thickness zero or negative (or a material
// not positive definite, e.g. through Poisson ratios) is a cbm::InputError naming the study file,
// the parameter, the sample and the value. So no sample fails later because of its inputs, and no
// sample is silently changed: a clipped normal would no longer have the mean and SD the file asks
// for. (A normal with cov 0.12 stays positive for any draw of this generator: |z| < 8.3 for random
// sampling and < 9.1 for 1000 LHS samples; the check matters for larger covs.)
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cbm/beam/material.hpp"
#include "cbm/mc/baseline.hpp"
#include "cbm/mc/study.hpp"

namespace cbm::mc {

/// One random dimension of the design.
struct Dimension {
  int parameter = 0;  // index into Study::parameters
  int station = -1;   // station index of a per-station draw; -1: applies at every station
  int blade = -1;     // blade (0-based) of a per-blade draw; -1: every blade
  std::string name;   // input name: "ht_carbon/E_1", "box_45/orientation", "r0.40/box_45/orientation"
  Distribution distribution = Distribution::Normal;
  double nominal = 0.0;       // the file's value (layers: at the first station that has the layer)
  double sd = 0.0;            // normal: standard deviation [property unit]
  double lo = 0.0, hi = 0.0;  // uniform: bounds [property unit]
  /// The drawn value for a point u in (0, 1): nominal + sd Phi^-1(u), or lo + (hi - lo) u.
  double value(double u) const;
};

struct Design {
  std::vector<Dimension> dims;
  Eigen::MatrixXd values;  // samples x dims, drawn values [property units]
  /// Number of samples (rows of values).
  int samples() const { return static_cast<int>(values.rows()); }
};

/// Builds and checks the design (see above).
Design make_design(const Study& study, const Baseline& baseline);

/// What one sample changes at one station.
struct StationInputs {
  std::vector<Material> materials;         // the mesh's materials, drawn ones rebuilt
  std::vector<double> orientation_offset;  // per layer name of the station [deg]
  std::vector<double> thickness_factor;    // per layer name of the station [-]
  bool materials_changed = false, angles_changed = false, thickness_changed = false;
};

/// The sample's blade properties (per-blade draws as blade_differences; draws for every blade
/// scale the rotor's blade itself, and any blade's own stations) applied to a rotor with the sample's
/// sections.
void apply_blade_properties(const Study& study, const Design& design, int sample, dyn::RotorModel& rotor);

/// The sample's inputs at every station (InputError naming the material if its drawn constants
/// are not admissible).
/// `blade`: the blade (0-based) whose per-blade draws apply (the draws for every blade always do).
std::vector<StationInputs> station_inputs(const Study& study, const Baseline& baseline, const Design& design, int sample,
                                          int blade = 0);

/// True when some material or layer is drawn per blade: every blade of a sample has its own sections.
bool per_blade_sections(const Study& study);

}  // namespace cbm::mc
