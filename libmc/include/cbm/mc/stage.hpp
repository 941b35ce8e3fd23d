#pragma once
// Stages of a sample: each takes the sample's rotor model (and the sections' properties) and
// returns named scalar outputs. A stage is one class in stages.cpp plus a case in make_stages():
// sections, fanplot, hover (at the rotor file's hover thrust target, else its flight weight or trim
// thrust) and flight (the rotor file's flight condition, trimmed).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cbm/beam/section_properties.hpp"
#include "cbm/mc/baseline.hpp"
#include "cbm/mc/study.hpp"

namespace cbm::mc {

/// Named scalar outputs in the order the stages produce them ("r0.40/K11", "fanplot/flap2/per_rev@nominal").
using Outputs = std::vector<std::pair<std::string, double>>;

struct SampleModel {
  const dyn::RotorModel& rotor;                    // the baseline rotor with this sample's blade stations
  const std::vector<SectionProperties>& sections;  // this sample's sections, in Baseline::stations order
  const Baseline& baseline;                        // r, labels, file names
};

class Stage {
 public:
  /// Stages are owned and destroyed through std::unique_ptr<Stage>.
  virtual ~Stage() = default;
  /// Which stage this is.
  virtual StageKind kind() const = 0;
  /// Appends this stage's outputs. Throws cbm::NumericalError when the sample cannot be computed
  /// (it is then recorded as failed, with the message).
  virtual void run(const SampleModel& model, Outputs& out) const = 0;
};

/// The study's stages in chain order. A hover or flight stage on a rotor file without the blocks
/// they need is a cbm::InputError naming the study file.
std::vector<std::unique_ptr<Stage>> make_stages(const Study& study, const Baseline& baseline);

/// Output names of the sections stage for one station label, in order: K11..K66 and M11..M66 (upper
/// triangles), mass_center_x2/x3, shear_center_x2/x3, tension_center_x2/x3.
std::vector<std::string> section_output_names(const std::string& label);

}  // namespace cbm::mc
