#pragma once
// One sample from its draws to its outputs. Per station only what the draws change is recomputed:
// nothing (the baseline properties) when no draw acts there; the numeric work on the kept mesh,
// pattern and symbolic factorisation (SectionReanalysis) when material constants or ply angles
// change; a new mesh and a fresh solve when a layer thickness changes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cbm/beam/reanalysis.hpp"
#include "cbm/mc/baseline.hpp"
#include "cbm/mc/design.hpp"
#include "cbm/mc/stage.hpp"

namespace cbm::mc {

struct SampleResult {
  int id = 0;
  bool ok = false;
  std::string error;  // why the sample failed (numerical), empty when ok
  Outputs outputs;
  double wall_s = 0.0;                             // [s]
  double sections_s = 0.0;                         // of which the sections [s]
  int remeshed = 0, refactorised = 0, reused = 0;  // stations by how they were computed
};

/// Not thread-safe: one per worker thread (it owns the kept factorisations). Results do not depend
/// on which evaluator computes a sample or on what it computed before.
class Evaluator {
 public:
  Evaluator(const Study& study, const Baseline& baseline, const Design& design,
            const std::vector<std::unique_ptr<Stage>>& stages);
  /// Sample `id` (its row of the design): its sections (each blade's with per-blade draws), the baseline rotor with
  /// them and the drawn blade properties, then every stage in chain order. A cbm::NumericalError gives a failed
  /// result (ok false, the message in `error`, no outputs); other exceptions propagate.
  SampleResult run(int id);
  /// The sample's section properties only (tests, benchmarks), of blade `blade` (0-based; per-blade
  /// draws).
  std::vector<SectionProperties> sections(int id, SampleResult* stats = nullptr, int blade = 0);

 private:
  const Study& study_;
  const Baseline& baseline_;
  const Design& design_;
  const std::vector<std::unique_ptr<Stage>>& stages_;
  std::vector<std::optional<SectionReanalysis>> reuse_;  // per station, built on first use
};

/// Inputs of a sample as (name, value) in design order (the `inputs` of its database row).
Outputs sample_inputs(const Design& design, int id);

}  // namespace cbm::mc
