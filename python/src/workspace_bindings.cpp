/// Workspaces: read from disk, built from numpy arrays (0 free, 1 obstacle,
/// -1 unknown, indexed [y, x]) and handed back as such.

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "convert.hpp"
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
  return cells_to_numpy<std::int8_t>(grid.width(), grid.height(), [&grid](Cell c) {
    const CellState s = *grid.state(c);
    return s == CellState::free ? kFree : s == CellState::obstacle ? kObstacle : kUnknown;
  });
}

const GridFrame& framed(const LoadedWorkspace& w) {
  if (!w.frame) {
    throw Error(w.source + ": this workspace has no world frame (a MovingAI map or an array)");
  }
  return *w.frame;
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
      .def_static(
          "from_occupancy_grid",
          [](const py::array& data, int width, int height, double resolution,
             std::array<double, 3> origin, const std::string& source) {
            if (data.dtype().kind() != 'i' && data.dtype().kind() != 'u') {
              throw Error("occupancy data must be integers: -1 unknown, 0..100 occupied");
            }
            const auto values = py::array_t<std::int64_t, py::array::forcecast>::ensure(data);
            std::vector<std::int8_t> bytes;
            bytes.reserve(static_cast<std::size_t>(values.size()));
            const std::int64_t* first = values.data();
            for (py::ssize_t i = 0; i < values.size(); ++i) {
              // Past int8, a value is as wrong as 101: the reader names it.
              bytes.push_back(first[i] < -128 || first[i] > 127
                                  ? std::int8_t{127}
                                  : static_cast<std::int8_t>(first[i]));
            }
            GridFrame frame;
            frame.width = width;
            frame.height = height;
            frame.resolution = resolution;
            frame.origin = {origin[0], origin[1]};
            frame.origin_yaw = origin[2];
            return workspace_from_occupancy_grid(bytes, frame, {}, source);
          },
          py::arg("data"), py::arg("width"), py::arg("height"), py::arg("resolution"),
          py::arg("origin") = std::array<double, 3>{0.0, 0.0, 0.0},
          py::arg("source") = "occupancy grid",
          "A workspace from a nav_msgs/OccupancyGrid's data (row-major from the origin, so its "
          "first row is the bottom of the map; -1 unknown, 0..100) and metadata.")
      .def_property_readonly(
          "frame",
          [](const LoadedWorkspace& w) -> py::object {
            if (!w.frame) {
              return py::none();
            }
            py::dict d;
            d["width"] = w.frame->width;
            d["height"] = w.frame->height;
            d["resolution"] = w.frame->resolution;
            d["origin"] = py::make_tuple(w.frame->origin.x, w.frame->origin.y, w.frame->origin_yaw);
            return d;
          },
          "Where the grid lies in the world (a ROS map, an occupancy grid), else None.")
      .def(
          "cell_at",
          [](const LoadedWorkspace& w, double x, double y) -> py::object {
            const std::optional<Cell> c = framed(w).cell_at({x, y});
            return c ? py::object(py::make_tuple(c->x, c->y)) : py::object(py::none());
          },
          py::arg("x"), py::arg("y"), "The cell (x, y) holding a world point, or None outside.")
      .def(
          "cell_center",
          [](const LoadedWorkspace& w, int x, int y) {
            const WorldPoint p = framed(w).cell_center({x, y});
            return py::make_tuple(p.x, p.y);
          },
          py::arg("x"), py::arg("y"), "The world point at the centre of cell (x, y).")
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
