#pragma once
/// @file
/// A whole coverage mission (Section III): the global planner plans a
/// horizon, the simulated robots execute it and sense along their
/// trajectories, their local views go back to the planner; repeat until
/// every reachable free cell is covered.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/global/global_planner.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/sensing/sensor_model.hpp"
#include "rhocop/team/robot_team.hpp"
#include "rhocop/team/timed_plan.hpp"
#include "rhocop/views/cell_knowledge.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// The planning schemes of Table I.
enum class MissionMode : std::uint8_t {
  rhocop,  ///< partial observability, clusters, receding horizon
  ideal,   ///< full observability, clusters, receding horizon
  solo,    ///< one robot, partial observability, receding horizon
  total,   ///< full observability, every robot in one problem, fixed horizon
};

[[nodiscard]] std::string_view mission_mode_name(MissionMode mode) noexcept;
[[nodiscard]] std::optional<MissionMode> parse_mission_mode(std::string_view name) noexcept;
/// "rhocop", "ideal", "solo", "total".
[[nodiscard]] std::vector<std::string_view> mission_mode_names();

/// How a team's robots take their plans (docs/teams.md).
enum class TeamSchedule : std::uint8_t {
  /// The paper's: every robot waits for the slowest, then the planner plans
  /// everyone; each step lasts as long as its slowest primitive.
  sync,
  /// On demand: a robot asks for a plan as its own runs out, and the
  /// planner plans the robots that asked around the others' committed
  /// plans, in ticks, while the rest keep moving.
  async,
};

[[nodiscard]] std::string_view team_schedule_name(TeamSchedule schedule) noexcept;
[[nodiscard]] std::optional<TeamSchedule> parse_team_schedule(std::string_view name) noexcept;
/// "sync", "async".
[[nodiscard]] std::vector<std::string_view> team_schedule_names();

/// What the mission reports after each horizon.
struct MissionProgress {
  int horizon = 0;             ///< horizons done
  std::int64_t covered = 0;    ///< cells covered so far
  std::int64_t reachable = 0;  ///< free cells reachable from the starts
  double elapsed_s = 0.0;      ///< wall time since the mission began
};

/// A robot that breaks down: from horizon `horizon` on it stays where it
/// is. Its report of the horizon before never arrives, which is how the
/// planner learns of it.
struct RobotFailure {
  int robot = 0;
  int horizon = 0;
  friend bool operator==(const RobotFailure&, const RobotFailure&) = default;
};

struct MissionParams {
  MissionMode mode = MissionMode::rhocop;
  MotionModelKind motion = MotionModelKind::turtlebot;
  GlobalPlannerParams planner;              ///< Table VII and rhocop's choices
  std::optional<RangeFinderParams> sensor;  ///< default: default_range_finder(motion)
  /// A sensor of the caller's, used instead of the range finder when set
  /// (partial observability only): the record gives its reach() as the
  /// sensor's range and 360 degrees as its field of view, the most it may
  /// see. run_mission throws Error naming it for a reach outside 1 to
  /// limits::kMaxSensorRange or an observation off the map or out of reach.
  std::shared_ptr<const SensorModel> sensor_model;
  ObservationThresholds eta;  ///< eta_min, eta_max of Eq. 5
  int max_horizons = 100000;  ///< stop, incomplete, after this many
  /// Stop, incomplete, after this many horizons without progress: none
  /// covered a new cell, and the working robots' summed distance to the
  /// nearest uncovered free cell never fell below its lowest since.
  int stall_horizons = 200;
  std::uint64_t seed = 0;  ///< for dropping; placement has its own
  int threads = 0;         ///< cluster solves in parallel; 0: every core
  /// Called after every horizon (on the calling thread), for progress.
  std::function<void(const MissionProgress&)> on_horizon;
  /// Robots that break down, at most one entry a robot: at the start of
  /// the failure's horizon, or on the asynchronous schedule once the plan
  /// the robot follows then has run out (docs/teams.md).
  std::vector<RobotFailure> failures;
  /// Interrupts the mission: the horizon being planned is dropped and the
  /// record of the horizons so far is returned, incomplete.
  std::stop_token stop;
  /// A team of robot types (docs/teams.md) instead of identical robots:
  /// each robot senses with its type's range finder, and the mission runs
  /// on the synchronous schedule in ticks, each step as long as its slowest
  /// primitive, and moves by its type's motion model (a team may mix
  /// turtlebots and grid robots); the record is a `rhocop-run/2`. The
  /// starts given to run_mission must be the team's, and `motion` the
  /// team's model when its robots share one (it is not read for a team that
  /// mixes them). A type with costs of its own plans its robots with them,
  /// the others with `planner.costs`.
  std::optional<RobotTeam> team;
  /// With a team: ticks the planner takes to plan each horizon (the
  /// latency model). On the synchronous schedule every robot waits
  /// meanwhile; on the asynchronous one a robot asks that many ticks before
  /// its plan runs out, and only a robot whose plan ran out before the
  /// answer came waits.
  int plan_latency_ticks = 0;
  /// With a team: the synchronous schedule or the asynchronous one.
  TeamSchedule schedule = TeamSchedule::sync;
};

/// A cell's state as the planner learnt it.
struct KnownCell {
  Cell cell;
  bool obstacle = false;
  friend bool operator==(const KnownCell&, const KnownCell&) = default;
};

/// One horizon of the record.
struct HorizonRecord {
  int index = 0;
  int length = 0;
  std::vector<ClusterAssignment> clusters;
  std::vector<int> dropped;
  std::vector<int> failed;  ///< robots broken down, sorted; only grows
  double planning_time_s = 0.0;
  std::int64_t covered_cells = 0;     ///< distinct cells covered once the plan ran
  std::vector<KnownCell> discovered;  ///< cells that became known during the horizon
  int fallbacks = 0;  ///< cluster solves a limit stopped, their plans the best in hand
  /// The asynchronous schedule: horizons are the ticks from one plan's
  /// start to the next's, `clusters` the robots that asked for it,
  /// `continuing` the others, following plans of earlier horizons; the
  /// plans start at `plan_start_tick`, the planner having been asked
  /// plan_latency_ticks before.
  std::vector<int> continuing;
  std::int64_t plan_start_tick = 0;
};

/// Where a mission's robot-steps went (issue 11): every robot's every
/// step is one of wait, rotate or forward, whatever the robot's role.
struct MissionBehaviour {
  std::int64_t wait_steps = 0;     ///< the state stays the same
  std::int64_t rotate_steps = 0;   ///< the heading turns, the cell stays
  std::int64_t forward_steps = 0;  ///< the cell changes (a grid robot's move too)
  /// Forward steps onto a cell some robot had covered before that step.
  std::int64_t forward_onto_covered = 0;
  /// Horizons after which no more cells were covered than before them.
  int horizons_without_gain = 0;
  /// Robots dropped in some horizon (the planner plans only while work is
  /// left, so each was dropped with work left).
  int dropped_robots = 0;
  /// Robot-steps spent dropped: the dropped robots of a horizon times its length.
  std::int64_t dropped_robot_steps = 0;

  [[nodiscard]] std::int64_t robot_steps() const noexcept {
    return wait_steps + rotate_steps + forward_steps;
  }
  /// `part` of the robot-steps (0 when there are none).
  [[nodiscard]] double share(std::int64_t part) const noexcept;
  /// Forward steps onto covered cells over all forward steps (0 when none).
  [[nodiscard]] double forward_onto_covered_share() const noexcept;
};

struct MissionMetrics {
  int iterations = 0;
  double planning_time_s = 0.0;
  std::int64_t total_horizon_length = 0;
  double avg_path_length = 0.0;
  std::int64_t total_path_length = 0;
  std::int64_t covered_cells = 0;
  std::int64_t reachable_free_cells = 0;
  double coverage_ratio = 0.0;
  bool complete = false;
  MissionBehaviour behaviour;
  /// With a team: the mission's length in ticks (when its last step ends:
  /// on the asynchronous schedule, the tick the last cell is covered).
  std::int64_t makespan_ticks = 0;
  /// With a team: robot-ticks in which a robot ran no move or rotation
  /// (waiting for the planner, for slower robots, or by plan), over all.
  double robot_idle_share = 0.0;
  /// With a team: ticks the planner spent planning, over the makespan.
  double planner_busy_share = 0.0;
};

/// Everything a `rhocop-run/1` record holds.
struct MissionRecord {
  MissionMode mode = MissionMode::rhocop;
  MotionModelKind motion = MotionModelKind::turtlebot;
  std::uint64_t seed = 0;
  int map_width = 0;
  int map_height = 0;
  std::string map_source;
  std::optional<double> map_cell_size_m;  ///< the --cell-size a ROS map was coarsened to
  CoarseningPolicy map_coarsening;        ///< how it was coarsened
  GlobalPlannerParams planner;
  RangeFinderParams sensor;
  std::vector<RobotState> starts;
  std::vector<RobotFailure> failures;  ///< as asked for
  std::vector<KnownCell> initial_known;
  std::vector<HorizonRecord> horizons;
  std::vector<Trajectory> trajectories;  ///< per robot, total horizon length + 1 states
  MissionMetrics metrics;
  std::string stop_reason;   ///< why the mission ended
  bool interrupted = false;  ///< MissionParams::stop ended it
  /// A team mission (`rhocop-run/2`): the team, the planner's latency, the
  /// schedule, and the mission in ticks, which finish() derives from the
  /// trajectories (on the asynchronous schedule a step is a tick).
  std::optional<RobotTeam> team;
  int plan_latency_ticks = 0;
  TeamSchedule schedule = TeamSchedule::sync;
  MissionClock clock;

  /// Robot `robot`'s motion model: its type's in a team mission, else `motion`.
  [[nodiscard]] MotionModelKind motion_of(std::size_t robot) const {
    return team ? team->type_of(robot).motion : motion;
  }
  /// True for a team that mixes motion models: `motion` is then the first
  /// robot's, and the record's motion_model is "mixed".
  [[nodiscard]] bool mixed_motion() const noexcept { return team && !team->one_motion_model(); }
  /// The record's motion_model: the model's name, or "mixed".
  [[nodiscard]] std::string_view motion_name() const noexcept {
    return mixed_motion() ? "mixed" : motion_model_name(motion);
  }
};

/// `count` robots on distinct cells of the largest free component of
/// `grid`, drawn from `seed`, all facing `heading`. Throws Error when there
/// are not enough cells.
[[nodiscard]] std::vector<RobotState> place_robots(const WorkspaceGrid& grid, int count,
                                                   std::uint64_t seed,
                                                   Heading heading = Heading::south);

/// Robots placed without a team (`--robots`, `--starts`) on a mission that
/// asks for the asynchronous schedule or a planner latency: makes `starts`
/// params.team, a team of one type (team_of_one_type() with params' motion
/// and sensor, which the type then holds, so params.sensor is reset), as
/// `rhocop run` and the Python run_mission do. Leaves params as it is when
/// it has a team or asks for neither; run_mission refuses a schedule or a
/// latency without a team.
void team_up_for_schedule(MissionParams& params, std::span<const RobotState> starts);

/// The behaviour statistics a record's trajectories and horizons imply.
[[nodiscard]] MissionBehaviour measure_behaviour(const MissionRecord& record);

/// Runs a mission on the true workspace `truth` (named `source` in the
/// record) from `starts`. Throws Error for bad starts (outside, on a cell
/// that is not free, shared), failures of robots that do not exist, or
/// impossible parameters. It never loops forever: it stops when coverage
/// is complete, after `stall_horizons` without progress, at
/// `max_horizons`, or when `stop` is requested. Once robots have failed,
/// complete coverage means every free cell the working robots can still
/// reach (the run format's rule) and every cell covered so far.
[[nodiscard]] MissionRecord run_mission(const WorkspaceGrid& truth, std::string source,
                                        std::vector<RobotState> starts,
                                        const MissionParams& params);

/// run_mission() on a workspace load_workspace() read: the record names its
/// source and, for a coarsened ROS map, the cell size and coarsening policy,
/// so that `rhocop validate` rebuilds the same map from the record alone.
[[nodiscard]] MissionRecord run_mission(const LoadedWorkspace& workspace,
                                        std::vector<RobotState> starts,
                                        const MissionParams& params);

}  // namespace rhocop
