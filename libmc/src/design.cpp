#include "cbm/mc/design.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cbm/error.hpp"
#include "cbm/mc/sampling.hpp"

namespace cbm::mc {
namespace {

int layer_index(const BaselineStation& s, const std::string& name) {
  const auto it = std::find(s.layer_names.begin(), s.layer_names.end(), name);
  return it == s.layer_names.end() ? -1 : static_cast<int>(it - s.layer_names.begin());
}

// Nominal value of a layer property at a station (the first layer of that name).
double layer_nominal(const BaselineStation& s, const std::string& name, Property p) {
  for (const auto& seg : s.spec.segments)
    for (const auto& l : seg.layers)
      if (l.name == name) return p == Property::Orientation ? l.orientation : l.thickness;
  return 0.0;
}

void set_constant(MaterialConstants& m, Property p, double v) {
  switch (p) {
    case Property::E: m.E = v; break;
    case Property::nu: m.nu = v; break;
    case Property::E_1: m.c.E1 = v; break;
    case Property::E_2: m.c.E2 = v; break;
    case Property::E_3: m.c.E3 = v; break;
    case Property::G_12: m.c.G12 = v; break;
    case Property::G_13: m.c.G13 = v; break;
    case Property::G_23: m.c.G23 = v; break;
    case Property::nu_12: m.c.nu12 = v; break;
    case Property::nu_13: m.c.nu13 = v; break;
    case Property::nu_23: m.c.nu23 = v; break;
    case Property::rho: m.rho = v; break;
    default: break;
  }
}

}  // namespace

double Dimension::value(double u) const {
  return distribution == Distribution::Normal ? nominal + sd * inverse_normal_cdf(u) : lo + (hi - lo) * u;
}

Design make_design(const Study& study, const Baseline& b) {
  Design d;
  for (std::size_t pi = 0; pi < study.parameters.size(); ++pi) {
    const Parameter& p = study.parameters[pi];
    const std::string prop = to_string(p.property);
    auto add = [&](int station, std::string name, double nominal) {
      Dimension dim;
      dim.parameter = static_cast<int>(pi);
      dim.station = station;
      dim.name = std::move(name);
      dim.distribution = p.distribution;
      dim.nominal = nominal;
      const double sd = p.sd ? *p.sd : p.cov ? *p.cov * std::abs(nominal) : 0.0;
      if (p.distribution == Distribution::Normal) {
        dim.sd = sd;
      } else if (p.min) {
        dim.lo = *p.min, dim.hi = *p.max;
      } else {
        dim.lo = nominal - std::sqrt(3.0) * sd, dim.hi = nominal + std::sqrt(3.0) * sd;  // same mean and SD
      }
      d.dims.push_back(std::move(dim));
    };
    if (p.target == TargetKind::BladeProperty) {
      const double nominal = p.property == Property::PitchOffset ? 0.0 : 1.0;
      if (!p.per_blade) {
        add(-1, prop, nominal);
      } else {
        for (int k = 0; k < b.rotor.blades; ++k) {
          add(-1, fmt::format("blade{}/{}", k + 1, prop), nominal);
          d.dims.back().blade = k;
        }
      }
      continue;
    }
    std::vector<int> stations;  // stations the parameter acts on
    for (std::size_t k = 0; k < b.stations.size(); ++k) {
      const BaselineStation& s = b.stations[k];
      const bool here =
          p.target == TargetKind::Material ? s.material_used[b.material_index(p.name)] != 0 : layer_index(s, p.name) >= 0;
      if (here) stations.push_back(static_cast<int>(k));
    }
    const int mi = p.target == TargetKind::Material ? b.material_index(p.name) : -1;
    auto nominal_at = [&](int k) {
      return mi >= 0 ? b.materials[mi].value(p.property) : layer_nominal(b.stations[k], p.name, p.property);
    };
    const int blades = p.per_blade ? b.rotor.blades : 1;
    for (int blade = 0; blade < blades; ++blade) {
      const std::string who = p.per_blade ? fmt::format("blade{}/", blade + 1) : std::string();
      const std::size_t first = d.dims.size();
      if (!p.per_station || stations.empty()) {
        add(-1, who + p.name + "/" + prop, mi >= 0 ? b.materials[mi].value(p.property) : nominal_at(stations.front()));
      } else {
        for (int k : stations) add(k, who + b.stations[k].label + "/" + p.name + "/" + prop, nominal_at(k));
      }
      if (p.per_blade)
        for (std::size_t j = first; j < d.dims.size(); ++j) d.dims[j].blade = blade;
    }
  }
  const Eigen::MatrixXd u = unit_design(study.sampling, study.samples, static_cast<int>(d.dims.size()), study.seed);
  d.values.resize(u.rows(), u.cols());
  for (int j = 0; j < u.cols(); ++j)
    for (int i = 0; i < u.rows(); ++i) d.values(i, j) = d.dims[j].value(u(i, j));

  // Refuse, do not clip (header): every draw of every sample is checked now.
  for (int j = 0; j < d.values.cols(); ++j) {
    const Parameter& p = study.parameters[d.dims[j].parameter];
    if (!must_be_positive(p.property)) continue;
    for (int i = 0; i < d.values.rows(); ++i)
      if (!(d.values(i, j) > 0.0))
        throw InputError(study.source, p.item,
                         fmt::format("sample {} draws {} = {:.6g} (not positive; nominal {:.6g}): the distribution is "
                                     "too wide for a positive constant, draws are refused rather than clipped",
                                     i, d.dims[j].name, d.values(i, j), d.dims[j].nominal));
  }
  for (int i = 0; i < d.samples(); ++i) {
    try {
      for (int k = 0; k < (per_blade_sections(study) ? b.rotor.blades : 1); ++k) (void)station_inputs(study, b, d, i, k);
      dyn::RotorModel r = b.rotor;
      apply_blade_properties(study, d, i, r);
    } catch (const InputError& e) {
      throw InputError(study.source, fmt::format("sample {}", i), e.what());
    }
  }
  return d;
}

bool per_blade_sections(const Study& study) {
  return std::any_of(study.parameters.begin(), study.parameters.end(),
                     [](const Parameter& p) { return p.per_blade && p.target != TargetKind::BladeProperty; });
}

std::vector<StationInputs> station_inputs(const Study& study, const Baseline& b, const Design& d, int sample, int blade) {
  std::vector<StationInputs> out(b.stations.size());
  for (std::size_t k = 0; k < b.stations.size(); ++k) {
    const BaselineStation& s = b.stations[k];
    StationInputs& in = out[k];
    std::vector<MaterialConstants> consts = b.materials;
    std::vector<char> drawn(consts.size(), 0);
    in.orientation_offset.assign(s.layer_names.size(), 0.0);
    in.thickness_factor.assign(s.layer_names.size(), 1.0);
    for (std::size_t j = 0; j < d.dims.size(); ++j) {
      const Dimension& dim = d.dims[j];
      if (dim.station >= 0 && dim.station != static_cast<int>(k)) continue;
      if (dim.blade >= 0 && dim.blade != blade) continue;
      const Parameter& p = study.parameters[dim.parameter];
      const double v = d.values(sample, static_cast<Eigen::Index>(j));
      if (p.target == TargetKind::BladeProperty) continue;  // the whole blade: apply_blade_properties
      if (p.target == TargetKind::Material) {
        const int mi = b.material_index(p.name);
        if (!s.material_used[mi]) continue;
        set_constant(consts[mi], p.property, v);
        drawn[mi] = 1;
        in.materials_changed = true;
      } else {
        const int li = layer_index(s, p.name);
        if (li < 0) continue;
        if (p.property == Property::Orientation) {
          in.orientation_offset[li] = v - dim.nominal;  // the same offset from each station's own angle
          in.angles_changed = in.angles_changed || in.orientation_offset[li] != 0.0;
        } else {
          in.thickness_factor[li] = v / dim.nominal;  // the same relative change at each station
          in.thickness_changed = in.thickness_changed || in.thickness_factor[li] != 1.0;
        }
      }
    }
    in.materials = s.model.mesh.materials;
    for (std::size_t mi = 0; mi < consts.size(); ++mi) {
      if (!drawn[mi]) continue;
      if (consts[mi].kind == MaterialKind::Anisotropic) {
        in.materials[mi].rho = consts[mi].rho;
      } else {
        in.materials[mi] = make_material(consts[mi], study.source);
      }
    }
  }
  return out;
}

void apply_blade_properties(const Study& study, const Design& d, int sample, dyn::RotorModel& rotor) {
  // Every blade's difference, starting from what the rotor has (a blade's own stations).
  std::vector<dyn::BladeDifference> per(static_cast<std::size_t>(rotor.blades));
  for (int k = 0; k < rotor.blades; ++k) per[static_cast<std::size_t>(k)] = dyn::difference_of(rotor, k);
  bool dissimilar = !rotor.differences.empty();
  double mass = 1.0, stiffness = 1.0, pitch = 0.0;  // draws for every blade
  for (std::size_t j = 0; j < d.dims.size(); ++j) {
    const Dimension& dim = d.dims[j];
    const Parameter& p = study.parameters[static_cast<std::size_t>(dim.parameter)];
    if (p.target != TargetKind::BladeProperty) continue;
    const double v = d.values(sample, static_cast<Eigen::Index>(j));
    if (dim.blade < 0) {
      if (p.property == Property::MassScale)
        mass *= v;
      else if (p.property == Property::StiffnessScale)
        stiffness *= v;
      else
        pitch += v;
      continue;
    }
    dyn::BladeDifference& bd = per[static_cast<std::size_t>(dim.blade)];
    if (p.property == Property::MassScale) bd.mass_scale *= v;
    if (p.property == Property::StiffnessScale) bd.stiffness_scale *= v;
    if (p.property == Property::PitchOffset) bd.pitch_offset_deg += v;
    dissimilar = true;
  }
  // Draws for every blade: the blade itself scaled, and every blade's own stations with it.
  rotor.blade = dyn::scaled(rotor.blade, mass, stiffness);
  for (dyn::BladeDifference& bd : per)
    for (dyn::Station& st : bd.stations) st.mass *= mass, st.stiffness *= stiffness;
  if (pitch != 0.0) {
    for (dyn::BladeDifference& bd : per) bd.pitch_offset_deg += pitch;
    dissimilar = true;
  }
  if (dissimilar) {
    rotor.differences = per;
    dyn::validate_differences(rotor, study.source);
  }
}

}  // namespace cbm::mc
