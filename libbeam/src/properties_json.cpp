#include "cbm/beam/properties_json.hpp"

#include <nlohmann/json.hpp>

#include "cbm/error.hpp"

namespace cbm::beam {
namespace {

using nlohmann::json;

template <int R, int C>
json matrix(const Eigen::Matrix<double, R, C>& m) {
  json rows = json::array();
  for (int i = 0; i < R; ++i) {
    json row = json::array();
    for (int j = 0; j < C; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json vec2(const Vector2d& v) { return json::array({v(0), v(1)}); }

template <int R, int C>
Eigen::Matrix<double, R, C> read_matrix(const json& j, const std::string& source, const char* key) {
  Eigen::Matrix<double, R, C> m;
  const json& a = j.at(key);
  if (!a.is_array() || a.size() != R) throw InputError(source, key, "wrong number of rows");
  for (int i = 0; i < R; ++i) {
    if (!a[i].is_array() || a[i].size() != C) throw InputError(source, key, "wrong number of columns");
    for (int k = 0; k < C; ++k) m(i, k) = a[i][k].get<double>();
  }
  return m;
}

Vector2d read_vec2(const json& j, const char* key) {
  const json& a = j.at(key);
  return Vector2d(a.at(0).get<double>(), a.at(1).get<double>());
}

}  // namespace

std::string to_json(const SectionProperties& p, int indent) {
  json j;
  j["name"] = p.name;
  j["area"] = p.area;
  j["mass_per_length"] = p.mass_per_length;
  j["mass_matrix"] = matrix(p.mass);
  j["mass_center"] = vec2(p.mass_center);
  j["classical_stiffness"] = matrix(p.classical);
  j["timoshenko_stiffness"] = matrix(p.timoshenko);
  j["tension_center"] = vec2(p.tension_center);
  j["shear_center"] = vec2(p.shear_center);
  j["principal_inertia_angle_deg"] = p.principal_inertia_angle_deg;
  j["mesh"] = {{"nodes", p.nodes}, {"elements", p.elements}, {"element_order", to_string(p.order)}};
  // SI for SI inputs (FORMATS.md section 4); a layup in another consistent system (mm, N, t) gives
  // the same quantities in that system's units.
  j["units"] = {{"system", "SI for SI inputs (the layup's consistent units otherwise: L length, F force, M mass)"},
                {"area", "m^2"},
                {"mass_per_length", "kg/m"},
                {"mass_matrix", "VABS order (1 axial, 2, 3, then rotations): kg/m, kg, kg m"},
                {"classical_stiffness", "(EA, GJ, EI2, EI3 and their couplings): N, N m, N m^2"},
                {"timoshenko_stiffness", "VABS order (F1 F2 F3 M1 M2 M3): N, N m, N m^2"},
                {"mass_center", "m"},
                {"tension_center", "m"},
                {"shear_center", "m"},
                {"principal_inertia_angle_deg", "deg"}};
  return j.dump(indent);
}

SectionProperties properties_from_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source, "JSON", e.what());
  }
  SectionProperties p;
  try {
    p.name = j.value("name", std::string());
    p.area = j.at("area").get<double>();
    p.mass_per_length = j.at("mass_per_length").get<double>();
    p.mass = read_matrix<6, 6>(j, source, "mass_matrix");
    p.mass_center = read_vec2(j, "mass_center");
    p.classical = read_matrix<4, 4>(j, source, "classical_stiffness");
    p.timoshenko = read_matrix<6, 6>(j, source, "timoshenko_stiffness");
    p.tension_center = read_vec2(j, "tension_center");
    p.shear_center = read_vec2(j, "shear_center");
    p.principal_inertia_angle_deg = j.at("principal_inertia_angle_deg").get<double>();
    if (j.contains("mesh")) {
      p.nodes = j["mesh"].value("nodes", 0);
      p.elements = j["mesh"].value("elements", 0);
      const std::string o = j["mesh"].value("element_order", std::string("linear"));
      p.order = o == "quadratic" ? ElementOrder::Quadratic : o == "mixed" ? ElementOrder::Mixed : ElementOrder::Linear;
    }
  } catch (const json::exception& e) {
    throw InputError(source, "section result", e.what());
  }
  return p;
}

}  // namespace cbm::beam
