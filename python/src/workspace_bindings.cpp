/// Workspaces: read from disk, built from numpy arrays (0 free, 1 obstacle,
/// -1 unknown, indexed [y, x]) and handed back as such.

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop::python {
namespace {

namespace py = pybind11;

/// The numpy value of each CellState.
constexpr std::int8_t kFree = 0;
constexpr std::int8_t kObstacle = 1;
constexpr std::int8_t kUnknown = -1;

LoadedWorkspace from_numpy(const py::array& array, const std::string& source) {
  if (array.ndim() != 2) {
    throw Error(fmt::format("a workspace array must have 2 dimensions (rows y, columns x), not {}",
                            array.ndim()));
  }
  const char kind = array.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') {
    throw Error(fmt::format("a workspace array must hold numbers or booleans, not dtype {}",
                            std::string(py::str(array.dtype()))));
  }
  const auto height = array.shape(0);
  const auto width = array.shape(1);
  if (height > INT32_MAX || width > INT32_MAX) {
    throw LimitError(fmt::format("a workspace array of {} x {} cells is too large", width, height));
  }
  check_workspace_dimensions(static_cast<int>(width), static_cast<int>(height));
  const auto values = py::array_t<double, py::array::forcecast>::ensure(array);
  const auto view = values.unchecked<2>();
  WorkspaceGrid grid(static_cast<int>(width), static_cast<int>(height));
  for (py::ssize_t y = 0; y < height; ++y) {
    for (py::ssize_t x = 0; x < width; ++x) {
      const double v = view(y, x);
      const Cell c{static_cast<int>(x), static_cast<int>(y)};
      if (v == kObstacle) {
        grid.set(c, CellState::obstacle);
      } else if (v == kUnknown) {
        grid.set(c, CellState::unknown);
      } else if (v != kFree) {
        throw Error(fmt::format(
            "workspace array [{}, {}] (y, x) is {}: cells are 0 free, 1 obstacle or -1 unknown", y,
            x, v));
      }
    }
  }
  return {std::move(grid), source, std::nullopt, std::nullopt, {}, std::nullopt};
}

py::array_t<std::int8_t> to_numpy(const WorkspaceGrid& grid) {
  py::array_t<std::int8_t> out({py::ssize_t{grid.height()}, py::ssize_t{grid.width()}});
  auto view = out.mutable_unchecked<2>();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const CellState s = *grid.state({x, y});
      view(y, x) = s == CellState::free ? kFree : s == CellState::obstacle ? kObstacle : kUnknown;
    }
  }
  return out;
}

CoarseningPolicy coarsening(double occupied_fraction, const std::string& unknown_as) {
  CoarseningPolicy policy;
  policy.occupied_fraction = occupied_fraction;
  if (unknown_as == "free") {
    policy.unknown_as = CellState::free;
  } else if (unknown_as == "obstacle") {
    policy.unknown_as = CellState::obstacle;
  } else if (unknown_as != "unknown") {
    throw Error(fmt::format("unknown_as must be \"unknown\", \"free\" or \"obstacle\", not \"{}\"",
                            unknown_as));
  }
  policy.check();
  return policy;
}

}  // namespace

void bind_workspace(py::module_& m) {
  py::class_<LoadedWorkspace>(m, "Workspace",
                              "A true workspace: an occupancy grid of free, obstacle and unknown "
                              "cells, with where it came from.")
      .def_static("from_numpy", &from_numpy, py::arg("array"), py::arg("source") = "numpy",
                  "A workspace from a 2-D array indexed [y, x]: 0 free, 1 obstacle, -1 unknown "
                  "(booleans: True is an obstacle). `source` names it in records.")
      .def_static(
          "from_rows",
          [](const std::vector<std::string>& rows, const std::string& source) {
            return LoadedWorkspace{WorkspaceGrid::from_rows(rows),
                                   source,
                                   std::nullopt,
                                   std::nullopt,
                                   {},
                                   std::nullopt};
          },
          py::arg("rows"), py::arg("source") = "rows",
          "A workspace from rows of '.' free, '@' obstacle and '?' unknown.")
      .def(
          "to_numpy", [](const LoadedWorkspace& w) { return to_numpy(w.grid); },
          "The cells as an int8 array indexed [y, x]: 0 free, 1 obstacle, -1 unknown.")
      .def_property_readonly("width", [](const LoadedWorkspace& w) { return w.grid.width(); })
      .def_property_readonly("height", [](const LoadedWorkspace& w) { return w.grid.height(); })
      .def_property_readonly("source", [](const LoadedWorkspace& w) { return w.source; })
      .def_property_readonly(
          "cell_size", [](const LoadedWorkspace& w) { return w.cell_size_m; },
          "Metres per cell when the format says (a ROS map), else None.")
      .def_property_readonly("free_cells",
                             [](const LoadedWorkspace& w) { return w.grid.count(CellState::free); })
      .def(
          "summary",
          [](const LoadedWorkspace& w) {
            const WorkspaceSummary s = summarize(w.grid);
            py::dict d;
            d["width"] = s.width;
            d["height"] = s.height;
            d["free_cells"] = s.free_cells;
            d["obstacle_cells"] = s.obstacle_cells;
            d["unknown_cells"] = s.unknown_cells;
            d["largest_component"] = s.largest_component;
            return d;
          },
          "The counts `rhocop info` reports.")
      .def(
          "save",
          [](const LoadedWorkspace& w, const std::filesystem::path& path) {
            write_file(path, format_movingai_map(w.grid));
          },
          py::arg("path"),
          "Writes the workspace as a MovingAI .map (unknown cells as 'T', read back as "
          "obstacles), for `rhocop validate` and the referee.")
      .def("__repr__", [](const LoadedWorkspace& w) {
        return fmt::format("<rhocop.Workspace {} x {}, {} free cells, from {}>", w.grid.width(),
                           w.grid.height(), w.grid.count(CellState::free), w.source);
      });

  m.def(
      "load_workspace",
      [](const std::filesystem::path& path, std::optional<double> cell_size,
         double occupied_fraction, const std::string& unknown_as) {
        return load_workspace(path, cell_size, coarsening(occupied_fraction, unknown_as));
      },
      py::arg("path"), py::arg("cell_size") = py::none(), py::arg("occupied_fraction") = 0.0,
      py::arg("unknown_as") = "unknown",
      "Reads a MovingAI .map or a ROS map_server .yaml. A ROS map may be coarsened to "
      "`cell_size` metres, a coarse cell free when at most `occupied_fraction` of its pixels "
      "are not, unknown pixels counting as `unknown_as`.");
}

}  // namespace rhocop::python
