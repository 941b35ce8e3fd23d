// hover.json and flight.json with their units, the models used and the airloads (aero_outputs.hpp).
#include "cbm/rotor/aero_outputs.hpp"

#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cbm/cbm/section_analysis.hpp"
#include "cbm/error.hpp"
#include "cbm/output_file.hpp"

namespace cbm::rotor {
namespace {

using nlohmann::json;

// The rotor file's numbers are taken as SI (FORMATS.md section 6: any consistent system works; the
// unit names below are those of SI, the key suffixes say the same).
constexpr const char* kSystem = "SI (the rotor file's values are taken as m, kg, s; angles in files and outputs deg)";

json performance_units() {
  return {{"CT", "-"},          {"CQ", "-"},      {"CP", "-"},           {"thrust_N", "N"},
          {"torque_Nm", "N m"}, {"power_W", "W"}, {"inflow_ratio", "-"}, {"induced_inflow_ratio", "-"}};
}

json hover_units() {
  json u = performance_units();
  u.update({{"system", kSystem},
            {"rpm", "rev/min"},
            {"solidity", "-"},
            {"collective_deg", "deg"},
            {"theta75_deg", "deg"},
            {"figure_of_merit", "-"},
            {"coning_deg", "deg"},
            {"flap_m", "m"},
            {"lag_m", "m"},
            {"torsion_deg", "deg"},
            {"spanwise.r", "r/R"},
            {"spanwise.dCT_dr", "per unit r/R"},
            {"spanwise.alpha_deg", "deg"},
            {"spanwise.inflow_ratio", "-"}});
  return u;
}

json flight_units() {
  json u = performance_units();
  u.update({{"system", kSystem},
            {"rpm", "rev/min"},
            {"mu", "-"},
            {"speed_mps", "m/s"},
            {"shaft_deg", "deg"},
            {"trim", "deg"},
            {"tip_path_plane", "deg (flap_span_m: m)"},
            {"psi_deg", "deg"},
            {"flap_m", "m"},
            {"lag_m", "m"},
            {"torsion_deg", "deg"},
            {"section_loads.r", "r/R"},
            {"flap_moment_Nm", "N m"},
            {"lag_moment_Nm", "N m"},
            {"torsion_Nm", "N m"},
            {"axial_force_N", "N"},
            {"lag_shear_N", "N"},
            {"flap_shear_N", "N"},
            {"hub_loads", "Fx, Fy, Fz: N; Mx, My, Mz: N m (harmonic coefficients)"},
            {"hub_loads_rotating", "Fx, Fy, Fz: N; Mx, My, Mz: N m (harmonic coefficients)"},
            {"vibratory", "- (N/rev amplitude over steady thrust T or torque Q)"},
            {"pitch_link.moment_Nm", "N m (the pitch link's moment on blade 1 about the pitch axis, nose up)"},
            {"tracking", "m (mean tip flap of each blade, then their mean; split: max - min)"},
            {"airloads.r", "r/R"},
            {"m2cn", "- (Mach^2 times the section coefficient)"},
            {"m2cm", "- (Mach^2 cm, quarter chord, nose up)"},
            {"m2cc", "- (Mach^2 cc, toward the leading edge)"},
            {"model.seconds", "s"}});
  return u;
}

json airfoil_source(const aero::AirfoilModel& m) {
  if (const auto* t = std::get_if<aero::C81Table>(&m)) return {{"table", t->source}, {"title", t->title}};
  if (std::holds_alternative<aero::Naca0012Model>(m)) return {{"builtin", "naca0012"}};
  const auto& l = std::get<aero::LinearModel>(m);
  return {{"builtin", "linear"}, {"lift_slope", l.lift_slope}, {"cd0", l.cd0}};
}

json models(const dyn::AeroelasticInputs* in, const AeroDefaultsUsed& d, const std::filesystem::path& file) {
  if (!in) return json::object();
  const aero::RotorAero& a = in->aero;
  json inflow = {{"model", aero::to_string(a.inflow.kind)}, {"default", d.inflow}};
  if (a.inflow.kind == aero::InflowKind::PetersHe) inflow["harmonics"] = a.inflow.harmonics;
  if (a.inflow.kind == aero::InflowKind::Prescribed) inflow["lambda_i"] = a.inflow.lambda_i;
  json airfoils = json::array();
  for (std::size_t k = 0; k < a.lifting_line.airfoils.models.size(); ++k) {
    json e = airfoil_source(a.lifting_line.airfoils.models[k]);
    e["r"] = a.lifting_line.airfoils.r[k];
    airfoils.push_back(e);
  }
  const double g = in->gravity;
  return {
      {"rotor_file", file.string()},
      {"inflow", inflow},
      {"air",
       {{"density_kg_m3", a.air.density},
        {"density_default", d.density},
        {"speed_of_sound_m_s", a.air.speed_of_sound},
        {"speed_of_sound_default", d.speed_of_sound}}},
      {"airfoils", airfoils},
      {"tip_loss", {{"model", a.lifting_line.tip_loss == aero::TipLoss::Prandtl ? "prandtl" : "none"}, {"default", d.tip_loss}}},
      {"compressibility", {{"on", a.lifting_line.compressibility}, {"default", d.compressibility}}},
      {"unsteady", {{"model", aero::to_string(a.lifting_line.unsteady)}, {"default", d.unsteady}}},
      {"gravity", {{"m_s2", g}, {"default", d.gravity}}},
      {"rotation", a.clockwise ? "clockwise" : "counterclockwise"}};
}

/// airloads: [{"r", "psi_deg", "m2cn", "m2cm", "m2cc"}] per lifting-line station, over the output
/// azimuths (the layout of section_loads).
json models(const RotorAnalysis& r) { return models(r.aeroelastic ? &*r.aeroelastic : nullptr, r.aero_defaults, r.file); }

json airloads(const dyn::FlightResult& f) {
  const dyn::DiskData& d = f.disk;
  json out = json::array();
  const std::size_t na = d.m2cn.size();
  if (na != f.psi_deg.size())
    throw NumericalError(fmt::format("flight: {} azimuths of airloads for {} output azimuths", na, f.psi_deg.size()));
  for (std::size_t s = 0; s < d.r.size(); ++s) {
    json e = {{"r", d.r[s]}, {"psi_deg", f.psi_deg}};
    for (const auto& [key, v] : {std::pair{"m2cn", &d.m2cn}, std::pair{"m2cm", &d.m2cm}, std::pair{"m2cc", &d.m2cc}}) {
      if (v->size() != na) continue;  // a quantity the model did not give
      std::vector<double> col;
      for (std::size_t i = 0; i < na; ++i) col.push_back((*v)[i].at(s));
      e[key] = col;
    }
    out.push_back(e);
  }
  return out;
}

void write_csv(const std::filesystem::path& file, const std::string& text) { write_text_file(file, text); }

}  // namespace

std::string models_json(const RotorAnalysis& r) { return models(r).dump(); }

std::string models_json(const dyn::AeroelasticInputs* in, const AeroDefaultsUsed& d, const std::filesystem::path& file) {
  return models(in, d, file).dump();
}

std::string hover_document(const RotorAnalysis& r, const dyn::HoverResult& h, int indent) {
  json j = json::parse(dyn::hover_json(h, -1));
  j["units"] = hover_units();
  j["models"] = models(r);
  return j.dump(indent);
}

std::string flight_document(const RotorAnalysis& r, const dyn::FlightResult& f, int indent) {
  json j = json::parse(dyn::flight_json(f, -1));
  j["units"] = flight_units();
  j["models"] = models(r);
  j["airloads"] = airloads(f);
  if (f.vibration) {
    // The airframe the hub moved with (`--coupled`): its response is vibration.json beside this file.
    j["models"]["airframe"] = {{"name", f.vibration->airframe},
                               {"file", r.aeroelastic && r.aeroelastic->airframe ? r.aeroelastic->airframe->source : ""},
                               {"coupled", true},
                               {"blades_mass_removed_kg", f.vibration->rotor_mass_kg}};
  }
  return j.dump(indent);
}

void write_hover_outputs(const RotorAnalysis& r, const dyn::HoverResult& h, const std::filesystem::path& dir) {
  make_output_dir(dir);
  write_text_file(dir / "hover.json", hover_document(r, h) + "\n");
  std::string csv =
      "collective_deg,theta75_deg,CT,CQ,CP,thrust_N,torque_Nm,power_W,figure_of_merit,inflow_ratio,coning_deg,"
      "tip_flap_m,tip_lag_m,tip_torsion_deg,converged\n";
  for (const dyn::HoverPoint& p : h.points)
    csv += fmt::format(
        "{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
        "{:.10g},{}\n",
        p.collective_deg, p.theta75_deg, p.perf.CT, p.perf.CQ, p.perf.CP, p.perf.thrust_N, p.perf.torque_Nm, p.perf.power_W,
        p.figure_of_merit, p.perf.inflow_ratio, p.coning_deg, p.tip_flap_m, p.tip_lag_m, p.tip_torsion_deg, p.converged ? 1 : 0);
  write_csv(dir / "hover.csv", csv);
  dyn::write_hover_svgs(h, dir);
}

void write_flight_outputs(const RotorAnalysis& r, const dyn::FlightResult& f, const std::filesystem::path& dir) {
  make_output_dir(dir);
  write_text_file(dir / "flight.json", flight_document(r, f) + "\n");
  const dyn::DiskData& d = f.disk;
  const auto at = [](const std::vector<std::vector<double>>& v, std::size_t i, std::size_t s) {
    return i < v.size() && s < v[i].size() ? fmt::format("{:.10g}", v[i][s]) : std::string();
  };
  std::string csv = "r,psi_deg,alpha_deg,mach,m2cn,m2cm,m2cc\n";
  for (std::size_t s = 0; s < d.r.size(); ++s)
    for (std::size_t i = 0; i < f.psi_deg.size(); ++i)
      csv += fmt::format("{:.10g},{:.10g},{},{},{},{},{}\n", d.r[s], f.psi_deg[i], at(d.alpha_deg, i, s), at(d.mach, i, s),
                         at(d.m2cn, i, s), at(d.m2cm, i, s), at(d.m2cc, i, s));
  write_csv(dir / "flight_airloads.csv", csv);
  dyn::write_flight_svgs(f, dir);
  if (f.vibration) {
    dyn::write_vibration_json(*f.vibration, dir / "vibration.json");
    dyn::write_vibration_svgs(*f.vibration, dir);
  }
}

}  // namespace cbm::rotor
