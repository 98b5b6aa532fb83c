#pragma once
// What each fuzz target does with one input, in one place: the fuzzers
// (fuzz/fuzzer.cpp, built once per target) and the regression test that
// replays the inputs they once crashed on (tests/test_fuzz_regressions.cpp)
// both call these, so a saved input replays exactly what the fuzzer ran. Each throws rhocop::Error
// (or a subclass) for a documented rejection of bad input, and Bug for what
// the fuzzer reports as a crash; a sanitizer report is a crash too.

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/mission/mission_config.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/motion/starts.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"
#include "rhocop/render/replay.hpp"
#include "rhocop/team/robot_team.hpp"
#include "rhocop/workspace/default_workspace.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop::fuzz {

/// A finding: the library did something it promises never to do.
struct Bug : std::logic_error {
  using std::logic_error::logic_error;
};

/// A MovingAI map is parsed, written back and parsed again.
inline void exercise_movingai_map(std::string_view text) {
  const WorkspaceGrid grid = parse_movingai_map(text, "fuzz.map");
  const WorkspaceGrid again = parse_movingai_map(format_movingai_map(grid), "round trip");
  if (!(again.raw() == grid.raw()).all()) {
    throw Bug("a MovingAI map changed in a round trip");
  }
}

inline void exercise_ros_yaml(std::string_view text) {
  (void)parse_ros_map_yaml(text, "fuzz.yaml", "maps");
}

/// A map_server image, PGM or PNG by its first bytes; in scale mode, so
/// that a PNG's alpha is read too.
inline void exercise_map_image(std::string_view bytes) {
  (void)parse_occupancy_image(bytes, "fuzz.image",
                              OccupancyThresholds{.transparent_unknown = true});
}

/// Starts are parsed and checked against the default workspace.
inline void exercise_starts(std::string_view text) {
  static const WorkspaceGrid grid = default_workspace();
  const auto starts = parse_starts(text, "fuzz.starts");
  check_starts(starts, grid, "fuzz.starts");
}

/// A problem that parses is solved under a small budget and the plan
/// checked: a plan the planner itself refused (status error) is a planner
/// bug, as is an unsafe one.
inline void exercise_cluster_problem(std::string_view text) {
  const ClusterProblem problem = parse_cluster_problem(text, "fuzz.json");
  const std::int64_t cells =
      std::int64_t{problem.box.x1 - problem.box.x0 + 1} * (problem.box.y1 - problem.box.y0 + 1);
  if (cells * (problem.horizon + 1) * static_cast<std::int64_t>(problem.starts.size()) > 20000) {
    return;  // parsing is what is fuzzed; big problems only cost time
  }
  SolveLimits limits;
  limits.resource_limit = 2000;
  const PlanResult result = BranchAndBoundPlanner().solve(problem, limits);
  if (result.status == PlanStatus::error || !check_cluster_plan(problem, result.plan).empty()) {
    throw Bug("branch and bound returned a plan that breaks its problem's rules");
  }
}

/// A record is validated against an 8 x 8 empty map; one that passes is
/// also read for a replay, which must then succeed.
inline void exercise_run_record(std::string_view text) {
  static const WorkspaceGrid truth = make_empty_workspace(8, 8);
  if (validate_run_record(text, truth).empty()) {
    (void)parse_replay(text);
  }
}

/// Any text is read for a replay, unvalidated: only ParseError may come
/// out, never an out-of-range write.
inline void exercise_replay(std::string_view text) {
  const MissionReplay replay = parse_replay(text);
  for (const ReplayFrame& frame : replay.frames) {
    if (frame.active_robots() > frame.operational_robots()) {
      throw Bug("a replay frame has more active robots than operational ones");
    }
  }
}

/// A configuration is applied and the resulting parameters checked.
inline void exercise_mission_config(std::string_view text) {
  MissionParams params;
  apply_mission_config(text, "fuzz.yaml", params);
  params.planner.check();
}

/// A team file is read, and a team that passes its checks is checked on
/// a map and its durations read: only ParseError and Error may come out.
inline void exercise_team_file(std::string_view text) {
  static const WorkspaceGrid map = make_empty_workspace(16, 16);
  const RobotTeam team = parse_team(text, "fuzz-team.yaml");
  for (std::size_t i = 0; i < team.robots.size(); ++i) {
    if (team.type_of(i).ticks({}) < 1) {
      throw Bug("a team's type has a wait of fewer than one tick");
    }
  }
  check_team_on(team, map);
}

/// The bytes of an input, read one at a time; 0 once they run out.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  std::uint8_t next() { return at_ < bytes_.size() ? static_cast<std::uint8_t>(bytes_[at_++]) : 0; }
  /// A signed byte: states a little outside the map are part of the test.
  int next_signed() { return static_cast<std::int8_t>(next()); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

/// GlobalPlanner::plan from whatever view, states and failures the bytes
/// describe (a width and a height of 1-12, each cell's facts, up to 6
/// robots with raw positions and headings, failed ids, the guidance and
/// motion): bad inputs must be refused with an Error, and a plan that
/// comes back must be whole, start where the robots stand, keep every
/// robot inside the view and off cells it does not know as free, and
/// never put two robots on one cell.
inline void exercise_plan_inputs(std::string_view bytes) {
  ByteReader in(bytes);
  const int width = 1 + in.next() % 12;
  const int height = 1 + in.next() % 12;
  GlobalView view(width, height);
  LocalView local(width, height);
  std::vector<Cell> revised;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t f = in.next();
      if ((f & 1U) != 0U) {
        local.mark_covered({x, y});
      }
      if ((f & 2U) != 0U) {
        local.record({{x, y}, 0.0});
      }
      if ((f & 4U) != 0U) {
        local.record({{x, y}, 1.0});
      }
      if ((f & 8U) != 0U) {
        revised.push_back({x, y});
      }
    }
  }
  view.merge(local);
  for (const Cell& c : revised) {
    view.revise(c, Knowledge::obstacle);
  }
  std::vector<RobotState> states(1 + in.next() % 6);
  for (RobotState& s : states) {
    s.cell = {in.next_signed(), in.next_signed()};
    s.heading = static_cast<Heading>(in.next() % 6);  // 4 and 5 are not headings
  }
  std::vector<int> failed(in.next() % 3);
  for (int& r : failed) {
    r = in.next_signed();
  }
  const std::int64_t newly_covered = in.next_signed();
  GlobalPlannerParams params;
  const std::uint8_t choice = in.next();
  params.guidance = std::array{"shares", "frontier", "paper"}[choice % 3];
  params.solve_budget = 20000;
  const MotionModelKind motion =
      (choice & 8U) != 0U ? MotionModelKind::grid : MotionModelKind::turtlebot;
  GlobalPlanner planner(params, motion, 1, 1);
  const HorizonPlan plan = planner.plan(view, states, newly_covered, failed);
  if (plan.trajectories.size() != states.size()) {
    throw Bug("a plan for another number of robots");
  }
  for (std::size_t r = 0; r < states.size(); ++r) {
    const Trajectory& tr = plan.trajectories[r];
    if (tr.size() != static_cast<std::size_t>(plan.length) + 1 || tr.front() != states[r]) {
      throw Bug("a trajectory of the wrong length or not from the robot's state");
    }
    for (std::size_t t = 1; t < tr.size(); ++t) {
      if (tr[t].cell != tr[0].cell && !view.known_free(tr[t].cell)) {
        throw Bug("a robot planned onto a cell the view does not know as free");
      }
    }
  }
  for (std::size_t t = 0; t <= static_cast<std::size_t>(plan.length); ++t) {
    for (std::size_t a = 0; a < states.size(); ++a) {
      for (std::size_t b = a + 1; b < states.size(); ++b) {
        const Trajectory& ta = plan.trajectories[a];
        const Trajectory& tb = plan.trajectories[b];
        if (ta[t].cell == tb[t].cell) {
          throw Bug("two robots planned onto one cell");
        }
        if (t > 0 && ta[t].cell == tb[t - 1].cell && tb[t].cell == ta[t - 1].cell &&
            ta[t].cell != ta[t - 1].cell) {
          throw Bug("two robots planned to swap cells");
        }
      }
    }
  }
}

using Exercise = void (*)(std::string_view);

/// Every target by its name (the TARGET_fuzzer binary, fuzz/corpus/TARGET;
/// the replay target starts from the run_record seeds, a link).
inline const std::map<std::string, Exercise>& exercises() {
  static const std::map<std::string, Exercise> table{
      {"movingai_map", exercise_movingai_map},
      {"ros_yaml", exercise_ros_yaml},
      {"map_image", exercise_map_image},
      {"starts", exercise_starts},
      {"cluster_problem", exercise_cluster_problem},
      {"run_record", exercise_run_record},
      {"replay", exercise_replay},
      {"mission_config", exercise_mission_config},
      {"plan_inputs", exercise_plan_inputs},
      {"team_file", exercise_team_file},
  };
  return table;
}

}  // namespace rhocop::fuzz
