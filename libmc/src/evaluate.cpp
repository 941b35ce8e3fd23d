#include "cbm/mc/evaluate.hpp"

#include <chrono>
#include <exception>

#include <fmt/format.h>

#include "cbm/beam/analysis.hpp"
#include "cbm/error.hpp"

namespace cbm::mc {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Evaluator::Evaluator(const Study& study, const Baseline& baseline, const Design& design,
                     const std::vector<std::unique_ptr<Stage>>& stages)
    : study_(study), baseline_(baseline), design_(design), stages_(stages), reuse_(baseline.stations.size()) {}

Outputs sample_inputs(const Design& design, int id) {
  Outputs in;
  for (std::size_t j = 0; j < design.dims.size(); ++j)
    in.emplace_back(design.dims[j].name, design.values(id, static_cast<Eigen::Index>(j)));
  return in;
}

std::vector<SectionProperties> Evaluator::sections(int id, SampleResult* stats, int blade) {
  const std::vector<StationInputs> in = station_inputs(study_, baseline_, design_, id, blade);
  std::vector<SectionProperties> props(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const BaselineStation& s = baseline_.stations[k];
    const StationInputs& x = in[k];
    const std::string source = fmt::format("{} (station r = {}, sample {})", baseline_.blade_file.string(), s.r, id);
    if (x.thickness_changed) {
      // Geometry changes: new mesh, fresh solve (with this sample's materials and angles).
      SectionSpec spec = s.spec;
      spec.materials = x.materials;
      for (auto& seg : spec.segments)
        for (auto& l : seg.layers)
          for (std::size_t li = 0; li < s.layer_names.size(); ++li)
            if (!l.name.empty() && l.name == s.layer_names[li]) {
              l.thickness *= x.thickness_factor[li];
              l.orientation += x.orientation_offset[li];
            }
      props[k] = analyse(build_section(spec).mesh, source);
      if (stats) ++stats->remeshed;
    } else if (x.materials_changed || x.angles_changed) {
      if (!reuse_[k]) reuse_[k].emplace(s.model.mesh, fmt::format("{} (station r = {})", baseline_.blade_file.string(), s.r));
      std::vector<double> theta3;
      if (x.angles_changed) {
        const auto& el = s.model.mesh.elements;
        theta3.resize(el.size());
        for (std::size_t e = 0; e < el.size(); ++e)
          theta3[e] = el[e].theta3 + (s.element_layer[e] >= 0 ? x.orientation_offset[s.element_layer[e]] : 0.0);
      }
      props[k] = reuse_[k]->solve(x.materials, theta3);
      if (stats) ++stats->refactorised;
    } else {
      props[k] = s.props;
      if (stats) ++stats->reused;
    }
    props[k].name = s.props.name;
  }
  return props;
}

SampleResult Evaluator::run(int id) {
  const auto t0 = std::chrono::steady_clock::now();
  SampleResult r;
  r.id = id;
  try {
    const std::vector<SectionProperties> props = sections(id, &r);
    dyn::RotorModel rotor = baseline_.rotor;
    auto set_stations = [&](std::vector<dyn::Station>& stations, const std::vector<SectionProperties>& p) {
      for (std::size_t k = 0; k < p.size(); ++k) {
        dyn::Station& st = stations[baseline_.first_section + k];
        st.stiffness = p[k].timoshenko;
        st.mass = p[k].mass;
      }
    };
    set_stations(rotor.blade.stations, props);
    if (per_blade_sections(study_)) {
      // Every other blade with its own draws: its own sections (blade 1's are the sample's outputs).
      for (int k = 1; k < rotor.blades; ++k) {
        dyn::BladeDifference bd;
        bd.blade = k + 1;
        bd.stations = rotor.blade.stations;
        set_stations(bd.stations, sections(id, &r, k));
        rotor.differences.push_back(std::move(bd));
      }
    }
    r.sections_s = since(t0);
    apply_blade_properties(study_, design_, id, rotor);
    const SampleModel model{rotor, props, baseline_};
    for (const auto& stage : stages_) stage->run(model, r.outputs);
    r.ok = true;
  } catch (const NumericalError& e) {
    r.ok = false;
    r.error = e.what();
    r.outputs.clear();
  }
  r.wall_s = since(t0);
  return r;
}

}  // namespace cbm::mc
