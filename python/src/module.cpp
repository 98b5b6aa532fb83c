/// The `rhocop` Python module (docs/python.md): rhocop's errors become
/// Python exceptions carrying rhocop's messages, then each part is bound.

#include <pybind11/pybind11.h>

#include <string>

#include "bindings.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/version.hpp"

PYBIND11_MODULE(rhocop, m) {
  namespace py = pybind11;
  m.doc() =
      "Receding horizon multi-robot coverage (RHOCOP, Das and Saha): workspaces, whole "
      "missions, the global planner's step API and cluster planners written in Python.";
  m.attr("__version__") = std::string(rhocop::version());

  // Translators run newest first, so the base is registered before the
  // kinds derived from it.
  const auto error = py::register_exception<rhocop::Error>(m, "Error");
  py::register_exception<rhocop::ParseError>(m, "ParseError", error);
  py::register_exception<rhocop::FileError>(m, "FileError", error);
  py::register_exception<rhocop::LimitError>(m, "LimitError", error);

  rhocop::python::bind_workspace(m);
  rhocop::python::bind_planners(m);
  rhocop::python::bind_step_api(m);
  rhocop::python::bind_mission(m);
}
