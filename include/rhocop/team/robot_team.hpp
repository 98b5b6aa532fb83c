#pragma once
/// @file
/// Mixed teams (the paper's future work, Section VI: "our system currently
/// deals with a homogeneous set of robots"): robot types, each with its
/// motion model, how many ticks each of its primitives takes, its range
/// finder and its primitive costs, and a team of robots of those types. A
/// team file is YAML (docs/teams.md):
///
///     types:
///       fast: {motion: turtlebot, durations: {forward: 1, rotate: 1, wait: 1},
///              sensor: {range: 4, fov_deg: 90}}
///       rover: {motion: grid, durations: {move: 1, wait: 1}}
///     robots:
///       - {x: 3, y: 4, heading: S, type: fast}
///       - {x: 9, y: 4, type: rover}

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rhocop/motion/motion_model.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// A kind of robot.
struct RobotType {
  std::string name;
  MotionModelKind motion = MotionModelKind::turtlebot;
  PrimitiveDurations durations;
  /// Its range finder; unset, default_range_finder(motion).
  std::optional<RangeFinderParams> sensor;
  /// cost(gamma) of its primitives; unset, the mission's.
  std::optional<PrimitiveCosts> costs;

  /// The ticks primitive `p` takes.
  [[nodiscard]] int ticks(Primitive p) const noexcept;
  /// Its durations under the names a team file gives them: forward,
  /// rotate and wait for a turtlebot; move and wait for a grid robot.
  [[nodiscard]] std::vector<std::pair<std::string_view, int>> named_durations() const;
  /// The range finder it senses with.
  [[nodiscard]] RangeFinderParams range_finder() const noexcept {
    return sensor.value_or(default_range_finder(motion));
  }
};

/// One robot of a team: where it starts and its type, an index into
/// RobotTeam::types.
struct TeamRobot {
  RobotState start;
  int type = 0;
};

/// Robot types and the robots, robot i being the mission's robot i.
struct RobotTeam {
  std::vector<RobotType> types;
  std::vector<TeamRobot> robots;
  /// Keys of the file rhocop does not read, as "line L: key", in the order
  /// they appear: other tools may add keys, so they are not errors, but a
  /// misspelt key would otherwise go unnoticed.
  std::vector<std::string> ignored_keys;

  [[nodiscard]] const RobotType& type_of(std::size_t robot) const {
    return types.at(static_cast<std::size_t>(robots.at(robot).type));
  }
  [[nodiscard]] std::vector<RobotState> starts() const;
  /// True when every robot has one motion model.
  [[nodiscard]] bool one_motion_model() const noexcept;
  /// Each robot's motion model, its type's, by robot.
  [[nodiscard]] std::vector<MotionModelKind> motions() const;
};

/// `starts` as a team of one type, `robot`: `motion`, `sensor` (unset, the
/// model's range finder), one tick a primitive and the mission's costs.
/// What `rhocop run` and the Python run_mission make of robots placed
/// without a team file when a schedule or a planner latency is asked for.
[[nodiscard]] RobotTeam team_of_one_type(std::span<const RobotState> starts, MotionModelKind motion,
                                         std::optional<RangeFinderParams> sensor);

/// Throws Error naming the first thing wrong with `type`: an empty name, a
/// duration outside 1..kMaxPrimitiveTicks, a sensor range outside
/// 1..limits::kMaxSensorRange, a field of view outside (0, 360], or a
/// negative or non-finite cost.
void check_robot_type(const RobotType& type);

/// Throws Error naming the first thing wrong with `team`: no types, no
/// robots or more than limits::kMaxRobots, two types of one name, a type
/// check_robot_type() refuses, a robot of a type that does not exist.
void check_team(const RobotTeam& team);

/// check_team(), then every start on a free cell of `grid`, no two on one.
void check_team_on(const RobotTeam& team, const WorkspaceGrid& grid);

/// Reads a team file's text (`source` names it in errors). Every type must
/// have a `motion`; `durations`, `sensor` and `costs` are optional (their
/// missing keys take the defaults: 1 tick, the motion model's range
/// finder, the mission's costs); a robot needs `x`, `y` and a `type` of
/// the file's, and `heading` (N, E, S or W, default S) for a turtlebot; a
/// grid robot's durations are `move` and `wait`, a turtlebot's `forward`,
/// `rotate` and `wait`. Throws ParseError at the line of the first problem,
/// naming the key; the result passes check_team().
[[nodiscard]] RobotTeam parse_team(std::string_view text, const std::string& source);

/// parse_team() of a file (at most 1 MiB).
[[nodiscard]] RobotTeam load_team(const std::filesystem::path& path);

}  // namespace rhocop
