// Study file reader (FORMATS.md section 8).
#include "cbm/mc/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "cbm/core/strict_yaml.hpp"
#include "cbm/error.hpp"

namespace cbm::mc {
namespace {

namespace fs = std::filesystem;

// The keys of a study file at each level (unknown keys: a warning with the nearest known key).
KeySchema study_schema() {
  KeySchema k;
  k.add("", {"rotor", "samples", "sampling", "seed", "stages", "parameters"});
  k.add("parameters[]", {"material", "layer", "blade_property", "property", "distribution", "cov", "sd", "sd_deg", "min", "max",
                         "per_station", "per_blade"});
  return k;
}

// Limits of the study values. An angle's standard deviation [deg]: beyond kAngleSdWarn the draws
// cross the neighbouring ply directions of a usual layup (0/+-45/90, 45 deg apart: a 10 deg SD puts
// 1 draw in 1000 past +-33 deg), beyond kAngleSdMax the distribution no longer describes a layup's
// angle (a normal of 45 deg SD covers every direction). A relative standard deviation [-]: beyond
// kCovWarn zero is less than 3.3 SD below the mean, so normal draws of a positive constant reach it
// (at 0.3 one in 2300; the design refuses such samples), beyond kCovMax it is the spread of a guess,
// not of a material (or a percentage written for a fraction). Samples: each one is a blade analysis of seconds, so 1e6 are days
// on a cluster; the design holds samples x parameters numbers before the first one runs.
constexpr double kAngleSdWarn = 10.0, kAngleSdMax = 45.0;  // [deg]
constexpr double kCovWarn = 0.3, kCovMax = 1.0;            // [-]
constexpr double kMaxSamples = 1e6;

struct PropertyName {
  const char* key;
  Property p;
};
constexpr PropertyName kProperties[] = {{"E", Property::E},
                                        {"nu", Property::nu},
                                        {"E_1", Property::E_1},
                                        {"E_2", Property::E_2},
                                        {"E_3", Property::E_3},
                                        {"G_12", Property::G_12},
                                        {"G_13", Property::G_13},
                                        {"G_23", Property::G_23},
                                        {"nu_12", Property::nu_12},
                                        {"nu_13", Property::nu_13},
                                        {"nu_23", Property::nu_23},
                                        {"rho", Property::rho},
                                        {"orientation", Property::Orientation},
                                        {"thickness", Property::Thickness},
                                        {"mass_scale", Property::MassScale},
                                        {"stiffness_scale", Property::StiffnessScale},
                                        {"pitch_offset_deg", Property::PitchOffset}};

bool is_blade_property(Property p) {
  return p == Property::MassScale || p == Property::StiffnessScale || p == Property::PitchOffset;
}

/// A flag of a parameter: true or false.
bool flag(const StrictYaml& ctx, const YAML::Node& n, const std::string& path) {
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    ctx.fail(path, "expected true or false");
  }
  return false;
}

// The size of the scatter: an angle's standard deviation (sd_deg or sd, or that of a uniform
// min..max: (max - min) / sqrt(12)) and a relative standard deviation against the limits above.
void check_spread(const StrictYaml& ctx, const YAML::Node& n, const Parameter& p) {
  if (p.property == Property::Orientation) {
    const bool bounds = p.min && p.max;
    const double sd = bounds ? (*p.max - *p.min) / std::sqrt(12.0) : p.sd.value_or(0.0);
    const std::string key = p.item + (bounds ? "" : n["sd_deg"] ? ".sd_deg" : ".sd");
    const std::string what = bounds ? fmt::format("min..max {}..{} deg (a standard deviation of {:.3g} deg)", *p.min, *p.max, sd)
                                    : fmt::format("a standard deviation of {} deg", sd);
    if (sd > kAngleSdMax)
      ctx.fail(key, fmt::format("{} is beyond {} deg: no longer the scatter of a ply angle (is it in radians or a "
                                "typo?)",
                                what, kAngleSdMax));
    if (sd > kAngleSdWarn)
      ctx.warn(
          fmt::format("{}: {} is large for a fibre angle (above {} deg the draws reach the neighbouring ply "
                      "directions)",
                      key, what, kAngleSdWarn));
  }
  if (p.cov) {
    if (*p.cov > kCovMax)
      ctx.fail(p.item + ".cov", fmt::format("{} is a relative standard deviation above {:.0f} % (cov is a fraction: "
                                            "0.07 for 7 %)",
                                            *p.cov, 100 * kCovMax));
    if (*p.cov > kCovWarn)
      ctx.warn(
          fmt::format("{}.cov: {} is a wide scatter (above {:.0f} %, normal draws of a positive constant "
                      "reach zero and such samples are refused)",
                      p.item, *p.cov, 100 * kCovWarn));
  }
}

Parameter parse_parameter(const StrictYaml& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap()) ctx.fail(path, "a parameter is a mapping {material or layer, property, distribution, ...}");
  Parameter p;
  const int targets = (n["material"] ? 1 : 0) + (n["layer"] ? 1 : 0) + (n["blade_property"] ? 1 : 0);
  if (targets > 1) ctx.fail(path, "give one of material, layer or blade_property");
  if (targets == 0) ctx.fail(path, "missing 'material', 'layer' or 'blade_property'");
  std::string prop;
  if (n["blade_property"]) {
    p.target = TargetKind::BladeProperty;
    if (n["property"]) ctx.fail(path + ".property", "a blade_property names its property itself");
    prop = p.name = ctx.text(n["blade_property"], path + ".blade_property");
    const auto bp = std::find_if(std::begin(kProperties), std::end(kProperties), [&](const auto& q) { return prop == q.key; });
    if (bp == std::end(kProperties) || !is_blade_property(bp->p))
      ctx.fail(path + ".blade_property",
               fmt::format("unknown blade property '{}' (mass_scale, stiffness_scale, pitch_offset_deg)", prop));
    p.property = bp->p;
  } else {
    p.target = n["material"] ? TargetKind::Material : TargetKind::Layer;
    p.name = ctx.text(n[p.target == TargetKind::Material ? "material" : "layer"],
                      path + (p.target == TargetKind::Material ? ".material" : ".layer"));
    if (!n["property"]) ctx.fail(path, "missing 'property'");
    prop = ctx.text(n["property"], path + ".property");
  }
  const auto it = std::find_if(std::begin(kProperties), std::end(kProperties), [&](const auto& q) { return prop == q.key; });
  if (it == std::end(kProperties) || (p.target != TargetKind::BladeProperty && is_blade_property(it->p)))
    ctx.fail(path + ".property", fmt::format("unknown property '{}' (E_1, E_2, E_3, G_12, G_13, G_23, nu_12, nu_13, "
                                             "nu_23, rho, E, nu of a material; orientation, thickness of a layer)",
                                             prop));
  p.property = it->p;
  const bool layer_prop = p.property == Property::Orientation || p.property == Property::Thickness;
  if (p.target == TargetKind::Layer && !layer_prop)
    ctx.fail(path + ".property", fmt::format("'{}' is a material constant: use material: NAME (a layer has orientation "
                                             "and thickness)",
                                             prop));
  if (p.target == TargetKind::Material && layer_prop)
    ctx.fail(path + ".property", fmt::format("'{}' belongs to a layer: use layer: NAME", prop));
  p.item = fmt::format("{} ({} {})", path, p.name, prop);

  if (!n["distribution"]) ctx.fail(p.item, "missing 'distribution' (normal or uniform)");
  const std::string dist = ctx.text(n["distribution"], p.item + ".distribution");
  if (dist == "normal")
    p.distribution = Distribution::Normal;
  else if (dist == "uniform")
    p.distribution = Distribution::Uniform;
  else
    ctx.fail(p.item + ".distribution", fmt::format("unknown distribution '{}' (normal or uniform)", dist));

  if (n["cov"]) p.cov = ctx.number(n["cov"], p.item + ".cov");
  if (n["sd"] && n["sd_deg"]) ctx.fail(p.item, "give sd or sd_deg, not both");
  if (n["sd"]) p.sd = ctx.number(n["sd"], p.item + ".sd");
  if (n["sd_deg"]) {
    if (p.property != Property::Orientation) ctx.fail(p.item + ".sd_deg", "only for orientation (use cov or sd)");
    p.sd = ctx.number(n["sd_deg"], p.item + ".sd_deg");
  }
  if (n["min"]) p.min = ctx.number(n["min"], p.item + ".min");
  if (n["max"]) p.max = ctx.number(n["max"], p.item + ".max");
  if (n["per_station"]) p.per_station = flag(ctx, n["per_station"], p.item + ".per_station");
  if (n["per_blade"]) p.per_blade = flag(ctx, n["per_blade"], p.item + ".per_blade");
  if (p.per_station && p.target == TargetKind::BladeProperty)
    ctx.fail(p.item + ".per_station", "a blade_property acts on the whole blade (use per_blade for one draw per blade)");
  if (p.cov && p.property == Property::PitchOffset) ctx.fail(p.item + ".cov", "a pitch offset has no relative scatter: give sd");
  if (p.cov && *p.cov < 0) ctx.fail(p.item + ".cov", fmt::format("must not be negative, got {}", *p.cov));
  if (p.sd && *p.sd < 0) ctx.fail(p.item + (n["sd_deg"] ? ".sd_deg" : ".sd"), fmt::format("must not be negative, got {}", *p.sd));
  if (p.cov && p.property == Property::Orientation) ctx.fail(p.item + ".cov", "an angle has no relative scatter: give sd_deg");
  const int spreads = (p.cov ? 1 : 0) + (p.sd ? 1 : 0);
  const bool bounds = p.min || p.max;
  if (p.distribution == Distribution::Normal) {
    if (bounds) ctx.fail(p.item, "min/max are for a uniform distribution");
    if (spreads != 1)
      ctx.fail(p.item, p.property == Property::Orientation ? "a normal distribution needs sd_deg"
                                                           : "a normal distribution needs cov (or sd)");
  } else {
    if (bounds && spreads) ctx.fail(p.item, "a uniform distribution takes min and max, or one of cov/sd/sd_deg");
    if (!bounds && spreads != 1) ctx.fail(p.item, "a uniform distribution needs min and max (or cov, sd, sd_deg)");
    if (bounds && !(p.min && p.max)) ctx.fail(p.item, "a uniform distribution needs both min and max");
    if (bounds && !(*p.min < *p.max)) ctx.fail(p.item, fmt::format("min {} must be below max {}", *p.min, *p.max));
    if (bounds && must_be_positive(p.property) && *p.min <= 0)
      ctx.fail(p.item + ".min", fmt::format("{} must stay positive, min is {}", prop, *p.min));
  }
  check_spread(ctx, n, p);
  if ((p.cov && *p.cov == 0) || (p.sd && *p.sd == 0)) ctx.warn(fmt::format("{}: zero scatter, the value stays nominal", p.item));
  return p;
}

}  // namespace

const char* to_string(Sampling s) { return s == Sampling::Lhs ? "lhs" : "random"; }
const char* to_string(StageKind s) {
  switch (s) {
    case StageKind::Sections: return "sections";
    case StageKind::Fanplot: return "fanplot";
    case StageKind::Hover: return "hover";
    case StageKind::Flight: return "flight";
  }
  return "?";
}
const char* to_string(Distribution d) { return d == Distribution::Normal ? "normal" : "uniform"; }
const char* to_string(Property p) {
  for (const auto& q : kProperties)
    if (q.p == p) return q.key;
  return "?";
}
bool must_be_positive(Property p) {
  switch (p) {
    case Property::nu:
    case Property::nu_12:
    case Property::nu_13:
    case Property::nu_23:
    case Property::PitchOffset:
    case Property::Orientation: return false;
    default: return true;
  }
}

bool has_stage(const Study& s, StageKind k) { return std::find(s.stages.begin(), s.stages.end(), k) != s.stages.end(); }

Study parse_study(const std::string& text, const std::string& source, const fs::path& base_dir) {
  Study st;
  st.source = source;
  const StrictYaml ctx(source, &st.warnings);
  const YAML::Node root = parse_strict_yaml(ctx, text);
  study_schema().check(root, ctx);

  if (!root["rotor"]) ctx.fail("rotor", "missing (the baseline rotor file)");
  const fs::path rotor = ctx.text(root["rotor"], "rotor");
  st.rotor = rotor.is_absolute() ? rotor : base_dir / rotor;
  if (!fs::is_regular_file(st.rotor)) ctx.fail("rotor", "cannot read " + st.rotor.string());

  if (!root["samples"]) ctx.fail("samples", "missing");
  const double n = ctx.number(root["samples"], "samples");
  if (!(n >= 1) || n != std::floor(n) || n > kMaxSamples)
    ctx.fail("samples",
             fmt::format("must be a positive whole number (at most {:g}), got {}", kMaxSamples, root["samples"].Scalar()));
  st.samples = static_cast<int>(n);

  const std::string sampling = root["sampling"] ? ctx.text(root["sampling"], "sampling") : "lhs";
  if (sampling == "lhs")
    st.sampling = Sampling::Lhs;
  else if (sampling == "random")
    st.sampling = Sampling::Random;
  else
    ctx.fail("sampling", fmt::format("unknown sampling '{}' (lhs or random)", sampling));

  if (!root["seed"]) ctx.fail("seed", "missing (the design is fixed by the seed)");
  const double seed = ctx.number(root["seed"], "seed");
  if (!(seed >= 0) || seed != std::floor(seed) || seed > 9007199254740992.0)
    ctx.fail("seed", fmt::format("must be a whole number >= 0, got {}", root["seed"].Scalar()));
  st.seed = static_cast<std::uint64_t>(seed);

  const YAML::Node stages = root["stages"];
  if (!stages) {
    st.stages = {StageKind::Sections};
  } else {
    if (!stages.IsSequence() || stages.size() == 0)
      ctx.fail("stages", "expected a non-empty list (sections, fanplot, hover, flight)");
    std::set<StageKind> seen;
    for (std::size_t i = 0; i < stages.size(); ++i) {
      const std::string item = fmt::format("stages[{}]", i);
      const std::string s = ctx.text(stages[i], item);
      StageKind k;
      if (s == "sections")
        k = StageKind::Sections;
      else if (s == "fanplot")
        k = StageKind::Fanplot;
      else if (s == "hover")
        k = StageKind::Hover;
      else if (s == "flight")
        k = StageKind::Flight;
      else
        ctx.fail(item, fmt::format("unknown stage '{}' (sections, fanplot, hover, flight)", s));
      if (!seen.insert(k).second) ctx.fail(item, fmt::format("stage '{}' listed twice", s));
    }
    st.stages.assign(seen.begin(), seen.end());  // chain order
  }

  const YAML::Node params = root["parameters"];
  if (!params || !params.IsSequence() || params.size() == 0)
    ctx.fail("parameters", "expected a non-empty list of uncertain parameters");
  for (std::size_t i = 0; i < params.size(); ++i)
    st.parameters.push_back(parse_parameter(ctx, params[i], fmt::format("parameters[{}]", i)));
  for (std::size_t i = 0; i < st.parameters.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const Parameter &a = st.parameters[i], &b = st.parameters[j];
      if (a.target == b.target && a.name == b.name && a.property == b.property)
        ctx.fail(a.item, fmt::format("the same property as parameters[{}]", j));
    }
  return st;
}

Study read_study(const fs::path& file) {
  std::ifstream f(file);
  if (!f) throw InputError(file.string(), "", "cannot open the study file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_study(ss.str(), file.string(), file.parent_path());
}

}  // namespace cbm::mc
