// vibration.json (FORMATS.md section 12): the keys of FORMATS.md in its order (rpm, harmonics, points,
// modal_contributions), then a few more that say how the numbers were obtained (airframe, hub loads
// file, rotor mass removed, the modes without the rotor); and an airframe model back in its file's keys.
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "cbm/dyn/airframe.hpp"
#include "cbm/output_file.hpp"

namespace cbm::dyn {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kDirections[3] = {"x", "y", "z"};

Json phasor_json(const Phasor& p) {
  return Json{{"cos", p.cos}, {"sin", p.sin}, {"amplitude", p.amplitude()}, {"phase_deg", p.phase_deg()}};
}

Json directions_json(const std::array<Phasor, 3>& v) {
  Json j = Json::object();
  for (int d = 0; d < 3; ++d) j[kDirections[d]] = phasor_json(v[static_cast<std::size_t>(d)]);
  return j;
}

Json points_json(const VibrationResult& r) {
  Json points = Json::object();
  for (const PointResponse& p : r.points) {
    Json per = Json::object();
    for (std::size_t k = 0; k < r.harmonics.size(); ++k) {
      Json h = {{"accel_g", directions_json(p.harmonics[k].accel_g)}};
      if (p.rotations) h["angular_accel_rad_s2"] = directions_json(p.harmonics[k].angular_accel_rad_s2);
      per[std::to_string(r.harmonics[k])] = h;
    }
    points[p.name] = per;
  }
  return points;
}

Json contributions_json(const VibrationResult& r) {
  Json all = Json::object();
  for (const PointResponse& p : r.points) {
    Json per = Json::object();
    for (std::size_t k = 0; k < r.harmonics.size(); ++k) {
      Json h = Json::object();
      for (int d = 0; d < 3; ++d) {
        Json list = Json::array();
        for (std::size_t j = 0; j < p.harmonics[k].modal_g.size(); ++j) {
          const Phasor& c = p.harmonics[k].modal_g[j][static_cast<std::size_t>(d)];
          list.push_back({{"mode", r.modes.file_mode[j]},
                          {"freq_hz", r.modes.freq_hz(static_cast<Eigen::Index>(j))},
                          {"cos", c.cos},
                          {"sin", c.sin}});
        }
        h[kDirections[d]] = list;
      }
      per[std::to_string(r.harmonics[k])] = h;
    }
    all[p.name] = per;
  }
  return all;
}

Json modes_json(const VibrationResult& r) {
  Json list = Json::array();
  for (Eigen::Index j = 0; j < r.modes.freq_hz.size(); ++j)
    list.push_back({{"mode", r.modes.file_mode[static_cast<std::size_t>(j)]},
                    {"rigid", static_cast<bool>(r.modes.rigid[static_cast<std::size_t>(j)])},
                    {"freq_hz_with_rotor", r.freq_hz_with_rotor(j)},
                    {"freq_hz", r.modes.freq_hz(j)},
                    {"damping", r.modes.damping(j)}});
  return list;
}

std::vector<double> column_values(const Eigen::MatrixXd& m, Eigen::Index col) {
  return std::vector<double>(m.col(col).data(), m.col(col).data() + m.rows());
}

}  // namespace

std::string airframe_json(const AirframeModel& m, int indent) {
  Json j;
  j["name"] = m.name;
  Json rot = Json::array();
  for (int i = 0; i < 3; ++i) rot.push_back({m.hub_to_airframe(i, 0), m.hub_to_airframe(i, 1), m.hub_to_airframe(i, 2)});
  j["hub_to_airframe"] = rot;
  j["rotor_mass_kg"] = m.rotor_mass_kg;
  const bool uniform = m.damping.size() > 0 && (m.damping.array() == m.damping(0)).all();
  if (uniform)
    j["damping"] = m.damping(0);
  else
    j["damping"] = std::vector<double>(m.damping.data(), m.damping.data() + m.damping.size());
  Json modes = Json::array();
  for (Eigen::Index i = 0; i < m.modes(); ++i) {
    Json points = Json::object();
    for (const AirframePoint& p : m.points) points[p.name] = column_values(p.shapes, i);
    modes.push_back({{"freq_hz", m.freq_hz(i)},
                     {"gen_mass_kg", m.gen_mass_kg(i)},
                     {"hub", column_values(m.hub_shapes, i)},
                     {"points", points}});
  }
  j["modes"] = modes;
  return j.dump(indent);
}

std::string vibration_json(const VibrationResult& r, int indent) {
  Json j;
  j["rpm"] = r.rpm;
  j["harmonics"] = r.harmonics;
  j["points"] = points_json(r);
  j["modal_contributions"] = contributions_json(r);
  j["airframe"] = r.airframe;
  j["hub_loads"] = r.hub_loads_source;
  if (!r.flight.empty()) j["flight"] = r.flight;
  j["g_m_s2"] = kStandardGravity;
  j["rotor_mass_kg"] = r.rotor_mass_kg;
  if (std::isfinite(r.modes.hub_apparent_mass_kg)) j["hub_apparent_mass_kg"] = r.modes.hub_apparent_mass_kg;
  j["modes"] = modes_json(r);
  j["units"] = {{"rpm", "rev/min"},
                {"accel_g", "g (g_m_s2 = 9.80665 m/s^2), airframe frame; a cos(n psi) + b sin(n psi), phase_deg [deg]"},
                {"angular_accel_rad_s2", "rad/s^2"},
                {"modal_contributions", "g"},
                {"freq_hz", "Hz"},
                {"rotor_mass_kg", "kg"},
                {"hub_apparent_mass_kg", "kg"},
                {"damping", "- (critical damping ratio)"}};
  return j.dump(indent);
}

void write_vibration_json(const VibrationResult& r, const std::filesystem::path& file) {
  write_text_file(file, vibration_json(r) + "\n");
}

}  // namespace cbm::dyn
