#pragma once
// Statistics of the stored samples (summary.json): computed from the rows in id order, so an
// interrupted and resumed run gives the numbers of an uninterrupted one, bit for bit.
#include <filesystem>
#include <string>
#include <vector>

#include "cbm/mc/store.hpp"

namespace cbm::mc {

struct OutputStats {
  std::string name;
  int n = 0;                               // samples that have this output
  double mean = 0.0, sd = 0.0;             // sd with the n - 1 denominator
  double cov = 0.0;                        // sd / |mean|; NaN when mean = 0 (written as null)
  double p05 = 0.0, p50 = 0.0, p95 = 0.0;  // linear interpolation between order statistics
  std::vector<double> values;              // in id order
};

struct Summary {
  int samples = 0;  // successful samples
  int failed = 0;
  std::vector<int> failed_ids;
  std::vector<OutputStats> outputs;  // names in order of first appearance (id order)
  /// The statistics of the output `name`; null when no successful sample has it.
  const OutputStats* find(const std::string& name) const;
};

/// Percentile q in [0, 1] of sorted values, linear between order statistics ((n - 1) q, as numpy's default).
double percentile(const std::vector<double>& sorted, double q);

/// The statistics of the rows, in their order: failed rows counted (with their ids), the successful ones' outputs
/// collected per name in order of first appearance, then mean, sd, cov and the 5, 50 and 95 % percentiles.
Summary summarise(const std::vector<StoredSample>& rows);

/// {"samples": n, "outputs": {"<name>": {"mean", "sd", "cov", "p05", "p50", "p95"}}} (FORMATS.md
/// section 8), plus "failed" and "failed_ids" when samples failed and "n" on outputs that fewer
/// samples have (a mode label that not every sample has).
/// Beside them `units` (the unit of every output name, output_unit) and `models` (models_json: the
/// baseline rotor's inflow, air and airfoil sources, defaults marked; "{}" when not given).
void write_summary_json(const Summary& s, const std::filesystem::path& file, const std::string& models_json = "{}");

/// The unit of a study output from its name (FORMATS.md section 8): K<ij> and M<ij> by the 6x6 block
/// (N, N m, N m^2; kg/m, kg, kg m), the suffixes _m, _deg, _hz, _W, and "-" for ratios (per_rev,
/// Fz/T, CT, figure_of_merit); "" when the name says nothing.
std::string output_unit(const std::string& name);

/// SD of the first k samples for k = 2..n (SD convergence), the n - 1 denominator.
std::vector<double> running_sd(const std::vector<double>& values);

}  // namespace cbm::mc
