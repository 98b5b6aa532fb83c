#pragma once
// What each fuzz target does with one input, in one place: the fuzzers
// (fuzz/fuzzer.cpp, built once per target) and the regression test that
// replays the inputs they once crashed on (tests/test_fuzz_regressions.cpp)
// both call these, so a saved input replays exactly what the fuzzer ran. Each throws rhocop::Error
// (or a subclass) for a documented rejection of bad input, and Bug for what
// the fuzzer reports as a crash; a sanitizer report is a crash too.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rhocop/core/error.hpp"
#include "rhocop/mission/mission_config.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/motion/starts.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"
#include "rhocop/render/replay.hpp"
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

inline void exercise_pgm(std::string_view bytes) {
  (void)parse_pgm_occupancy(bytes, "fuzz.pgm", OccupancyThresholds{});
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

using Exercise = void (*)(std::string_view);

/// Every target by its name (the TARGET_fuzzer binary, fuzz/corpus/TARGET;
/// the replay target starts from the run_record seeds, a link).
inline const std::map<std::string, Exercise>& exercises() {
  static const std::map<std::string, Exercise> table{
      {"movingai_map", exercise_movingai_map},
      {"ros_yaml", exercise_ros_yaml},
      {"pgm", exercise_pgm},
      {"starts", exercise_starts},
      {"cluster_problem", exercise_cluster_problem},
      {"run_record", exercise_run_record},
      {"replay", exercise_replay},
      {"mission_config", exercise_mission_config},
  };
  return table;
}

}  // namespace rhocop::fuzz
