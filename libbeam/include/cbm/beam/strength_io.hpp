#pragma once
// Files of the strength analysis (FORMATS.md section 10): load-case CSV files in, the JSON summary and
// the per-element CSV out; a blade's stations (and, with azimuths, a revolution) summarised along the
// span.
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "cbm/beam/strength.hpp"

namespace cbm::beam {

/// Load cases of a CSV file: one a row, six columns F1 F2 F3 M1 M2 M3 [N, N m] (beam frame, about
/// the section origin), separated by commas, semicolons or blanks. Blank lines and lines starting
/// with '#' are skipped; a first row that is not numeric is a header. A row with another number of
/// columns, a value that is not a finite number, or a file without rows is an InputError naming the
/// file, the line and the column.
std::vector<LoadCase> read_load_cases(const std::string& path);
std::vector<LoadCase> parse_load_cases(const std::string& text, const std::string& source);

/// Section loads along a blade: one row per station and load case, `r F1 F2 F3 M1 M2 M3` (r = r/R of
/// the station) or `r psi_deg F1 F2 F3 M1 M2 M3` (the azimuth of the case, as a periodic response
/// gives them). Same rules as read_load_cases; the column count (7 or 8) is that of the first row.
struct StationLoadCase {
  double r = 0.0;  // r/R [-]
  LoadCase load;
  int line = 0;  // line in the file (for messages)
};
/// Reads the station load cases of the file `path`, or of `text` with `source` naming it in messages.
std::vector<StationLoadCase> read_station_load_cases(const std::string& path);
std::vector<StationLoadCase> parse_station_load_cases(const std::string& text, const std::string& source);

/// All load cases of one section. Per-element rows go to `csv` (if not null, header first) as each
/// block of cases is evaluated (up to 32 at a time), so memory is that of one block; the returned
/// summaries keep no elements.
struct SectionStrengthRun {
  std::vector<LoadCaseStrength> cases;  // critical and per-layer results; `elements` empty
  StrengthEnvelope envelope;            // smallest ratio per element over all cases and criteria
};
/// Evaluates `cases` in order (load case k = index in `cases`), in blocks of up to 32 cases per pass over the
/// section: the header and each block's per-element rows go to `csv` when given, and fold into the envelope.
SectionStrengthRun run_strength(const SectionStrength& s, std::span<const LoadCase> cases, std::ostream* csv = nullptr);

/// The CSV columns: load_case, element (0-based), region, layer, material, x2, x3 (the element's
/// critical point), stresses and strains there in the material and the beam frame, then each
/// criterion's index and ratio (empty where the material has no strengths; inf: never fails), and
/// the element's smallest ratio with its criterion.
void write_strength_csv_header(std::ostream& out);
void write_strength_csv_rows(const SectionStrength& s, const LoadCaseStrength& r, int load_case, std::ostream& out);

/// `DIR/<name>_strength.json` of FORMATS.md section 10: per load case the loads, the smallest
/// strength ratio per criterion (hashin = the smaller of its fibre and matrix modes) and the critical
/// point of each (element, layer, material, x2, x3, plus region, strength_ratio, index and, for
/// hashin, mode); per layer the same; and over all cases. Ratios that never fail are null.
std::string strength_json(const SectionStrength& s, const SectionStrengthRun& run, int indent = 2);

/// One station of a blade analysis, or of a revolution with the azimuths in the load cases (the
/// section's SectionStrength need not outlive it: its JSON is kept instead).
struct StationStrength {
  double r = 0.0;            // r/R [-]
  std::string name;          // section name
  SectionStrengthRun run;    // summaries of its load cases
  std::string section_json;  // strength_json of the station
};

/// One station's load cases evaluated (per-element rows to `csv` if not null) and its JSON kept: what
/// cbm blade --loads does at each station, and what a periodic response would do with the section
/// loads of every analysed station over the revolution (azimuths in the load cases).
StationStrength station_strength(double r, const std::string& name, const SectionStrength& s, std::span<const LoadCase> cases,
                                 std::ostream* csv = nullptr);

/// The blade summary: every station's strength_json (under "stations", with r and name), and the
/// smallest ratio per criterion over the blade with where it is (r, station, load case, psi_deg when
/// the cases have azimuths, element, layer, material, x2, x3).
std::string blade_strength_json(std::span<const StationStrength> stations, int indent = 2);

/// The five criteria of the JSON summary, and the Criterion values each takes the minimum of.
struct SummaryCriterion {
  const char* key;  // "max_stress", "max_strain", "tsai_hill", "tsai_wu", "hashin"
  std::vector<Criterion> of;
};
/// The five summary criteria in the order the JSON lists them (hashin: HashinFibre and HashinMatrix).
const std::vector<SummaryCriterion>& summary_criteria();

}  // namespace cbm::beam

namespace cbm {
using namespace cbm::beam;  // libbeam's names are reachable as cbm::X too
}  // namespace cbm
