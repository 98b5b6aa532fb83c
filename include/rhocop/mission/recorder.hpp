#pragma once
/// @file
/// The record of a mission driven by any loop: what `run_mission` writes,
/// built by the same recorder from what an external loop plans, executes
/// and senses (docs/integration.md), so that its record is a `rhocop-run/1`
/// record `rhocop validate` and the referee check.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rhocop/global/global_planner.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// Records a mission horizon by horizon. Use it in this order:
/// merge() (or note_known()) what the robots know at their starts, then for
/// each horizon begin_horizon() with the plan, merge() each robot's
/// report, end_horizon() with what the robots did; finally finish().
/// Not thread-safe: one loop drives it.
class MissionRecorder {
 public:
  /// `header` says what the mission is: mode, motion, seed, map_source
  /// (and for a coarsened ROS map map_cell_size_m and map_coarsening),
  /// planner, sensor, starts and the failures asked for. The recorder sets
  /// the map's size and everything the horizons add; the rest of `header`
  /// is ignored. `truth` is the workspace the record names, which the
  /// coverage ratio counts against (the run format's reachable cells).
  /// Throws Error for starts that are not on distinct free cells of
  /// `truth`, or for a map size beyond the limits.
  MissionRecorder(const WorkspaceGrid& truth, MissionRecord header);

  /// Merges `local` into `view` (Eq. 7), noting the cells it makes known:
  /// before the first horizon as the initial knowledge, afterwards as what
  /// the latest horizon discovered. Throws Error for views of another map.
  void merge(GlobalView& view, const LocalView& local);
  /// Notes every cell `view` knows as initial knowledge (full
  /// observability). Throws Error after the first horizon has begun.
  void note_known(const GlobalView& view);

  /// Opens the next horizon for `plan`, planned in `planning_time_s`
  /// seconds. On the asynchronous schedule (a header whose schedule is
  /// async) `plan_start_tick` is the tick its plans start, and the robots
  /// in none of its clusters continue earlier plans. Throws Error while a
  /// horizon is open, when the plan is not for this team, or for a start
  /// tick given or missing against the schedule.
  void begin_horizon(const HorizonPlan& plan, double planning_time_s,
                     std::optional<std::int64_t> plan_start_tick = std::nullopt);
  /// Closes the open horizon with what each robot did: per robot, the
  /// plan's length + 1 states from where the robot stood (the plan's own
  /// trajectories when the robots kept to it); on the asynchronous
  /// schedule, its state at every tick until the next plans start (or the
  /// mission ends), which is the horizon's length. Throws Error when no
  /// horizon is open, or for a robot count, a length or a first state that
  /// does not fit.
  void end_horizon(std::span<const Trajectory> executed);

  /// Distinct cells the robots have covered, starts included.
  [[nodiscard]] std::int64_t covered_cells() const noexcept { return covered_count_; }
  /// The free cells complete coverage asks for (the run format's rule:
  /// those the working robots can still reach, once robots have failed).
  [[nodiscard]] std::int64_t reachable_free_cells() const noexcept { return reachable_; }
  /// Every such cell covered.
  [[nodiscard]] bool complete() const noexcept { return covered_count_ >= reachable_; }
  /// Cells the last closed horizon covered first (at the start, the start
  /// cells): GlobalPlanner::plan's newly_covered.
  [[nodiscard]] std::int64_t newly_covered() const noexcept { return newly_covered_; }
  /// Cells that became known while the last closed horizon ran (its
  /// `discovered`); 0 while a horizon is open or before the first.
  [[nodiscard]] std::size_t newly_learnt() const noexcept {
    return open_ || record_.horizons.empty() ? 0 : record_.horizons.back().discovered.size();
  }
  /// Where each robot stands now.
  [[nodiscard]] const std::vector<RobotState>& states() const noexcept { return states_; }
  /// Whether each cell is covered, indexed (y, x).
  [[nodiscard]] const GridArray<std::uint8_t>& covered() const noexcept { return covered_; }
  /// The mission's measure of progress toward the work (its stall rule):
  /// the steps, summed over the working robots, from each to the nearest
  /// free cell of the truth not yet covered, through free cells; a robot
  /// with none in reach adds nothing.
  [[nodiscard]] std::int64_t distance_to_work() const;
  /// The record so far: the header given, the horizons begun.
  [[nodiscard]] const MissionRecord& header() const noexcept { return record_; }
  /// Horizons begun.
  [[nodiscard]] int horizons() const noexcept { return static_cast<int>(record_.horizons.size()); }

  /// The record, its metrics computed, ended for `stop_reason`
  /// (`interrupted`: stopped from outside, never complete). An open
  /// horizon is dropped: its plan never ran. A header with a team gets the
  /// mission in ticks (MissionRecord::clock) and the team metrics. The
  /// recorder is spent.
  [[nodiscard]] MissionRecord finish(std::string stop_reason, bool interrupted = false) &&;

 private:
  /// The synchronous schedule of the trajectories, the planner's latency
  /// before every horizon, and the team metrics.
  void run_clock();
  /// makespan_ticks, robot_idle_share and planner_busy_share from the clock.
  void finish_team_metrics();

  const WorkspaceGrid& truth_;
  MissionRecord record_;
  std::vector<Cell> start_cells_;
  std::vector<RobotState> states_;
  GridArray<std::uint8_t> covered_;
  std::int64_t covered_count_ = 0;
  std::int64_t newly_covered_ = 0;
  std::int64_t reachable_ = 0;
  std::vector<int> failed_;  ///< the last plan's failed robots
  bool open_ = false;
};

}  // namespace rhocop
