// An analysed blade handed to libdyn (cbm/cbm/blade_dyn.hpp).
#include "cbm/rotor/blade_dyn.hpp"

namespace cbm::rotor {

std::vector<dyn::Station> to_dyn_stations(const AnalysedBlade& blade) {
  std::vector<dyn::Station> st;
  for (const auto& s : blade.stations) st.push_back({s.r, s.props.timoshenko, s.props.mass, 0.0});
  return st;
}

rotor::BladeProperties blade_properties(const AnalysedBlade& blade) {
  rotor::BladeProperties b;
  b.name = blade.spec.name;
  b.source = blade.spec.source;
  for (const auto& s : blade.stations) b.stations.push_back({s.r, s.props});
  if (const auto& ax = blade.spec.axis) {
    b.axis.position = ax->grid;
    b.axis.points = ax->points;
    b.axis_key = blade.spec.source + ": " + ax->key;
    b.axis_problem = ax->problem;
  }
  return b;
}

rotor::SonataBlade to_sonata_blade(const AnalysedBlade& blade) {
  rotor::SonataBlade sb = rotor::to_sonata_blade(blade_properties(blade));
  if (blade.spec.format == BladeFormat::WindIO) {
    sb.windio = true;
    if (const auto& h = blade.spec.hub) {
      sb.hub_radius = h->radius;
      if (h->cone_given) sb.cone_deg = h->cone_deg;
    }
  }
  return sb;
}

rotor::SonataStationSource sonata_station_source(const BladeAnalysisOptions& options, AnalysedBlade* log) {
  return [options, log](const std::filesystem::path& file) {
    AnalysedBlade b = analyse_blade(file.string(), options);
    rotor::SonataBlade sb = to_sonata_blade(b);
    if (log) *log = std::move(b);
    return sb;
  };
}

}  // namespace cbm::rotor
