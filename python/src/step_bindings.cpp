/// The step API (docs/integration.md): a simulator of its own merges what
/// its robots saw into a global view and asks the global planner for the
/// next horizon, as an external C++ loop does.

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/team/robot_team.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"
#include "rhocop/views/occupancy_belief.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop::python {
namespace {

/// The numpy value of each Knowledge, as a workspace array has them.
std::int8_t knowledge_value(Knowledge k) {
  if (k == Knowledge::free) {
    return 0;
  }
  return k == Knowledge::obstacle ? std::int8_t{1} : std::int8_t{-1};
}

Knowledge knowledge_from_name(const std::string& name) {
  if (name == "free") {
    return Knowledge::free;
  }
  if (name == "obstacle") {
    return Knowledge::obstacle;
  }
  if (name == "unknown") {
    return Knowledge::unknown;
  }
  throw Error(fmt::format("unknown occupancy \"{}\" (free, obstacle or unknown)", name));
}

CoverageStatus status_from_name(const std::string& name) {
  if (name == "covered") {
    return CoverageStatus::covered;
  }
  if (name == "visible") {
    return CoverageStatus::visible;
  }
  if (name == "unexplored") {
    return CoverageStatus::unexplored;
  }
  throw Error(fmt::format("unknown coverage status \"{}\" (covered, visible or unexplored)", name));
}

Cell cell_in(int width, int height, int x, int y, std::string_view what) {
  if (x < 0 || y < 0 || x >= width || y >= height) {
    throw Error(fmt::format("{}: ({}, {}) is outside the {} x {} map", what, x, y, width, height));
  }
  return {x, y};
}

/// The local view of a robot that followed `trajectory` on the true
/// workspace and sensed in every state of it (Section III-A).
LocalView sense(const LoadedWorkspace& truth, py::handle trajectory, const std::string& motion,
                std::optional<int> range, std::optional<double> fov,
                const std::optional<std::string>& sight_obstacles) {
  const MotionModelKind kind = motion_from_name(motion);
  RangeFinderParams params = default_range_finder(kind);
  params.range = range.value_or(params.range);
  params.fov_deg = fov.value_or(params.fov_deg);
  if (sight_obstacles) {
    params.obstacles = sighting_from_name(*sight_obstacles);
  }
  check_sensor_fits_motion(kind, params);
  const RangeFinder sensor(params);
  const std::vector<RobotState> states = states_from_python(trajectory, "trajectory state");
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (!truth.grid.is_free(states[i].cell)) {
      throw Error(fmt::format("trajectory state {}: ({}, {}) is not a free cell of the workspace",
                              i, states[i].cell.x, states[i].cell.y));
    }
  }
  return sense_along(truth.grid, std::span<const RobotState>(states), sensor);
}

py::dict cluster_to_python(const ClusterAssignment& a) {
  py::dict d;
  d["robots"] = a.robots;
  d["box"] = py::make_tuple(a.box.x0, a.box.y0, a.box.x1, a.box.y1);
  d["active"] = a.active;
  d["dormant"] = a.dormant;
  d["status"] = std::string(plan_status_name(a.status));
  d["fell_back"] = a.fell_back;
  return d;
}

/// A GlobalPlanner with the parameters a mission's preset and config give,
/// for identical robots of `motion` or for the team of a team file.
std::unique_ptr<GlobalPlanner> make_global_planner(const std::optional<std::string>& motion,
                                                   std::uint64_t seed, int threads,
                                                   py::handle preset, py::handle config,
                                                   const std::optional<std::string>& team) {
  MissionParams params;
  apply_preset_and_config(preset, config, params);
  if (team) {
    if (motion) {
      throw Error("GlobalPlanner: give a motion model or a team, not both");
    }
    return std::make_unique<GlobalPlanner>(params.planner, load_team(*team), seed, threads);
  }
  return std::make_unique<GlobalPlanner>(
      params.planner, motion_from_name(motion.value_or("turtlebot")), seed, threads);
}

}  // namespace

void bind_step_api(py::module_& m) {
  py::class_<LocalView>(m, "LocalView",
                        "What one robot learnt during a horizon (Eq. 5-6): the cells it "
                        "covered and what its sensor reported.")
      .def(py::init<int, int>(), py::arg("width"), py::arg("height"))
      .def(
          "mark_covered",
          [](LocalView& v, int x, int y) {
            v.mark_covered(cell_in(v.map_width(), v.map_height(), x, y, "mark_covered"));
          },
          py::arg("x"), py::arg("y"), "The robot was at (x, y) at some state of the horizon.")
      .def(
          "record",
          [](LocalView& v, int x, int y, double p_obstacle) {
            if (!(p_obstacle >= 0.0 && p_obstacle <= 1.0)) {
              throw Error(fmt::format("record: p_obstacle {} is not a probability", p_obstacle));
            }
            v.record({cell_in(v.map_width(), v.map_height(), x, y, "record"), p_obstacle});
          },
          py::arg("x"), py::arg("y"), py::arg("p_obstacle"),
          "A sensor report of (x, y), classified by eta_min and eta_max (Eq. 5).")
      .def_property_readonly("width", &LocalView::map_width)
      .def_property_readonly("height", &LocalView::map_height);

  m.def("sense", &sense, py::arg("workspace"), py::arg("trajectory"),
        py::arg("motion") = "turtlebot", py::arg("sensor_range") = py::none(),
        py::arg("fov") = py::none(), py::arg("sight_obstacles") = py::none(),
        "The local view of a robot that followed `trajectory` on `workspace`, sensing with "
        "rhocop's range finder (the motion model's defaults unless given; `sight_obstacles` "
        "'centre' or 'face') in every state.");

  py::class_<OccupancyBelief>(
      m, "OccupancyBelief",
      "Pr(OBS) per cell fused over time in clamped log-odds (Eq. 5 with real probabilities), so "
      "that a cell seen occupied once can turn free again; GlobalView.revise applies it.")
      .def(py::init([](int width, int height, double eta_min, double eta_max, double p_clamp_min,
                       double p_clamp_max) {
             BeliefParams p;
             p.eta = {eta_min, eta_max};
             p.p_clamp_min = p_clamp_min;
             p.p_clamp_max = p_clamp_max;
             return OccupancyBelief(width, height, p);
           }),
           py::arg("width"), py::arg("height"), py::arg("eta_min") = 0.2, py::arg("eta_max") = 0.8,
           py::arg("p_clamp_min") = 0.12, py::arg("p_clamp_max") = 0.97)
      .def(
          "fuse",
          [](OccupancyBelief& b, int x, int y, double p_obstacle) {
            b.fuse({{x, y}, p_obstacle});
          },
          py::arg("x"), py::arg("y"), py::arg("p_obstacle"), "Fuses one reading of Pr(OBS).")
      .def(
          "fuse_scan",
          [](OccupancyBelief& b, const LoadedWorkspace& w, std::pair<double, double> origin,
             double yaw, double angle_min, double angle_increment, std::vector<double> ranges,
             double range_max, double range_min, double p_hit, double p_miss) {
            RangeScan scan{{origin.first, origin.second},
                           yaw,
                           angle_min,
                           angle_increment,
                           range_min,
                           range_max,
                           std::move(ranges)};
            if (!w.frame) {
              throw Error(w.source + ": this workspace has no world frame to place a scan in");
            }
            const auto observations = scan_to_observations(*w.frame, scan, {p_hit, p_miss});
            b.fuse(observations);
            return observations.size();
          },
          py::arg("workspace"), py::arg("origin"), py::arg("yaw"), py::arg("angle_min"),
          py::arg("angle_increment"), py::arg("ranges"), py::arg("range_max"),
          py::arg("range_min") = 0.0, py::arg("p_hit") = 0.85, py::arg("p_miss") = 0.3,
          "Fuses a planar range scan (sensor_msgs/LaserScan's fields, the sensor at `origin` "
          "facing `yaw` in the workspace's world frame); returns how many cells it reported.")
      .def(
          "clear",
          [](OccupancyBelief& b, int x, int y) {
            b.clear({x, y});
          },
          py::arg("x"), py::arg("y"), "Forgets what was read of (x, y): unknown again.")
      .def(
          "probability",
          [](const OccupancyBelief& b, int x, int y) {
            return b.probability({x, y});
          },
          py::arg("x"), py::arg("y"))
      .def(
          "knowledge",
          [](const OccupancyBelief& b) {
            return cells_to_numpy<std::int8_t>(
                b.width(), b.height(), [&b](Cell c) { return knowledge_value(b.knowledge(c)); });
          },
          "Eq. 5 on the fused probability, indexed [y, x]: 0 free, 1 obstacle, -1 unknown.");

  py::class_<GlobalView>(m, "GlobalView", "The planner's merged view W_G (Eq. 7).")
      .def(py::init<int, int>(), py::arg("width"), py::arg("height"),
           "Nothing known: every cell unexplored.")
      .def_static(
          "fully_observed",
          [](const LoadedWorkspace& w) { return GlobalView::fully_observed(w.grid); },
          py::arg("workspace"), "Every cell known, as in the ideal and total modes.")
      .def("merge", py::overload_cast<const LocalView&>(&GlobalView::merge), py::arg("local"))
      .def(
          "merge",
          [](GlobalView& g, const std::vector<LocalView>& locals) {
            g.merge(std::span<const LocalView>(locals));
          },
          py::arg("locals"))
      .def(
          "revise",
          [](GlobalView& g, OccupancyBelief& belief) { g.revise(belief, belief.take_changed()); },
          py::arg("belief"),
          "Replaces the occupancy of every cell the belief changed since the last revise: a "
          "covered cell can be an obstacle again (a person standing there) without becoming "
          "work.")
      .def(
          "revise_cell",
          [](GlobalView& g, int x, int y, const std::string& occupancy) {
            g.revise({x, y}, knowledge_from_name(occupancy));
          },
          py::arg("x"), py::arg("y"), py::arg("occupancy"),
          "Sets what is believed of one cell: 'free', 'obstacle' or 'unknown'.")
      .def_property_readonly("width", &GlobalView::width)
      .def_property_readonly("height", &GlobalView::height)
      .def(
          "count",
          [](const GlobalView& g, const std::string& s) { return g.count(status_from_name(s)); },
          py::arg("status"), "|C_G|, |V_G| or |U_G|: 'covered', 'visible' or 'unexplored'.")
      .def(
          "knowledge",
          [](const GlobalView& g) {
            return cells_to_numpy<std::int8_t>(
                g.width(), g.height(), [&g](Cell c) { return knowledge_value(g.knowledge(c)); });
          },
          "What is known of each cell, indexed [y, x]: 0 free, 1 obstacle, -1 unknown.")
      .def(
          "status",
          [](const GlobalView& g) {
            return cells_to_numpy<std::uint8_t>(g.width(), g.height(), [&g](Cell c) {
              return static_cast<std::uint8_t>(g.status(c));
            });
          },
          "Each cell's status, indexed [y, x]: 0 unexplored, 1 visible, 2 covered.");

  py::class_<HorizonPlan>(m, "HorizonPlan", "A horizon's plan for every robot.")
      .def_readonly("length", &HorizonPlan::length, "L: each trajectory has L + 1 states")
      .def_property_readonly(
          "trajectories",
          [](const HorizonPlan& p) { return trajectories_to_python(p.trajectories); })
      .def_property_readonly("clusters",
                             [](const HorizonPlan& p) {
                               py::list out;
                               for (const ClusterAssignment& a : p.clusters) {
                                 out.append(cluster_to_python(a));
                               }
                               return out;
                             })
      .def_readonly("dropped", &HorizonPlan::dropped)
      .def_readonly("failed", &HorizonPlan::failed)
      .def_readonly("fallbacks", &HorizonPlan::fallbacks)
      .def_readonly("reachable_work", &HorizonPlan::reachable_work)
      .def_property_readonly("work_left", &HorizonPlan::work_left,
                             "False once the robots can reach nothing left to do.");

  py::class_<GlobalPlanner>(m, "GlobalPlanner",
                            "The global planner, horizon by horizon (Section IV).")
      .def(py::init(&make_global_planner), py::arg("motion") = py::none(), py::arg("seed") = 1,
           py::arg("threads") = 0, py::arg("preset") = py::none(), py::arg("config") = py::none(),
           py::arg("team") = py::none(),
           "A planner for identical robots of `motion` (turtlebot unless given), or for the "
           "robots of the team file `team` (docs/teams.md: each moves by its type's model, at "
           "its type's costs).")
      .def(
          "plan",
          [](GlobalPlanner& planner, const GlobalView& view, py::handle states,
             std::int64_t newly_covered, const std::vector<int>& failed,
             std::optional<double> time_limit) {
            const std::vector<RobotState> s = states_from_python(states, "robot");
            const HorizonLimits limits =
                time_limit ? HorizonLimits::within(*time_limit) : HorizonLimits{};
            py::gil_scoped_release release;
            return planner.plan(view, s, newly_covered, failed, limits);
          },
          py::arg("view"), py::arg("states"), py::arg("newly_covered") = 0,
          py::arg("failed") = std::vector<int>{}, py::arg("time_limit") = py::none(),
          "Plans the next horizon from `view` for robots at `states` ((x, y, heading) each), "
          "given how many cells the last horizon covered (Eq. 14); `failed` robots have broken "
          "down; `time_limit` seconds cut the cluster solves short (the plan stays whole and "
          "safe). The GIL is released while it plans.")
      .def(
          "plan_requested",
          [](GlobalPlanner& planner, const GlobalView& view, py::handle states,
             const std::vector<int>& asking,
             const std::vector<std::vector<std::pair<int, int>>>& held,
             std::optional<double> time_limit, int min_steps) {
            const std::vector<RobotState> s = states_from_python(states, "robot");
            PlanRequest request{asking, {}, min_steps};
            for (const auto& tick : held) {
              std::vector<Cell>& cells = request.held.emplace_back();
              for (const auto& [x, y] : tick) {
                cells.push_back({x, y});
              }
            }
            const HorizonLimits limits =
                time_limit ? HorizonLimits::within(*time_limit) : HorizonLimits{};
            py::gil_scoped_release release;
            return planner.plan_requested(view, s, request, {}, limits);
          },
          py::arg("view"), py::arg("states"), py::arg("asking"),
          py::arg("held") = std::vector<std::vector<std::pair<int, int>>>{},
          py::arg("time_limit") = py::none(), py::arg("min_steps") = 0,
          "The asynchronous schedule's planning (docs/teams.md): plans only the robots in "
          "`asking` (sorted ids), in ticks, around `held` (per tick after the plans start, "
          "the [(x, y), ...] cells the other robots hold; past the last entry, the last), "
          "for at least `min_steps` steps (the ticks your planner takes to answer, so that "
          "the next plan, asked that long before these end, comes in time). "
          "`states` gives an asking robot's state where its plan starts, any other's where "
          "its committed plan ends; the other robots' trajectories come back empty.")
      .def("save_state", &GlobalPlanner::save_state,
           "What the planner carries from horizon to horizon, as JSON text.")
      .def("restore_state", &GlobalPlanner::restore_state, py::arg("state"),
           "Resumes from save_state()'s text, on a planner made with the same parameters.");
}

}  // namespace rhocop::python
