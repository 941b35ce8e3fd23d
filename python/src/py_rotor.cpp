// Blades and rotors in Python: analyse_blade -> [Station]; read_rotor -> Rotor with .modes(),
// .fanplot(), .hover(), .flight() returning the JSON documents of FORMATS.md sections 5 and 7.
#include <cmath>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "cbm/dyn/airframe.hpp"
#include "cbm/rotor/aero_outputs.hpp"
#include "cbm/rotor/input_checks.hpp"
#include "py_common.hpp"

namespace cbm::python {
namespace {

struct Station {
  double r = 0.0;
  SectionProperties props;
  Mesh mesh;
};

double number(const py::handle& v, const std::string& item) {
  try {
    const double x = v.cast<double>();
    if (!std::isfinite(x)) throw InputError("trim", item, "not a finite number");
    return x;
  } catch (const py::cast_error&) {
    throw InputError("trim", item, "expected a number");
  }
}

/// trim={'type': 'wind_tunnel', 'ct': 0.0064, ...}: the keys of the rotor file's flight.trim block.
dyn::TrimSpec trim_from_dict(const py::dict& d) {
  dyn::TrimSpec t;
  if (!d.contains("type")) throw InputError("trim", "type", "missing (wind_tunnel, moments, propulsive or none)");
  const std::string type = py::str(d["type"]);
  if (type == "wind_tunnel")
    t.type = dyn::TrimType::WindTunnel;
  else if (type == "moments")
    t.type = dyn::TrimType::Moments;
  else if (type == "propulsive")
    t.type = dyn::TrimType::Propulsive;
  else if (type == "none")
    t.type = dyn::TrimType::None;
  else
    throw InputError("trim", "type", "'" + type + "': expected wind_tunnel, moments, propulsive or none");
  for (const auto& kv : d) {
    const std::string k = py::str(kv.first);
    if (k == "type") continue;
    if (k == "ct")
      t.ct = number(kv.second, k);
    else if (k == "roll_Nm")
      t.roll_Nm = number(kv.second, k);
    else if (k == "pitch_Nm")
      t.pitch_Nm = number(kv.second, k);
    else if (k == "weight_N")
      t.weight_N = number(kv.second, k);
    else if (k == "drag_area_m2")
      t.drag_area_m2 = number(kv.second, k);
    else if (k == "controls") {
      const py::dict c = kv.second.cast<py::dict>();
      for (const auto& cv : c) {
        const std::string ck = py::str(cv.first);
        const double x = number(cv.second, "controls." + ck);
        if (ck == "theta0_deg")
          t.theta0_deg = x;
        else if (ck == "theta1c_deg")
          t.theta1c_deg = x;
        else if (ck == "theta1s_deg")
          t.theta1s_deg = x;
        else
          throw InputError("trim", "controls." + ck, "unknown key (theta0_deg, theta1c_deg, theta1s_deg)");
      }
      t.controls_given = true;
    } else {
      throw InputError("trim", k, "unknown key (type, ct, roll_Nm, pitch_Nm, weight_N, drag_area_m2, controls)");
    }
  }
  if ((t.type == dyn::TrimType::WindTunnel || t.type == dyn::TrimType::Moments) && !(t.ct > 0))
    throw InputError("trim", "ct", "a positive thrust coefficient target is needed");
  if (t.type == dyn::TrimType::Propulsive && !(t.weight_N > 0)) throw InputError("trim", "weight_N", "must be positive");
  if (t.type == dyn::TrimType::None && !t.controls_given)
    throw InputError("trim", "controls", "trim none needs the controls {theta0_deg, theta1c_deg, theta1s_deg}");
  return t;
}

RotorModesOptions modes_options(const Rotor& r, std::optional<int> modes, int elements) {
  // As the CLI's --modes and --elements (0 would mean "the file's" inside).
  if (modes) check_count(*modes, 1, 100000, "modes");
  check_count(elements, 1, kMaxElements, "elements");
  RotorModesOptions o;
  o.modes = modes.value_or(0);
  o.elements = elements;
  o.modes_item = modes ? std::string("modes") : r.path + ": fanplot.modes";
  return o;
}

const dyn::RotorModel& model(const Rotor& r) { return r.analysis->rotor; }

}  // namespace

void bind_rotor(py::module_& m) {
  py::class_<Station>(m, "Station", "One analysed station of a blade.")
      .def_readonly("r", &Station::r, "SONATA position r/R [-]")
      .def_property_readonly(
          "name", [](const Station& s) { return s.props.name; }, "section name")
      .def_readonly("properties", &Station::props, "cbm.SectionProperties about the pitch axis (twist in the matrices)")
      .def_readonly("mesh", &Station::mesh, "cbm.SectionMesh of the station")
      .def("__repr__", [](const Station& s) { return fmt::format("cbm.Station(r={:g}, '{}')", s.r, s.props.name); });

  m.def(
      "analyse_blade",
      [](const std::string& path, int jobs) {
        check_jobs(jobs, "jobs");
        AnalysedBlade b;
        {
          py::gil_scoped_release release;
          b = analyse_blade(path, jobs);
        }
        std::vector<Station> out;
        for (AnalysedStation& s : b.stations) {
          Station st;
          st.r = s.r;
          st.props = s.props;
          st.mesh.mesh = s.model.mesh;
          st.mesh.model = std::make_shared<const SectionModel>(std::move(s.model));
          out.push_back(std::move(st));
        }
        if (!b.warnings.empty()) {
          py::object warn = py::module_::import("warnings").attr("warn");
          for (const std::string& w : b.warnings) warn(w);
        }
        return out;
      },
      py::arg("path"), py::arg("jobs") = 2,
      "Every station of a SONATA blade file (FORMATS.md section 2) meshed and solved, `jobs` stations at a time "
      "(threads; the GIL is released) -> [cbm.Station] in span order. The blade reader's warnings go to Python's "
      "warnings module.");

  py::class_<Rotor>(m, "Rotor",
                    "A rotor file (FORMATS.md sections 6 and 7) read, its SONATA sections solved when it has a SONATA "
                    "blade. Frequencies [Hz], speeds [rev/min], angles [deg].")
      .def_property_readonly(
          "name", [](const Rotor& r) { return model(r).name; }, "rotor name")
      .def_property_readonly(
          "blades", [](const Rotor& r) { return model(r).blades; }, "number of blades")
      .def_property_readonly(
          "radius", [](const Rotor& r) { return model(r).blade.radius; }, "rotor radius [m]")
      .def_property_readonly(
          "nominal_rpm", [](const Rotor& r) { return model(r).nominal_rpm; }, "nominal speed [rev/min]")
      .def_property_readonly(
          "warnings", [](const Rotor& r) { return model(r).warnings; }, "reader warnings, one line each")
      .def_property_readonly(
          "stations",
          [](const Rotor& r) {
            py::list out;
            for (const dyn::Station& s : model(r).blade.stations) {
              py::dict d;
              d["r"] = s.r;
              py::array_t<double> k({6, 6}), mm({6, 6});
              for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) k.mutable_at(i, j) = s.stiffness(i, j), mm.mutable_at(i, j) = s.mass(i, j);
              d["stiffness"] = k, d["mass"] = mm, d["twist_deg"] = s.twist_deg;
              out.append(d);
            }
            return out;
          },
          "the structural stations [{r (arc length 0..1), stiffness 6x6, mass 6x6, twist_deg}]")
      .def(
          "modes",
          [](const Rotor& r, std::optional<double> rpm, std::optional<int> modes, int elements) {
            std::string text;
            std::vector<std::string> warnings;
            {
              py::gil_scoped_release release;
              const ModesAnalysis a = analyse_modes(model(r), rpm, modes_options(r, modes, elements));
              warnings = a.warnings;
              text = dyn::modes_json(a.modes);
            }
            for (const std::string& w : warnings) py::module_::import("warnings").attr("warn")(w);
            return json_to_python(text);
          },
          py::arg("rpm") = py::none(), py::arg("modes") = py::none(), py::arg("elements") = 40,
          "Natural frequencies at rpm [rev/min] (None: the nominal speed), with Coriolis, about the nonlinear steady "
          "state, as `cbm modes`: the modes.json document (FORMATS.md section 5) as a dict. modes: how many (None: the "
          "rotor file's fanplot.modes); elements: beam elements along the blade. Releases the GIL.")
      .def(
          "fanplot",
          [](const Rotor& r, std::optional<double> from, std::optional<double> to, std::optional<int> steps,
             std::optional<int> modes, int elements) {
            if ((from || to || steps) && !(from && to && steps))
              throw InputError("fanplot", "rpm_from, rpm_to, steps", "give all three (or none: the rotor file's fanplot block)");
            const std::vector<double> speeds = from ? linear_sweep(*from, *to, *steps, "fanplot") : std::vector<double>{};
            if (from && (*steps < 2 || *from < 0))
              throw InputError("fanplot", "rpm_from, steps", "need 0 <= rpm_from and steps >= 2");
            std::string text;
            std::vector<std::string> warnings;
            {
              py::gil_scoped_release release;
              const FanPlotAnalysis a = analyse_fanplot(model(r), speeds, modes_options(r, modes, elements));
              warnings = a.warnings;
              text = dyn::fanplot_json(a.fanplot);
            }
            for (const std::string& w : warnings) py::module_::import("warnings").attr("warn")(w);
            return json_to_python(text);
          },
          py::arg("rpm_from") = py::none(), py::arg("rpm_to") = py::none(), py::arg("steps") = py::none(),
          py::arg("modes") = py::none(), py::arg("elements") = 40,
          "Fan plot from rpm_from to rpm_to [rev/min] in `steps` speeds (None: the rotor file's fanplot block), as "
          "`cbm fanplot`: the fanplot.json document (FORMATS.md section 5) as a dict. Releases the GIL.")
      .def(
          "hover",
          [](const Rotor& r, const py::object& collective_deg) {
            dyn::HoverSpec spec;
            if (collective_deg.is_none()) {
              aeroelastic_inputs(*r.analysis, "hover");
              if (!r.analysis->hover) throw InputError(r.path, "hover", "missing (give a hover block or collective_deg)");
              spec = *r.analysis->hover;
            } else if (py::isinstance<py::float_>(collective_deg) || py::isinstance<py::int_>(collective_deg)) {
              spec.collective_deg = {collective_deg.cast<double>()};
            } else {
              spec.collective_deg = collective_deg.cast<std::vector<double>>();
            }
            std::string text;
            {
              py::gil_scoped_release release;
              text = hover_document(*r.analysis, analyse_hover(*r.analysis, spec));
            }
            return json_to_python(text);
          },
          py::arg("collective_deg") = py::none(),
          "Aeroelastic hover at the collective(s) theta0 [deg] (a number or a list; None: the rotor file's hover block), "
          "as `cbm hover`: the hover.json document (FORMATS.md section 7) as a dict. Releases the GIL.")
      .def(
          "flight",
          [](const Rotor& r, std::optional<double> mu, std::optional<double> shaft_deg, const std::optional<py::dict>& trim,
             bool coupled) {
            const dyn::AeroelasticInputs& in = aeroelastic_inputs(*r.analysis, "flight");
            if (coupled && !in.airframe)
              throw InputError(r.path, "airframe",
                               "coupled=True needs the rotor file's `airframe: FILE.yaml` (FORMATS.md section 12)");
            dyn::FlightSpec spec;
            if (r.analysis->flight)
              spec = *r.analysis->flight;
            else if (!mu || !trim)
              throw InputError(r.path, "flight", "missing (give a flight block, or mu and trim)");
            if (mu) spec.mu = *mu, spec.speed.reset();
            if (shaft_deg) spec.shaft_deg = *shaft_deg;
            if (trim) spec.trim = trim_from_dict(*trim);
            std::string text, vibration;
            {
              py::gil_scoped_release release;
              dyn::AeroelasticOptions options;
              options.coupled = coupled;
              const dyn::FlightResult f = analyse_flight(*r.analysis, spec, options);
              text = flight_document(*r.analysis, f);
              if (f.vibration) vibration = dyn::vibration_json(*f.vibration, -1);
            }
            py::object out = json_to_python(text);
            if (!vibration.empty()) out["vibration"] = json_to_python(vibration);
            return out;
          },
          py::kw_only(), py::arg("mu") = py::none(), py::arg("shaft_deg") = py::none(), py::arg("trim") = py::none(),
          py::arg("coupled") = false,
          "Trimmed forward flight, as `cbm flight`: advance ratio mu [-], shaft angle shaft_deg [deg] (positive nose up), "
          "trim a dict of the rotor file's flight.trim keys ({'type': 'wind_tunnel', 'ct': 0.0064}, ...); None keeps the "
          "rotor file's. coupled=True moves the hub with the rotor file's airframe (`cbm flight --coupled`) and adds "
          "the vibration.json document (FORMATS.md section 12) under 'vibration'. Returns the flight.json document "
          "(FORMATS.md section 7) as a dict (converged: false when the trim did not converge). Releases the GIL.")
      .def(
          "manoeuvre",
          [](const Rotor& r, int steps_per_rev, int lead_in) {
            aeroelastic_inputs(*r.analysis, "manoeuvre");
            if (!r.analysis->flight)
              throw InputError(r.path, "flight", "missing (the trimmed condition the manoeuvre starts from)");
            if (!r.analysis->manoeuvre) throw InputError(r.path, "manoeuvre", "missing (duration_s, t_s and the histories)");
            if (steps_per_rev < 36 || steps_per_rev > 3600) throw InputError(r.path, "steps_per_rev", "must lie in 36..3600");
            if (lead_in < 0 || lead_in > 200) throw InputError(r.path, "lead_in", "must lie in 0..200 revolutions");
            dyn::ManoeuvreOptions mo;
            mo.steps_per_rev = steps_per_rev;
            mo.lead_in_revolutions = lead_in;
            std::string text;
            {
              py::gil_scoped_release release;
              text = dyn::manoeuvre_json(analyse_manoeuvre(*r.analysis, *r.analysis->flight, *r.analysis->manoeuvre, {}, mo));
            }
            return json_to_python(text);
          },
          py::kw_only(), py::arg("steps_per_rev") = 360, py::arg("lead_in") = 3,
          "The rotor file's manoeuvre from its trimmed flight, as `cbm manoeuvre`: the manoeuvre.json document "
          "(FORMATS.md section 7) as a dict. Releases the GIL.");

  m.def(
      "read_rotor",
      [](const std::string& path, int jobs) {
        check_jobs(jobs, "jobs");
        Rotor r;
        r.path = path;
        {
          py::gil_scoped_release release;
          r.analysis = std::make_shared<const RotorAnalysis>(read_rotor(path, jobs));
        }
        return r;
      },
      py::arg("path"), py::arg("jobs") = 2,
      "Reads a rotor file (FORMATS.md section 6); a SONATA blade's sections are meshed and solved with `jobs` threads "
      "(the GIL is released). Its warnings are in Rotor.warnings.");
}

}  // namespace cbm::python
