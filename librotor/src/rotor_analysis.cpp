// Rotor files through libdyn in one call each (cbm/cbm/rotor_analysis.hpp).
#include "cbm/rotor/rotor_analysis.hpp"

#include <chrono>
#include <numbers>

#include <fmt/format.h>

#include "cbm/rotor/blade_dyn.hpp"
#include "cbm/rotor/blade_outputs.hpp"
#include "cbm/rotor/input_checks.hpp"
#include "cbm/dyn/modes_io.hpp"
#include "cbm/rotor/rotor_io.hpp"
#include "cbm/error.hpp"

namespace cbm::rotor {
namespace {

using Clock = std::chrono::steady_clock;

std::string modes_item(const dyn::RotorModel& rotor, const RotorModesOptions& o) {
  if (!o.modes_item.empty()) return o.modes_item;
  return o.modes > 0 ? std::string("modes") : rotor.blade.name + ": fanplot.modes";
}

}  // namespace

RotorAnalysis read_rotor(const std::filesystem::path& rotor_file, int jobs,
                         const std::function<void(std::size_t, std::size_t, double)>& on_station) {
  check_jobs(jobs, "jobs");
  RotorAnalysis a;
  BladeAnalysisOptions o;
  o.jobs = jobs;
  o.on_station = on_station;
  static_cast<RotorFile&>(a) = read_rotor_file(rotor_file, sonata_station_source(o, &a.sections));
  a.file = rotor_file;
  // The blade file's warnings first, as the rotor reader met them.
  a.rotor.warnings.insert(a.rotor.warnings.begin(), a.sections.warnings.begin(), a.sections.warnings.end());
  return a;
}

const dyn::AeroelasticInputs& aeroelastic_inputs(const RotorAnalysis& r, const std::string& what) {
  if (!r.aeroelastic)
    throw InputError(r.file.empty() ? r.rotor.name : r.file.string(), "aero",
                     fmt::format("missing ({} needs the rotor file's aero block)", what));
  return *r.aeroelastic;
}

dyn::HoverResult analyse_hover(const dyn::RotorModel& rotor, const dyn::AeroelasticInputs& in, const dyn::HoverSpec& spec,
                               const dyn::AeroelasticOptions& o, const std::string& source) {
  check_hover_spec(spec, source);
  check_aeroelastic_options(o, rotor, source);
  return dyn::analyse_hover(rotor, in, spec, o);
}

dyn::FlightResult analyse_flight(const dyn::RotorModel& rotor, const dyn::AeroelasticInputs& in, const dyn::FlightSpec& spec,
                                 const dyn::AeroelasticOptions& o, const std::string& source) {
  check_flight_spec(spec, source);
  check_aeroelastic_options(o, rotor, source);
  return dyn::analyse_flight(rotor, in, spec, o);
}

dyn::HoverResult analyse_hover(const RotorAnalysis& r, const dyn::HoverSpec& spec, const dyn::AeroelasticOptions& o) {
  return analyse_hover(r.rotor, aeroelastic_inputs(r, "hover"), spec, o, r.file.string());
}

dyn::FlightResult analyse_flight(const RotorAnalysis& r, const dyn::FlightSpec& spec, const dyn::AeroelasticOptions& o) {
  return analyse_flight(r.rotor, aeroelastic_inputs(r, "flight"), spec, o, r.file.string());
}

dyn::ManoeuvreResult analyse_manoeuvre(const RotorAnalysis& r, const dyn::FlightSpec& flight, const dyn::ManoeuvreSpec& manoeuvre,
                                       const dyn::AeroelasticOptions& o, const dyn::ManoeuvreOptions& march) {
  return dyn::analyse_manoeuvre(r.rotor, aeroelastic_inputs(r, "manoeuvre"), flight, manoeuvre, o, march);
}

std::vector<std::string> check_mode_count(const dyn::BeamSystem& sys, int modes, const std::string& what) {
  const dyn::ModeCapacity c = dyn::mode_capacity(sys);
  if (modes > c.available)
    throw InputError("", what,
                     fmt::format("{} modes asked, but the beam model ({} elements, {} degrees of freedom) gives at most "
                                 "{}; raise --elements",
                                 modes, sys.elements.size(), sys.dofs, c.available));
  if (modes > c.resolved)
    return {
        fmt::format("{}: {} modes with {} beam elements: beyond the first {} the mesh resolves the modes poorly "
                    "(fewer than two elements per mode); raise --elements to {} or more",
                    what, modes, sys.elements.size(), c.resolved, dyn::elements_for_modes(modes))};
  return {};
}

ModesAnalysis analyse_modes(const dyn::RotorModel& rotor, std::optional<double> rpm, const RotorModesOptions& o) {
  const auto t0 = Clock::now();
  if (rpm) check_rpm(*rpm, o.rpm_item);
  check_count(o.elements, 1, kMaxElements, "elements");
  if (o.modes < 0)
    throw InputError("", modes_item(rotor, o), fmt::format("{}: a number of modes >= 1 (0: the rotor file's)", o.modes));
  ModesAnalysis out;
  out.rpm = rpm ? *rpm : rotor.nominal_rpm;
  out.system = dyn::build_beam_system(rotor.blade, {o.elements});
  dyn::EigenOptions eo;
  eo.modes = o.modes > 0 ? o.modes : rotor.fanplot.modes;
  out.warnings = check_mode_count(out.system, eo.modes, modes_item(rotor, o));
  eo.steady = o.steady;
  eo.problem = o.problem;
  out.modes = dyn::solve_modes(out.system, out.rpm * 2 * std::numbers::pi / 60.0, eo);
  check_modes_result(out.modes, rotor, out.rpm, rotor.name);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

void write_modes_outputs(const dyn::RotorModel& rotor, const ModesAnalysis& m, const std::filesystem::path& dir) {
  make_output_dir(dir);
  dyn::write_modes_json(m.modes, dir / "modes.json");
  dyn::write_modes_csv(m.system, m.modes, dir / "modes.csv");
  dyn::write_mode_shapes_csv(m.system, m.modes, dir / "mode_shapes.csv");
  dyn::write_mode_shapes_svg(m.system, m.modes, rotor.name, dir / "mode_shapes.svg");
}

FanPlotAnalysis analyse_fanplot(const dyn::RotorModel& rotor, const std::vector<double>& speeds_rpm, const RotorModesOptions& o) {
  const auto t0 = Clock::now();
  dyn::FanPlotOptions fo;
  fo.speeds_rpm = speeds_rpm.empty() ? dyn::sweep_speeds_rpm(rotor) : speeds_rpm;
  for (double s : fo.speeds_rpm) check_rpm(s, "fanplot speeds");
  check_count(o.elements, 1, kMaxElements, "elements");
  fo.modes = o.modes > 0 ? o.modes : rotor.fanplot.modes;
  fo.problem = o.problem;
  fo.mesh.elements = o.elements;
  fo.steady = o.steady;
  FanPlotAnalysis out;
  // The spares the fan plot solves for tracking (compute_fanplot) must exist too.
  out.warnings = check_mode_count(dyn::build_beam_system(rotor.blade, fo.mesh), fo.modes, modes_item(rotor, o));
  out.fanplot = dyn::compute_fanplot(rotor, fo);
  out.elements = fo.mesh.elements;
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

void write_fanplot_outputs(const dyn::FanPlot& fp, const std::filesystem::path& dir) {
  make_output_dir(dir);
  dyn::write_fanplot_json(fp, dir / "fanplot.json");
  dyn::write_fanplot_csv(fp, dir / "fanplot.csv");
  dyn::write_fanplot_svg(fp, dir / "fanplot.svg");
}

std::vector<double> linear_sweep(double from, double to, int steps, const std::string& item) {
  if (steps < 1 || (steps > 1 && !(to > from)))
    throw InputError("", item, fmt::format("need steps >= 1 and to > from (from {:g}, to {:g}, steps {})", from, to, steps));
  std::vector<double> v;
  for (int i = 0; i < steps; ++i) v.push_back(steps == 1 ? from : from + (to - from) * i / (steps - 1));
  return v;
}

}  // namespace cbm::rotor
