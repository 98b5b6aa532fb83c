#include "convert.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>

#include "rhocop/core/error.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/mission/mission_config.hpp"

namespace rhocop::python {
namespace {

int coordinate(py::handle value, std::string_view what, std::string_view axis) {
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) {
    throw Error(fmt::format("{}: {} must be an integer, not {}", what, axis,
                            std::string(py::str(py::type::handle_of(value).attr("__name__")))));
  }
  const auto v = value.cast<long long>();
  if (v < INT32_MIN || v > INT32_MAX) {
    throw Error(fmt::format("{}: {} {} is out of range", what, axis, v));
  }
  return static_cast<int>(v);
}

}  // namespace

RobotState state_from_python(py::handle value, std::string_view what, Heading fallback) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) {
    throw Error(fmt::format("{}: expected (x, y) or (x, y, heading), got {}", what,
                            std::string(py::repr(value))));
  }
  const auto seq = py::reinterpret_borrow<py::sequence>(value);
  if (seq.size() != 2 && seq.size() != 3) {
    throw Error(fmt::format("{}: expected (x, y) or (x, y, heading), got {}", what,
                            std::string(py::repr(value))));
  }
  RobotState s{{coordinate(seq[0], what, "x"), coordinate(seq[1], what, "y")}, fallback};
  if (seq.size() == 3) {
    const py::object h = seq[2];
    const std::optional<Heading> parsed =
        py::isinstance<py::str>(h) ? parse_heading(h.cast<std::string>()) : std::nullopt;
    if (!parsed) {
      throw Error(fmt::format("{}: heading must be \"N\", \"E\", \"S\" or \"W\", got {}", what,
                              std::string(py::repr(h))));
    }
    s.heading = *parsed;
  }
  return s;
}

py::tuple state_to_python(const RobotState& s) {
  return py::make_tuple(s.cell.x, s.cell.y, std::string(heading_name(s.heading)));
}

std::vector<RobotState> states_from_python(py::handle values, std::string_view what) {
  if (!py::isinstance<py::sequence>(values) || py::isinstance<py::str>(values)) {
    throw Error(fmt::format("{}: expected a list of (x, y[, heading])", what));
  }
  std::vector<RobotState> out;
  std::size_t i = 0;
  for (py::handle v : py::reinterpret_borrow<py::sequence>(values)) {
    out.push_back(state_from_python(v, fmt::format("{} {}", what, i)));
    ++i;
  }
  return out;
}

py::list states_to_python(const std::vector<RobotState>& states) {
  py::list out;
  for (const RobotState& s : states) {
    out.append(state_to_python(s));
  }
  return out;
}

std::vector<Trajectory> trajectories_from_python(py::handle values) {
  if (!py::isinstance<py::sequence>(values) || py::isinstance<py::str>(values)) {
    throw Error("a plan must be a list of trajectories, one per robot");
  }
  std::vector<Trajectory> out;
  std::size_t r = 0;
  for (py::handle t : py::reinterpret_borrow<py::sequence>(values)) {
    out.push_back(states_from_python(t, fmt::format("plan: robot {} state", r)));
    ++r;
  }
  return out;
}

py::list trajectories_to_python(const std::vector<Trajectory>& plan) {
  py::list out;
  for (const Trajectory& t : plan) {
    out.append(states_to_python(t));
  }
  return out;
}

py::array_t<std::int32_t> trajectories_to_numpy(const std::vector<Trajectory>& plan) {
  const std::size_t steps = plan.empty() ? 0 : plan.front().size();
  py::array_t<std::int32_t> out(
      {static_cast<py::ssize_t>(plan.size()), static_cast<py::ssize_t>(steps), py::ssize_t{3}});
  auto view = out.mutable_unchecked<3>();
  for (std::size_t r = 0; r < plan.size(); ++r) {
    for (std::size_t t = 0; t < steps && t < plan[r].size(); ++t) {
      const RobotState& s = plan[r][t];
      const auto ri = static_cast<py::ssize_t>(r);
      const auto ti = static_cast<py::ssize_t>(t);
      view(ri, ti, 0) = s.cell.x;
      view(ri, ti, 1) = s.cell.y;
      view(ri, ti, 2) = static_cast<std::int32_t>(s.heading);
    }
  }
  return out;
}

MotionModelKind motion_from_name(std::string_view name) {
  if (const auto kind = parse_motion_model(name)) {
    return *kind;
  }
  throw Error(fmt::format("unknown motion model \"{}\" ({})", name,
                          fmt::join(motion_model_names(), " or ")));
}

ObstacleSighting sighting_from_name(std::string_view name) {
  if (const auto sighting = parse_obstacle_sighting(name)) {
    return *sighting;
  }
  throw Error(fmt::format("unknown obstacle sighting \"{}\" ({})", name,
                          fmt::join(obstacle_sighting_names(), " or ")));
}

MissionMode mode_from_name(std::string_view name) {
  if (const auto mode = parse_mission_mode(name)) {
    return *mode;
  }
  throw Error(
      fmt::format("unknown mode \"{}\" (one of {})", name, fmt::join(mission_mode_names(), ", ")));
}

void apply_preset_and_config(py::handle preset, py::handle config, MissionParams& params) {
  if (!preset.is_none()) {
    const std::string name = py::str(preset);
    if (name != "paper") {
      throw Error(
          fmt::format("unknown preset \"{}\" (paper, or None for rhocop's defaults)", name));
    }
    params.planner = preset_paper();
  }
  if (config.is_none()) {
    return;
  }
  if (py::isinstance<py::dict>(config)) {
    // A configuration file's keys as JSON, which the YAML reader takes.
    const std::string text = py::module_::import("json").attr("dumps")(config).cast<std::string>();
    apply_mission_config(text, "config", params);
    return;
  }
  if (py::isinstance<py::str>(config) ||
      py::isinstance(config, py::module_::import("os").attr("PathLike"))) {
    load_mission_config(
        py::str(py::module_::import("os").attr("fspath")(config)).cast<std::string>(), params);
    return;
  }
  throw Error("config must be a dict of configuration keys or the path of a configuration file");
}

}  // namespace rhocop::python
