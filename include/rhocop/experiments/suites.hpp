#pragma once
/// @file
/// The benchmark suites of `rhocop bench`: which missions each runs, and
/// the published numbers each row is measured against (docs/benchmarks.md).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/mission/mission.hpp"
#include "rhocop/team/robot_team.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

enum class SuiteKind : std::uint8_t {
  paper,  ///< every configuration of the paper's Table VIII
  maps,   ///< MovingAI maps a user tries first, and the peer planner's rows
  scale,  ///< large workspaces and teams: how planning time grows
  peer,   ///< the online peer planner's own starts, beside its numbers
  teams,  ///< mixed teams of fast and slow robots on either schedule
};

[[nodiscard]] std::string_view suite_name(SuiteKind kind) noexcept;
[[nodiscard]] std::optional<SuiteKind> parse_suite_name(std::string_view name) noexcept;
/// "paper", "maps", "scale", "peer", "teams".
[[nodiscard]] std::vector<std::string_view> suite_names();

/// A mean and a standard deviation as a table prints them.
struct PublishedStat {
  double mean = 0.0;
  double std = 0.0;
};

/// One row of the paper's Table VIII (i7-4770, 8 threads).
struct PaperRow {
  PublishedStat iterations;
  PublishedStat planning_time_s;
  PublishedStat total_horizon_length;
  PublishedStat path_length;  ///< average over robots
};

/// The online peer planner on its own starts (issue 11): its total horizon
/// length, planning time, and shares of robot-steps (wait, rotate, forward)
/// and of forward moves (onto covered cells).
struct PeerRow {
  double total_horizon_length = 0.0;
  double planning_time_s = 0.0;
  double wait_share = 0.0;
  double rotate_share = 0.0;
  double forward_share = 0.0;
  double forward_onto_covered_share = 0.0;
};

/// One configuration of a suite, run once per seed.
struct SuiteRow {
  std::string id;   ///< unique in its suite, usable in a file name
  std::string map;  ///< a MovingAI map name, e.g. "room-32-32-4" (see find_suite_map)
  MissionMode mode = MissionMode::rhocop;
  int robots = 1;
  std::optional<PaperRow> paper;  ///< Table VIII's numbers for this row
  std::optional<PeerRow> peer;    ///< the peer planner's numbers on `starts`
  /// Where the robots start, whatever the seed; empty: place_robots(seed).
  std::vector<RobotState> starts;
  /// A team of these types (robot i of type i mod their number), run in
  /// ticks (MissionParams::team); empty: identical robots.
  std::vector<RobotType> types;
  /// With `types`: how the team takes its plans.
  TeamSchedule schedule = TeamSchedule::sync;
};

/// The rows of a suite; `quick` keeps its smallest rows only.
[[nodiscard]] std::vector<SuiteRow> suite_rows(SuiteKind kind, bool quick);

/// The workspace a suite row names. "empty-W-H" is made in memory when no
/// file of that name is found; any other name is read from
/// `<dir>/<name>.map` or `<dir>/movingai/<name>.map`, trying `dirs` in
/// order. Throws Error listing the folders searched when none has it.
struct SuiteMap {
  WorkspaceGrid grid;
  std::optional<std::filesystem::path> file;  ///< empty for a generated map
};
[[nodiscard]] SuiteMap find_suite_map(std::string_view name,
                                      std::span<const std::filesystem::path> dirs);

}  // namespace rhocop
