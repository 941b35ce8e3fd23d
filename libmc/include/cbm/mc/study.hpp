#pragma once
// Monte-Carlo study file (FORMATS.md section 8) as plain values.
//
// rotor: uh60a_rotor.yaml                 # baseline rotor, relative to the study file
// samples: 1000
// sampling: lhs                           # lhs | random
// seed: 1
// stages: [sections, fanplot]             # hover, flight: once `cbm hover` / `cbm flight` exist
// parameters:
//   - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}
//   - {layer: box_45, property: orientation, distribution: normal, sd_deg: 5.0}
//   - {blade_property: mass_scale, distribution: normal, cov: 0.01, per_blade: true}
//
// A parameter with per_blade: true is drawn for every blade of a sample, so the blades of a sample
// differ: a blade_property (mass_scale, stiffness_scale, pitch_offset_deg: FORMATS.md section 7's
// blade_differences), or a material or layer (every blade's sections are then analysed with its own
// draws). Without it one draw applies to every blade.
//
// Extensions beyond FORMATS.md (same keys style): `sd` (absolute standard deviation in the unit of
// the property), `min`/`max` for a uniform distribution (a uniform given `cov`, `sd` or `sd_deg`
// instead has the file's value as mean and that standard deviation, half-width sqrt(3) sd), and
// `per_station: true` (one draw per station that uses the material or layer instead of one per sample).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cbm::mc {

enum class Sampling { Lhs, Random };
/// Stages in chain order; a sample runs the listed ones (fanplot needs the sections' properties,
/// which every sample computes).
enum class StageKind { Sections, Fanplot, Hover, Flight };
enum class TargetKind { Material, Layer, BladeProperty };
enum class Distribution { Normal, Uniform };
/// Material constants (SONATA keys; E and nu of isotropic materials), then layer properties.
enum class Property {
  E,
  nu,
  E_1,
  E_2,
  E_3,
  G_12,
  G_13,
  G_23,
  nu_12,
  nu_13,
  nu_23,
  rho,  // material constants
  Orientation,
  Thickness,  // layer properties
  MassScale,
  StiffnessScale,
  PitchOffset  // blade properties (pitch offset [deg])
};

/// The names used in study files and messages (FORMATS.md section 8): "lhs", "random"; "sections", "fanplot",
/// "hover", "flight"; "normal", "uniform".
const char* to_string(Sampling s);
const char* to_string(StageKind s);
const char* to_string(Distribution d);
const char* to_string(Property p);  // the study-file key: "E_1", "orientation", ...
/// True for constants that must stay positive (moduli, density, thickness).
bool must_be_positive(Property p);

struct Parameter {
  TargetKind target = TargetKind::Material;
  std::string name;  // material or layer name; the property's key for a blade property
  Property property = Property::E_1;
  Distribution distribution = Distribution::Normal;
  std::optional<double> cov;       // relative standard deviation [-]
  std::optional<double> sd;        // absolute standard deviation [property unit; deg for orientation]
  std::optional<double> min, max;  // uniform bounds [property unit]
  bool per_station = false;        // one draw per station instead of one per sample
  bool per_blade = false;          // blade properties: one draw per blade instead of one per sample
  std::string item;                // "parameters[2] (ht_carbon E_1)", for messages
};

struct Study {
  std::string source;           // the study file (messages)
  std::filesystem::path rotor;  // absolute or relative to the working directory
  int samples = 0;
  Sampling sampling = Sampling::Lhs;
  std::uint64_t seed = 0;
  std::vector<StageKind> stages;  // chain order, no duplicates
  std::vector<Parameter> parameters;
  std::vector<std::string> warnings;  // unknown keys (ignored), suspicious values
};

/// Reads a study file; every problem is a one-line cbm::InputError naming the file, the key path
/// and what is wrong. Checks that need the rotor (material and layer names, nominal values) are made
/// when the baseline is loaded (baseline.hpp).
Study read_study(const std::filesystem::path& file);
Study parse_study(const std::string& yaml_text, const std::string& source, const std::filesystem::path& base_dir);

/// True when the study's stages include k.
bool has_stage(const Study& s, StageKind k);

}  // namespace cbm::mc
