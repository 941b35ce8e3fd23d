// The rotor-file block readers read_rotor plugs in (see rotor_blocks.hpp): the aeroelastic blocks of
// FORMATS.md section 7 and the non-structural mass of the blade.
#include "rotor_blocks.hpp"

#include <fmt/format.h>

#include "aero_io.hpp"

namespace cbm::rotor::detail {

using namespace cbm::dyn;

namespace {

void declare_aeroelastic_blocks(KeySchema& s) { declare_aero_keys(s); }

void read_aeroelastic_blocks(const YAML::Node& doc, const StrictYaml& y, RotorFile& f) {
  if (!has_aero_blocks(doc)) {
    if (read_gravity(doc, y))
      y.warn(
          "gravity: the file has no aero block, and only hover, flight and manoeuvres take the weight (modes and "
          "fan plots are in vacuo, without it)");
    return;
  }
  read_aero_blocks(doc, y, std::filesystem::path(y.file()).parent_path(), f);
}

void declare_nonstructural(KeySchema& s) {
  s.add_block("", "nonstructural_mass");
  s.add_block("blade", "nonstructural_mass");
  s.add_block("blade", "properties");
}

/// nonstructural_mass: a list of {r: [r0, r1], kg_per_m, x2, x3, torsional_inertia_kg_m} (distributed
/// over r/R) and {r: r0, kg, x2, x3, torsional_inertia_kg_m2} (lumped), at the rotor file's top level
/// or under blade; the torsional inertia is about the mass's own centre (FORMATS.md section 7).
void read_nonstructural(const YAML::Node& doc, const StrictYaml& y, RotorFile& f) {
  RotorModel& r = f.rotor;
  const bool top = static_cast<bool>(doc["nonstructural_mass"]);
  const bool under = doc["blade"] && doc["blade"].IsMap() && doc["blade"]["nonstructural_mass"];
  if (top && under) y.fail("nonstructural_mass", "given at the top level and under blade: keep one");
  if (!top && !under) return;
  const std::string key = top ? "nonstructural_mass" : "blade.nonstructural_mass";
  const YAML::Node list = top ? doc["nonstructural_mass"] : doc["blade"]["nonstructural_mass"];
  if (!list.IsSequence()) y.fail(key, "expected a list of {r, kg_per_m | kg, x2, x3}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", key, i);
    const YAML::Node e = list[i];
    if (!e.IsMap()) y.fail(p, "expected {r: [r0, r1], kg_per_m: ..., x2, x3} or {r: r0, kg: ..., x2, x3}");
    for (const auto& kv : e) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (k != "r" && k != "kg_per_m" && k != "kg" && k != "x2" && k != "x3" && k != "torsional_inertia_kg_m" &&
          k != "torsional_inertia_kg_m2")
        y.warn(fmt::format("unknown key '{}.{}' (ignored)", p, k));
    }
    NonstructuralMass n;
    if (!e["r"]) y.fail(p + ".r", "missing");
    if (e["r"].IsSequence()) {
      const std::vector<double> rr = y.list(e["r"], p + ".r", 2);
      n.r0 = rr[0], n.r1 = rr[1];
      if (!(n.r1 > n.r0)) y.fail(p + ".r", "need r0 < r1 (a lump takes one r and kg)");
      if (!e["kg_per_m"] || e["kg"]) y.fail(p, "a distribution over [r0, r1] takes kg_per_m");
      n.mass = y.required(e, "kg_per_m", p);
      if (e["torsional_inertia_kg_m2"])
        y.fail(p + ".torsional_inertia_kg_m2", "a distribution takes torsional_inertia_kg_m [kg m^2/m]");
      n.torsional_inertia = y.number_or(e, "torsional_inertia_kg_m", p, 0.0);
    } else {
      n.r0 = n.r1 = y.number(e["r"], p + ".r");
      if (!e["kg"] || e["kg_per_m"]) y.fail(p, "a lump at one r takes kg (a distribution takes r: [r0, r1] and kg_per_m)");
      n.mass = y.required(e, "kg", p);
      if (e["torsional_inertia_kg_m"]) y.fail(p + ".torsional_inertia_kg_m", "a lump takes torsional_inertia_kg_m2 [kg m^2]");
      n.torsional_inertia = y.number_or(e, "torsional_inertia_kg_m2", p, 0.0);
    }
    n.x2 = y.number_or(e, "x2", p, 0.0);
    n.x3 = y.number_or(e, "x3", p, 0.0);
    if (n.mass < 0) y.fail(p, "negative mass");
    if (n.torsional_inertia < 0) y.fail(p, "negative torsional inertia");
    r.blade.nonstructural.push_back(n);
  }
}

void declare_differences(KeySchema& s) { s.add_block("", "blade_differences"); }

/// blade_differences: a list of {blade, mass_scale, stiffness_scale, pitch_offset_deg} (FORMATS.md
/// section 7), each blade 1..N once; the others are nominal.
void read_differences(const YAML::Node& doc, const StrictYaml& y, RotorFile& f) {
  const YAML::Node list = doc["blade_differences"];
  if (!list) return;
  if (!list.IsSequence())
    y.fail("blade_differences", "expected a list of {blade, mass_scale, stiffness_scale, pitch_offset_deg}");
  RotorModel& r = f.rotor;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("blade_differences[{}]", i);
    const YAML::Node e = list[i];
    if (!e.IsMap()) y.fail(p, "expected {blade: k, mass_scale, stiffness_scale, pitch_offset_deg}");
    for (const auto& kv : e) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (k != "blade" && k != "mass_scale" && k != "stiffness_scale" && k != "pitch_offset_deg")
        y.warn(fmt::format("unknown key '{}.{}' (ignored)", p, k));
    }
    if (!e["blade"]) y.fail(p + ".blade", "missing (the blade's number, 1 to blades)");
    BladeDifference d;
    d.blade = y.integer(e["blade"], p + ".blade", 1, r.blades);
    d.mass_scale = y.number_or(e, "mass_scale", p, 1.0);
    d.stiffness_scale = y.number_or(e, "stiffness_scale", p, 1.0);
    d.pitch_offset_deg = y.number_or(e, "pitch_offset_deg", p, 0.0);
    r.differences.push_back(d);
  }
  validate_differences(r, y.file());  // InputError naming the file and the entry
}

}  // namespace

const std::vector<RotorBlockReader>& rotor_block_readers() {
  static const std::vector<RotorBlockReader> readers{{"aeroelastic blocks", declare_aeroelastic_blocks, read_aeroelastic_blocks},
                                                     {"non-structural mass", declare_nonstructural, read_nonstructural},
                                                     {"blade differences", declare_differences, read_differences}};
  return readers;
}

}  // namespace cbm::rotor::detail
