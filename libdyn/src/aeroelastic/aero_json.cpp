// hover.json and flight.json (FORMATS.md section 7). Keys of FORMATS.md as they are; a few more keys
// (rotor, rpm, method, modes, ...) say how the numbers were obtained.
#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cbm/aero/wake_output.hpp"
#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/manoeuvre.hpp"
#include "cbm/error.hpp"
#include "cbm/output_file.hpp"

namespace cbm::dyn {
namespace {

using nlohmann::json;

void write(const std::string& text, const std::filesystem::path& file) { write_text_file(file, text + '\n'); }

json perf_json(const RotorPerformance& p) {
  return {{"CT", p.CT},
          {"CQ", p.CQ},
          {"CP", p.CP},
          {"thrust_N", p.thrust_N},
          {"torque_Nm", p.torque_Nm},
          {"power_W", p.power_W},
          {"inflow_ratio", p.inflow_ratio},
          {"induced_inflow_ratio", p.induced_ratio}};
}

json loads_json(const LoadHarmonics& h, const char* frame) {
  json j;
  if (frame) j["frame"] = frame;
  j["harmonics"] = h.harmonics;
  static const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (int c = 0; c < 6; ++c)
    j[names[c]] = {{"cos", h.c[static_cast<std::size_t>(c)].cos}, {"sin", h.c[static_cast<std::size_t>(c)].sin}};
  return j;
}

/// The vortex-wake coupling's residuals (inflow: vortex_wake): how the outer iteration ended.
json wake_report_json(const WakeCouplingReport& w) {
  return {{"converged", w.converged},
          {"iterations", w.iterations},
          {"inflow_change", w.inflow_change},
          {"circulation_change", w.circulation_change},
          {"inflow_step", w.inflow_step},
          {"geometry_residual_R", w.geometry_residual},
          {"geometry_converged", w.geometry_converged},
          {"periodic_residual", w.periodic_residual},
          {"trim_residual", w.trim_residual},
          {"mean_induced_inflow", w.mean_induced},
          {"inflow_change_history", w.inflow_history},
          {"geometry_residual_history_R", w.geometry_history},
          {"free", w.geometry.free},
          {"turns", w.geometry.turns},
          {"azimuth_step_deg", w.geometry.azimuth_step_deg},
          {"seconds", w.seconds}};
}

}  // namespace

void write_wake_files(const WakeCouplingReport& w, const std::filesystem::path& dir, const std::string& title) {
  write(aero::wake_json(w.geometry), dir / "wake.json");
  aero::write_wake_svg(w.geometry, dir / "wake_geometry.svg", title);
}

std::string hover_json(const HoverResult& h, int indent) {
  json j;
  j["rotor"] = h.rotor;
  j["blades"] = h.blades;
  j["rpm"] = h.rpm;
  j["solidity"] = h.solidity;
  j["points"] = json::array();
  for (const HoverPoint& p : h.points) {
    json e = perf_json(p.perf);
    e["converged"] = p.converged;
    e["collective_deg"] = p.collective_deg;
    e["theta75_deg"] = p.theta75_deg;
    e["figure_of_merit"] = p.figure_of_merit;
    e["coning_deg"] = p.coning_deg;
    e["tip_deflection"] = {{"flap_m", p.tip_flap_m}, {"lag_m", p.tip_lag_m}, {"torsion_deg", p.tip_torsion_deg}};
    e["tip_elastic"] = {
        {"flap_m", p.tip_elastic_flap_m}, {"lag_m", p.tip_elastic_lag_m}, {"torsion_deg", p.tip_elastic_torsion_deg}};
    e["spanwise"] = {{"r", p.r}, {"dCT_dr", p.dct_dr}, {"alpha_deg", p.alpha_deg}, {"inflow_ratio", p.inflow}};
    if (p.wake) e["wake"] = wake_report_json(*p.wake);
    j["points"].push_back(e);
  }
  return j.dump(indent);
}

void write_hover_json(const HoverResult& h, const std::filesystem::path& file) { write(hover_json(h), file); }

std::string flight_json(const FlightResult& f, int indent) {
  json j;
  j["rotor"] = f.rotor;
  j["blades"] = f.blades;
  j["rpm"] = f.rpm;
  j["method"] = to_string(f.method);
  j["rotation"] = f.clockwise ? "clockwise" : "counterclockwise";
  j["converged"] = f.converged;
  j["trim_residual"] = f.trim_residual;
  j["residual"] = f.residual;
  j["iterations"] = f.iterations;
  j["trim_type"] = to_string(f.trim_type);
  j["mu"] = f.mu;
  j["speed_mps"] = f.speed_mps;
  j["shaft_deg"] = f.shaft_deg;
  j["trim"] = {{"theta0_deg", f.theta0_deg},
               {"theta1c_deg", f.theta1c_deg},
               {"theta1s_deg", f.theta1s_deg},
               {"theta75_deg", f.theta75_deg}};
  const json perf = perf_json(f.perf);  // a named value: items() of a temporary would dangle
  for (auto& [k, v] : perf.items()) j[k] = v;
  j["tip_path_plane"] = {
      {"beta0_deg", f.beta0_deg}, {"beta1c_deg", f.beta1c_deg}, {"beta1s_deg", f.beta1s_deg}, {"flap_span_m", f.flap_span}};
  j["tip_response"] = {
      {"psi_deg", f.psi_deg}, {"flap_m", f.tip_flap_m}, {"lag_m", f.tip_lag_m}, {"torsion_deg", f.tip_torsion_deg}};
  j["section_loads"] = json::array();
  for (const SectionLoadSeries& s : f.section_loads) {
    std::vector<double> F1, F2, F3, M1, M2, M3;
    for (const Vector6d& l : s.loads) {
      F1.push_back(l(0)), F2.push_back(l(1)), F3.push_back(l(2));
      M1.push_back(l(3)), M2.push_back(l(4)), M3.push_back(l(5));
    }
    j["section_loads"].push_back({{"r", s.r},
                                  {"psi_deg", f.psi_deg},
                                  {"flap_moment_Nm", M2},
                                  {"lag_moment_Nm", M3},
                                  {"torsion_Nm", M1},
                                  {"axial_force_N", F1},
                                  {"lag_shear_N", F2},
                                  {"flap_shear_N", F3}});
  }
  j["pitch_link"] = {{"psi_deg", f.psi_deg}, {"moment_Nm", f.pitch_link_moment_Nm}};
  j["hub_loads"] = loads_json(f.hub_fixed, "fixed");
  j["hub_loads_rotating"] = loads_json(f.hub_rotating, nullptr);
  json vib;
  static const char* names[6] = {"Fx/T", "Fy/T", "Fz/T", "Mx/Q", "My/Q", "Mz/Q"};
  for (int c = 0; c < 6; ++c) vib[names[c]] = f.vibratory[static_cast<std::size_t>(c)];
  j["vibratory"] = {{std::to_string(f.blades) + "P", vib}};
  if (!f.tracking_tip_flap_m.empty()) {
    // Dissimilar blades: each blade's mean tip flap, then their mean, and the split (max - min).
    const Track t = track(f);
    json z = f.tracking_tip_flap_m;
    z.push_back(t.mean_m);
    j["tracking"] = {{"tip_flap_m", z}, {"split_m", t.split_m}};
  }
  j["modes"] = json::array();
  for (const ModeSummary& m : f.modes)
    j["modes"].push_back({{"kind", to_string(m.kind)}, {"order", m.order}, {"per_rev", m.per_rev}});
  if (f.wake) j["wake"] = wake_report_json(*f.wake);
  j["model"] = {
      {"harmonics", f.harmonics}, {"time_points", f.time_points}, {"inflow_states", f.inflow_states}, {"seconds", f.seconds}};
  return j.dump(indent);
}

void write_flight_json(const FlightResult& f, const std::filesystem::path& file) { write(flight_json(f), file); }

std::string manoeuvre_json(const ManoeuvreResult& m, int indent) {
  json j;
  j["rotor"] = m.rotor;
  j["blades"] = m.blades;
  j["rpm"] = m.rpm;
  j["units"] = {{"t_s", "s"},
                {"psi_deg", "deg"},
                {"hub_loads", "N, N m (hub frame, all blades on the hub)"},
                {"section_loads", "N m (blade 0, deflected section frame)"},
                {"tip_response", "m, deg (blade 0)"},
                {"airloads", "- (Mach^2 times the coefficients, blade 0)"}};
  j["trim"] = {{"converged", m.trim.converged},
               {"mu", m.trim.mu},
               {"shaft_deg", m.trim.shaft_deg},
               {"theta0_deg", m.trim.theta0_deg},
               {"theta1c_deg", m.trim.theta1c_deg},
               {"theta1s_deg", m.trim.theta1s_deg},
               {"CT", m.trim.perf.CT}};
  j["lead_in"] = {{"revolutions", m.lead_in_revolutions}, {"change", m.lead_in_change}};
  j["steps"] = m.steps;
  j["t_s"] = m.t_s;
  j["psi_deg"] = m.psi_deg;
  j["inputs"] = {{"pitch_rate_deg_s", m.pitch_rate_deg_s},
                 {"load_factor", m.load_factor},
                 {"theta0_deg", m.theta0_deg},
                 {"theta1c_deg", m.theta1c_deg},
                 {"theta1s_deg", m.theta1s_deg}};
  static const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (std::size_t c = 0; c < 6; ++c) j["hub_loads"][names[c]] = m.hub_loads[c];
  j["section_loads"] = json::array();
  for (const ManoeuvreSeries& s : m.section_loads)
    j["section_loads"].push_back(
        {{"r", s.r}, {"flap_moment_Nm", s.flap_moment_Nm}, {"lag_moment_Nm", s.lag_moment_Nm}, {"torsion_Nm", s.torsion_Nm}});
  j["airloads"] = json::array();
  for (const AirloadSeries& a : m.airloads) j["airloads"].push_back({{"r", a.r}, {"m2cn", a.m2cn}, {"m2cm", a.m2cm}});
  j["tip_response"] = {{"flap_m", m.tip_flap_m}, {"lag_m", m.tip_lag_m}, {"torsion_deg", m.tip_torsion_deg}};
  j["seconds"] = m.seconds;
  return j.dump(indent);
}

void write_manoeuvre_json(const ManoeuvreResult& m, const std::filesystem::path& file) { write(manoeuvre_json(m), file); }

}  // namespace cbm::dyn
