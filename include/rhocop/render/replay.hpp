#pragma once
/// @file
/// A `rhocop-run/1` record read back for drawing: at the start of every
/// horizon (and once at the end), what the planner knew and had covered,
/// where each robot was and in which role, and the clusters' boxes.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/planning/cluster_problem.hpp"

namespace rhocop {

/// What a robot was doing in a horizon.
enum class ReplayRole : std::uint8_t { active, dormant, dropped, failed };

/// A cell as the planner saw it at a frame.
enum class ReplayCell : std::uint8_t {
  unexplored = 0,  ///< not yet known
  visible = 1,     ///< known free, not covered
  obstacle = 2,    ///< known not free
  covered = 3,     ///< some robot has been on it
};

struct ReplayRobot {
  RobotState state;
  ReplayRole role = ReplayRole::active;
  /// Its robot type, an index into MissionReplay::type_names (0 for every
  /// robot of a rhocop-run/1 record).
  int type = 0;
};

/// The mission at the start of horizon `horizon` (the last frame: at its end).
struct ReplayFrame {
  int horizon = 0;
  int step = 0;    ///< time steps executed before this frame
  int length = 0;  ///< L of the horizon that starts here; 0 for the last frame
  std::vector<ReplayRobot> robots;
  std::vector<GridRect> boxes;
  std::int64_t covered = 0;       ///< distinct cells covered so far
  double planning_time_s = 0.0;   ///< of the horizon that starts here
  GridArray<std::uint8_t> cells;  ///< (y, x): a ReplayCell

  [[nodiscard]] int active_robots() const;
  [[nodiscard]] int operational_robots() const;  ///< neither dropped nor failed
};

struct MissionReplay {
  int width = 0;
  int height = 0;
  std::vector<MotionModelKind> motions;  ///< each robot's motion model
  std::int64_t reachable_free_cells = 0;
  std::vector<ReplayFrame> frames;            ///< horizons + 1
  std::vector<std::int64_t> covered_at_step;  ///< distinct covered cells after each step
  std::vector<Trajectory> trajectories;       ///< as recorded
  /// A team mission's (rhocop-run/2) robot types, in the record's order;
  /// empty for a rhocop-run/1 record.
  std::vector<std::string> type_names;
  /// A team mission's tick at which each step ends; empty for /1.
  std::vector<std::int64_t> step_end_ticks;

  /// The tick at which `step` steps have run (the step itself for /1).
  [[nodiscard]] std::int64_t tick_of_step(int step) const;
};

/// Reads a record. Throws ParseError when the text is not a record that
/// `validate_run_record` could check; a record should be validated first,
/// since only its structure is checked here.
[[nodiscard]] MissionReplay parse_replay(std::string_view record_json);

}  // namespace rhocop
