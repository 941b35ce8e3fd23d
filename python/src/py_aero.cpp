// The pitching airfoil in Python (FORMATS.md sections 9 and 11): cbm.airfoil(airfoil, mach=, alpha=(mean,
// amplitude), k=, unsteady=) returns the airfoil.json document of `cbm airfoil` as a dict.
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include <pybind11/stl.h>

#include "cbm/aero/airfoil_run.hpp"
#include "py_common.hpp"

namespace cbm::python {

void bind_aero(py::module_& m) {
  m.def(
      "airfoil",
      [](const std::string& airfoil, double mach, std::pair<double, double> alpha, double k, const std::string& unsteady,
         int cycles, std::optional<std::string> constants) {
        aero::PitchingAirfoilSpec spec;
        spec.airfoil = airfoil;
        spec.mach = mach;
        spec.alpha_mean_deg = alpha.first;
        spec.alpha_amplitude_deg = alpha.second;
        spec.k = k;
        spec.model = aero::parse_unsteady_model(unsteady, "", "unsteady");
        spec.cycles = cycles;
        spec.constants_file = constants.value_or("");
        std::string text;
        {
          py::gil_scoped_release release;
          text = aero::airfoil_json(aero::run_pitching_airfoil(spec));
        }
        return json_to_python(text);
      },
      py::arg("airfoil"), py::kw_only(), py::arg("mach"), py::arg("alpha"), py::arg("k"),
      py::arg("unsteady") = "leishman_beddoes", py::arg("cycles") = 0, py::arg("constants") = py::none(),
      "One 2-D section pitching about its quarter chord, alpha(t) = mean + amplitude sin(omega t) [deg], reduced "
      "frequency k = omega c / (2 V), at Mach `mach`, through the unsteady model `unsteady` (quasi_steady, theodorsen, "
      "leishman_beddoes). `airfoil`: 'naca0012', 'linear:LIFT_SLOPE' or a C81 table path (with `constants`, a YAML file "
      "of dynamic-stall constants). `cycles`: cycles marched, 0 until the cycle repeats. Returns the airfoil.json "
      "document of `cbm airfoil` (FORMATS.md section 11) as a dict: the last cycle and the static curves.");
}

}  // namespace cbm::python
