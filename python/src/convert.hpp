#pragma once
/// @file
/// Conversions the bindings share: robot states and trajectories between
/// Python tuples and rhocop's types, grids to numpy, names to enums, and a
/// configuration (a dict or a file) applied to mission parameters.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string_view>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/sensing/range_finder.hpp"

namespace rhocop::python {

namespace py = pybind11;

/// A state from (x, y) or (x, y, heading), heading "N", "E", "S" or "W"
/// (`fallback` when absent). Throws Error naming `what` for anything else.
[[nodiscard]] RobotState state_from_python(py::handle value, std::string_view what,
                                           Heading fallback = Heading::south);
/// (x, y, heading).
[[nodiscard]] py::tuple state_to_python(const RobotState& s);

/// A list of states (`what` names it in messages).
[[nodiscard]] std::vector<RobotState> states_from_python(py::handle values, std::string_view what);
[[nodiscard]] py::list states_to_python(const std::vector<RobotState>& states);

/// A list of trajectories, each a list of states.
[[nodiscard]] std::vector<Trajectory> trajectories_from_python(py::handle values);
[[nodiscard]] py::list trajectories_to_python(const std::vector<Trajectory>& plan);

/// Robots x states x 3 (x, y, heading 0-3 for N E S W), for trajectories of
/// one length.
[[nodiscard]] py::array_t<std::int32_t> trajectories_to_numpy(const std::vector<Trajectory>& plan);

/// A height x width numpy array, indexed [y, x], of `value(cell)` for
/// every cell.
template <typename T, typename F>
[[nodiscard]] py::array_t<T> cells_to_numpy(int width, int height, F value) {
  py::array_t<T> out({py::ssize_t{height}, py::ssize_t{width}});
  auto view = out.template mutable_unchecked<2>();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      view(y, x) = value(Cell{x, y});
    }
  }
  return out;
}

/// A copy of a (y, x) grid as a numpy array of the same shape.
template <typename T>
[[nodiscard]] py::array_t<T> grid_to_numpy(const GridArray<T>& grid) {
  return cells_to_numpy<T>(static_cast<int>(grid.cols()), static_cast<int>(grid.rows()),
                           [&grid](Cell c) { return grid(c.y, c.x); });
}

/// "turtlebot" or "grid"; throws Error otherwise.
[[nodiscard]] MotionModelKind motion_from_name(std::string_view name);
/// "centre" or "face" (a range finder's ObstacleSighting); throws Error
/// otherwise.
[[nodiscard]] ObstacleSighting sighting_from_name(std::string_view name);
/// "rhocop", "ideal", "solo" or "total"; throws Error otherwise.
[[nodiscard]] MissionMode mode_from_name(std::string_view name);

/// The paper preset when `preset` is "paper" (None keeps rhocop's
/// defaults), then `config`: a dict with the keys of a configuration file
/// (docs/cli.md), or the path of one. Throws Error for another preset,
/// ParseError for a bad key or value.
void apply_preset_and_config(py::handle preset, py::handle config, MissionParams& params);

}  // namespace rhocop::python
