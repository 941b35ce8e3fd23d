#pragma once
// Shared pieces of the Python module (`import cbm`, FORMATS.md section 9): the wrapped value types
// and the conversions between them and numpy.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "cbm/cbm.hpp"

namespace cbm::python {

namespace py = pybind11;

/// A section mesh: built by hand from numpy arrays, or by Section.mesh() (then `model` keeps the
/// regions, so that strength results name the layers).
struct Mesh {
  SectionMesh mesh;
  std::shared_ptr<const SectionModel> model;  // null for hand-built meshes
};

/// A solved section: properties, 3-D recovery, strength.
struct Solver {
  std::shared_ptr<const SectionSolver> solver;
  std::shared_ptr<const SectionModel> model;
  std::string source;
};

/// A rotor file read (with its SONATA sections solved when it has a SONATA blade).
struct Rotor {
  std::shared_ptr<const RotorAnalysis> analysis;
  std::string path;
};

/// A JSON text as a Python dict (json.loads).
py::object json_to_python(const std::string& text);
/// A Python object as JSON text (json.dumps), for dict input.
std::string python_to_json(const py::handle& obj);

void bind_section(py::module_& m);
void bind_rotor(py::module_& m);
void bind_airframe(py::module_& m);
void bind_aero(py::module_& m);

}  // namespace cbm::python
