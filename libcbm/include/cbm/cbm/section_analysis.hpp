#pragma once
// A layup file through the whole section chain in one call (read, mesh, solve), with the outputs of
// `cbm section` as library calls: the section result JSON, the picture, the VABS input file, and the
// strength of the section under load cases.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "cbm/beam/analysis.hpp"
#include "cbm/beam/section_properties.hpp"
#include "cbm/beam/strength.hpp"
#include "cbm/beam/strength_io.hpp"
#include "cbm/cbm/layup.hpp"
#include "cbm/cbm/section_builder.hpp"

namespace cbm {

/// The one-call entry point: reads the layup file (FORMATS.md section 1), meshes it with the default
/// mesh options (the file's mesh_resolution, linear elements) and returns its properties (name set).
/// Throws InputError naming the file and the item on bad input.
SectionProperties analyse_section(const std::string& layup_path);

/// The stages kept, for callers that want the mesh, the solver (3-D recovery, strength) or the
/// timings as well.
struct SectionAnalysis {
  SectionSpec spec;
  SectionModel model;
  SectionSolver solver;
  SectionProperties props;             // solver.properties() with the spec's name
  std::vector<std::string> warnings;   // the reader's and the mesher's, one line each
  double mesh_s = 0.0, solve_s = 0.0;  // wall times of topology + mesh and of the solve [s]
};
/// Reads the layup file, meshes it with `options` and solves it, keeping every stage. Throws InputError
/// naming the file and the item on bad input (a directory included).
SectionAnalysis analyse_section(const std::string& layup_path, const MeshOptions& options);
/// The same from a layup already read (SectionSpec::warnings are carried over).
SectionAnalysis analyse_section(SectionSpec spec, const MeshOptions& options);

/// `cbm section`'s files in `dir` (created if needed): <name>.json (FORMATS.md section 4), <name>.svg
/// and with `export_vabs` <name>.sg. Returns the paths written.
std::vector<std::filesystem::path> write_section_outputs(const SectionAnalysis& section, const std::filesystem::path& dir,
                                                         bool export_vabs = false);

/// Ply stresses, failure indices and strength ratios of the section for the load cases (FORMATS.md
/// section 10), strength layers from the section's regions; with `base` not empty also writes
/// <base>_strength.json, .csv (per element) and .svg.
struct SectionStrengthResult {
  SectionStrength strength;
  SectionStrengthRun run;
  std::vector<std::string> warnings;  // materials without strengths, suspicious strengths
  double seconds = 0.0;               // recovery, criteria and CSV [s]
};
/// Evaluates the load cases on the section (run_strength); with `base` the per-element CSV is written as the
/// cases run, then the JSON and the picture. Throws InputError for invalid strengths, non-finite loads or
/// output files that cannot be written.
SectionStrengthResult section_strength(const SectionAnalysis& section, std::span<const LoadCase> cases,
                                       const std::string& base = "");

/// Creates a directory (and its parents); failure is an InputError naming it and `item` (the option
/// or key that gave it).
std::filesystem::path make_output_dir(const std::filesystem::path& dir, const std::string& item = "-o");

}  // namespace cbm
