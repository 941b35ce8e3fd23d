// Loading and checking the baseline of a study.
#include "cbm/mc/baseline.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "cbm/beam/analysis.hpp"
#include "cbm/cbm/blade.hpp"
#include "cbm/rotor/rotor_analysis.hpp"
#include "cbm/error.hpp"
#include "cbm/mc/run.hpp"

namespace cbm::mc {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw InputError(p.string(), "", "cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The blade file's materials with the constants as written. libcbm has already checked the list
// (read_blade), so only the values are taken here, with the same keys (SONATA E_1..., or lists).
std::vector<MaterialConstants> read_constants(const fs::path& blade, const std::vector<Material>& parsed) {
  const YAML::Node root = YAML::LoadFile(blade.string());
  const YAML::Node list = root["materials"];
  std::vector<MaterialConstants> out;
  std::size_t index = 0;
  for (auto it = list.begin(); it != list.end(); ++it, ++index) {
    const YAML::Node m = list.IsSequence() ? *it : it->second;
    if (index >= parsed.size()) break;
    MaterialConstants c;
    c.name = parsed[index].name;
    c.id = parsed[index].id;
    c.kind = parsed[index].kind;
    c.rho = m["rho"].as<double>();
    auto comp = [&](const char* list_key, int k, const char* key) {
      const YAML::Node l = m[list_key];
      if (l && l.IsSequence()) return l[k].as<double>();
      return m[key].as<double>();
    };
    auto first = [&](const char* key) {
      const YAML::Node v = m[key];
      return v.IsSequence() ? v[0].as<double>() : v.as<double>();
    };
    if (c.kind == MaterialKind::Isotropic) {
      c.E = first("E");
      c.nu = first("nu");
    } else if (c.kind == MaterialKind::Orthotropic) {
      c.c = {comp("E", 0, "E_1"),  comp("E", 1, "E_2"),    comp("E", 2, "E_3"),    comp("G", 0, "G_12"),  comp("G", 1, "G_13"),
             comp("G", 2, "G_23"), comp("nu", 0, "nu_12"), comp("nu", 1, "nu_13"), comp("nu", 2, "nu_23")};
    }
    out.push_back(c);
  }
  if (out.size() != parsed.size()) throw InputError(blade.string(), "materials", "could not read the material constants");
  return out;
}

std::string station_label(double r) { return fmt::format("r{:.2f}", r); }

}  // namespace

bool MaterialConstants::has(Property p) const {
  switch (kind) {
    case MaterialKind::Isotropic: return p == Property::E || p == Property::nu || p == Property::rho;
    case MaterialKind::Orthotropic:
      return p != Property::E && p != Property::nu && p != Property::Orientation && p != Property::Thickness;
    case MaterialKind::Anisotropic: return p == Property::rho;
  }
  return false;
}

double MaterialConstants::value(Property p) const {
  switch (p) {
    case Property::E: return E;
    case Property::nu: return nu;
    case Property::E_1: return c.E1;
    case Property::E_2: return c.E2;
    case Property::E_3: return c.E3;
    case Property::G_12: return c.G12;
    case Property::G_13: return c.G13;
    case Property::G_23: return c.G23;
    case Property::nu_12: return c.nu12;
    case Property::nu_13: return c.nu13;
    case Property::nu_23: return c.nu23;
    case Property::rho: return rho;
    default: return 0.0;
  }
}

Material make_material(const MaterialConstants& m, const std::string& source) {
  switch (m.kind) {
    case MaterialKind::Isotropic: return make_isotropic(m.id, m.name, m.E, m.nu, m.rho);
    case MaterialKind::Orthotropic: return make_orthotropic(m.id, m.name, m.c, m.rho);
    case MaterialKind::Anisotropic: break;
  }
  throw InputError(source, m.name, "general anisotropic materials take only rho draws (rebuilt by the caller)");
}

int Baseline::material_index(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

dyn::Station to_dyn_station(double r, const SectionProperties& p) { return {r, p.timoshenko, p.mass, 0.0}; }

Baseline load_baseline(const Study& study, int jobs) {
  const auto t0 = std::chrono::steady_clock::now();
  Baseline b;
  b.rotor_file = study.rotor;
  // The rotor layer builds the rotor as `cbm modes` does (one path: SONATA stations placed on the
  // blade file's reference axis, inboard stations, non-structural mass); its analysed sections are
  // the baseline meshes the samples reuse.
  RotorAnalysis ra = read_rotor(study.rotor, jobs);
  if (ra.sections.stations.empty())
    throw InputError(study.source, "rotor", study.rotor.string() + " has no SONATA blade (blade.sonata): nothing to sample");
  b.blade_file = ra.sections.spec.source;
  const BladeSpec& spec = ra.sections.spec;
  for (std::size_t k = 0; k < ra.sections.stations.size(); ++k) {
    AnalysedStation& a = ra.sections.stations[k];
    BaselineStation s;
    s.r = a.r;
    s.label = station_label(s.r);
    s.spec = spec.stations[k].section;
    s.model = std::move(a.model);
    s.props = std::move(a.props);
    b.stations.push_back(std::move(s));
  }
  b.materials = read_constants(b.blade_file, spec.stations.front().section.materials);
  b.rotor = std::move(ra.rotor);
  b.aeroelastic = std::move(ra.aeroelastic);
  b.hover = std::move(ra.hover);
  b.flight = std::move(ra.flight);
  b.aero_defaults = ra.aero_defaults;
  // The rotor layer appends the SONATA stations after any inboard stations, matrices unchanged.
  const auto& all = b.rotor.blade.stations;
  if (all.size() < b.stations.size()) throw InputError(study.rotor.string(), "blade", "fewer stations than sections");
  b.first_section = all.size() - b.stations.size();
  for (std::size_t k = 0; k < b.stations.size(); ++k)
    if (all[b.first_section + k].stiffness != b.stations[k].props.timoshenko ||
        all[b.first_section + k].mass != b.stations[k].props.mass)
      throw InputError(study.rotor.string(), "blade", "could not locate the SONATA stations in the rotor model");
  for (std::size_t k = 1; k < b.stations.size(); ++k)
    if (b.stations[k].label == b.stations[k - 1].label)
      throw InputError(b.blade_file.string(), "stations",
                       fmt::format("two stations at r/R = {} (output names need distinct r to 2 decimals)", b.stations[k].label));

  // Named layers per station, and which materials the mesh uses.
  for (BaselineStation& s : b.stations) {
    const auto& m = s.model;
    s.material_used.assign(m.mesh.materials.size(), 0);
    s.element_layer.assign(m.mesh.elements.size(), -1);
    std::vector<int> region_layer(m.regions.size(), -1);
    for (std::size_t g = 0; g < m.regions.size(); ++g) {
      const Region& rg = m.regions[g];
      if (rg.kind != RegionKind::Layer) continue;
      const std::string& name = s.spec.segments[rg.segment].layers[rg.layer].name;
      if (name.empty()) continue;
      auto it = std::find(s.layer_names.begin(), s.layer_names.end(), name);
      if (it == s.layer_names.end()) it = s.layer_names.insert(s.layer_names.end(), name);
      region_layer[g] = static_cast<int>(it - s.layer_names.begin());
    }
    for (std::size_t e = 0; e < m.mesh.elements.size(); ++e) {
      s.element_layer[e] = region_layer[m.element_region[e]];
      s.material_used[m.mesh.elements[e].material] = 1;
    }
  }
  b.inputs_text = file_text(b.rotor_file) + '\0' + file_text(b.blade_file);

  // The study's parameters against the baseline.
  for (const Parameter& p : study.parameters) {
    if (p.target == TargetKind::Material) {
      const int k = b.material_index(p.name);
      if (k < 0) {
        std::string names;
        for (const auto& m : b.materials) names += (names.empty() ? "" : ", ") + m.name;
        throw InputError(study.source, p.item, fmt::format("unknown material '{}' (the blade file has {})", p.name, names));
      }
      const MaterialConstants& m = b.materials[k];
      if (!m.has(p.property))
        throw InputError(study.source, p.item,
                         fmt::format("material '{}' is {}: it has no constant {}", p.name,
                                     m.kind == MaterialKind::Isotropic     ? "isotropic (E, nu, rho)"
                                     : m.kind == MaterialKind::Orthotropic ? "orthotropic (E_1..nu_23, rho)"
                                                                           : "anisotropic (only rho can be drawn)",
                                     to_string(p.property)));
      bool used = false;
      for (const auto& s : b.stations) used = used || s.material_used[k];
      if (!used)
        b.warnings.push_back(
            fmt::format("{}: {}: material '{}' is used by no station: its draws change nothing", study.source, p.item, p.name));
    } else if (p.target == TargetKind::Layer) {
      bool found = false;
      for (const auto& s : b.stations)
        found = found || std::find(s.layer_names.begin(), s.layer_names.end(), p.name) != s.layer_names.end();
      if (!found)
        throw InputError(study.source, p.item, fmt::format("unknown layer '{}' (no station has a layer of that name)", p.name));
    }
  }
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

}  // namespace cbm::mc
