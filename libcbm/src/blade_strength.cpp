// Strength along a blade (cbm/cbm/blade_strength.hpp).
#include "cbm/cbm/blade_strength.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "cbm/beam/analysis.hpp"
#include "cbm/beam/strength.hpp"
#include "cbm/cbm/strength_svg.hpp"
#include "cbm/core/threads.hpp"
#include "cbm/error.hpp"
#include "cbm/output_file.hpp"

namespace cbm {
namespace {
// A load row's r/R matches an analysed station within 1e-6 (positions written with six decimals) [-].
constexpr double kLoadRowStationMatch = 1e-6;
}  // namespace

BladeStrength write_blade_strength(const AnalysedBlade& ab, std::span<const StationLoadCase> rows, const std::string& loads_file,
                                   const std::filesystem::path& dir, int jobs) {
  BladeStrengthOptions o;
  o.jobs = jobs;
  return write_blade_strength(ab, rows, loads_file, dir, o);
}

BladeStrength write_blade_strength(const AnalysedBlade& ab, std::span<const StationLoadCase> rows, const std::string& loads_file,
                                   const std::filesystem::path& dir, const BladeStrengthOptions& options) {
  const int jobs = std::max(1, options.jobs);
  const std::size_t n = ab.stations.size();
  std::vector<std::vector<LoadCase>> cases(n);
  for (const StationLoadCase& row : rows) {
    std::size_t k = n;
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(ab.stations[i].r - row.r) <= kLoadRowStationMatch) k = i;
    if (k == n) {
      std::string list;
      for (const auto& st : ab.stations) list += (list.empty() ? "" : ", ") + fmt::format("{:g}", st.r);
      throw InputError(loads_file, fmt::format("line {}", row.line),
                       fmt::format("r = {:g} is not a station of {} (stations at r/R {})", row.r, ab.spec.source, list));
    }
    cases[k].push_back(row.load);
  }
  // The stations with loads, solved again (the blade analysis keeps the properties, not the solver).
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i)
    if (!cases[i].empty()) todo.push_back(i);
  BladeStrength result;
  std::vector<StationStrength>& out = result.stations;
  out.resize(todo.size());
  std::vector<std::vector<std::string>> warnings(todo.size());
  // One station per worker at a time; the first failing station in span order is rethrown.
  parallel_for(todo.size(), jobs, [&](std::size_t t, int) {
    const AnalysedStation& st = ab.stations[todo[t]];
    const std::string source = fmt::format("{} (station r = {:g})", ab.spec.source, st.r);
    const SectionSolver solver(st.model.mesh, source);
    const SectionStrength strength(solver, strength_layers(st.model), source);
    warnings[t] = strength.warnings();
    const std::string base = (dir / (st.props.name + "_strength")).string();
    std::ofstream csv = open_output(base + ".csv");
    const std::vector<LoadCase>& lc = cases[todo[t]];
    if (options.csv == StrengthCsvRows::AllCases) {
      out[t] = station_strength(st.r, st.props.name, strength, lc, &csv);
    } else {
      out[t] = station_strength(st.r, st.props.name, strength, lc, nullptr);
      // The critical case again with its elements (-1 when nothing has strengths: the first).
      const int k = std::max(0, out[t].run.envelope.load_case);
      write_strength_csv_header(csv);
      write_strength_csv_rows(strength, strength.evaluate(lc[static_cast<std::size_t>(k)], true), k, csv);
    }
    close_output(csv, base + ".csv");
    write_text_file(base + ".json", out[t].section_json + "\n");
    write_strength_svg(base + ".svg", st.model, strength, out[t].run);
  });
  std::vector<std::string> said;  // a blade's stations share their materials: each warning once
  for (const auto& ws : warnings)
    for (const std::string& w : ws) {
      const std::string key = w.substr(w.find(": material") == std::string::npos ? 0 : w.find(": material"));
      if (std::find(said.begin(), said.end(), key) != said.end()) continue;
      said.push_back(key);
      result.warnings.push_back(w);
    }
  write_text_file(dir / "blade_strength.json", blade_strength_json(out) + "\n");
  write_text_file(
      dir / "spanwise_strength.svg",
      spanwise_strength_svg(out, options.title.empty() ? ab.spec.name + ": smallest strength ratio per station" : options.title));
  return result;
}

}  // namespace cbm
