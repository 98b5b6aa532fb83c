#pragma once
/// @file
/// One cluster's coverage problem over one horizon (Section IV-B), the
/// input of every CoveragePlanner. `rhocop-cluster-problem/1` is its file
/// form (docs/cluster-planner.md).

#include <optional>
#include <string>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/motion/motion_model.hpp"

namespace rhocop {

/// Each robot's L + 1 states, state 0 being its start.
using Trajectory = std::vector<RobotState>;

/// The problem a global planner hands to a CoveragePlanner for a cluster
/// C_k and a horizon of length L.
struct ClusterProblem {
  /// Every robot's motion model, unless `robot_models` names another.
  MotionModelKind motion_model = MotionModelKind::turtlebot;
  /// A cluster that mixes motion models (a heterogeneous team,
  /// docs/teams.md): one model per robot in the order of `starts`, or
  /// empty when every robot has `motion_model`.
  std::vector<MotionModelKind> robot_models;
  /// A cluster planned in ticks (docs/teams.md): how many ticks each robot's
  /// moves and rotations take, one entry per robot in the order of
  /// `starts`, or empty when every primitive takes one. The horizon is then
  /// L ticks, and a trajectory gives a robot's state at every tick: a
  /// primitive of d ticks shows as its pre-state held for d ticks and then
  /// its post-state, the robot holding every cell the primitive sweeps for
  /// all of its ticks. Waiting is tick by tick (`wait` is not read).
  std::vector<PrimitiveDurations> robot_durations;
  /// A team whose robot types have costs of their own: one cost(gamma) per
  /// robot in the order of `starts`, or empty when every robot has `costs`.
  std::vector<PrimitiveCosts> robot_costs;
  int horizon = 1;    ///< L >= 1
  int map_width = 1;  ///< the workspace the cells refer to
  int map_height = 1;
  GridRect box;  ///< the cluster's bounding box (IV-A3), inclusive
  /// The utility U_w of each cell of the box, indexed (y - box.y0, x - box.x0).
  GridArray<double> utility;
  /// 1 where a robot may occupy or sweep the cell; 0 for an obstacle, an
  /// unexplored cell, a dormant or dropped robot (the spec's null).
  GridArray<std::uint8_t> allowed;
  std::vector<RobotState> starts;  ///< Eq. 11: where each robot begins
  PrimitiveCosts costs;            ///< cost(gamma) per action, unless robot_costs says
  /// Terminal values, rhocop's addition (docs/cluster-planner.md): what
  /// each robot's state at step L is worth, so that a short horizon can
  /// prefer plans that end nearer the work beyond it. Empty for none, or one
  /// array per robot of box.height() rows and box.width() x H columns,
  /// state (x, y, h) at (y - box.y0, (x - box.x0) H + h), H being 4
  /// headings (N E S W) for a turtlebot and 1 for a grid robot.
  std::vector<GridArray<double>> terminal;
  /// Reservations (the asynchronous schedule, docs/teams.md): reserved[t -
  /// 1] lists the cells that robots outside the problem hold during step t
  /// (ticks t - 1 to t), one entry per step 1..L, or empty for none. No
  /// robot of the problem may occupy or sweep a reserved cell in its step:
  /// the others' committed plans are moving obstacles in time. A start is
  /// never reserved, so that waiting stays feasible.
  std::vector<std::vector<Cell>> reserved;

  /// A problem over `box` with every cell allowed and worth nothing.
  static ClusterProblem empty_over(MotionModelKind model, int horizon, int map_width,
                                   int map_height, GridRect box);

  [[nodiscard]] bool in_box(Cell c) const noexcept { return box.contains(c); }
  /// True when `c` is in the box and a robot may be there.
  [[nodiscard]] bool is_allowed(Cell c) const noexcept {
    return in_box(c) && allowed(c.y - box.y0, c.x - box.x0) != 0;
  }
  /// U_w of an allowed cell, std::nullopt for any other.
  [[nodiscard]] std::optional<double> utility_of(Cell c) const noexcept {
    if (!is_allowed(c)) {
      return std::nullopt;
    }
    return utility(c.y - box.y0, c.x - box.x0);
  }
  void set_utility(Cell c, double u);  ///< makes `c` allowed, worth `u`
  void forbid(Cell c);                 ///< makes `c` a cell no robot may use

  /// Robot `robot`'s motion model.
  [[nodiscard]] MotionModelKind model_kind(std::size_t robot) const noexcept {
    return robot < robot_models.size() ? robot_models[robot] : motion_model;
  }
  /// The headings a state of robot `robot`'s model distinguishes: 4 or 1.
  [[nodiscard]] int state_headings(std::size_t robot) const noexcept {
    return model_kind(robot) == MotionModelKind::turtlebot ? 4 : 1;
  }
  /// Gives every robot a terminal table of zeros (when there is none yet).
  void enable_terminal_values();
  /// Robot `robot`'s terminal value of `s`, 0 without terminal values; `s`
  /// must be in the box.
  [[nodiscard]] double terminal_value(std::size_t robot, const RobotState& s) const noexcept;
  /// Sets robot `robot`'s terminal value of `s` (enabling terminal values).
  void set_terminal_value(std::size_t robot, const RobotState& s, double v);

  /// Robot `robot`'s primitive durations: all 1 unless robot_durations says.
  [[nodiscard]] PrimitiveDurations durations_of(std::size_t robot) const noexcept {
    return robot < robot_durations.size() ? robot_durations[robot] : PrimitiveDurations{};
  }
  /// Robot `robot`'s cost(gamma).
  [[nodiscard]] const PrimitiveCosts& costs_of(std::size_t robot) const noexcept {
    return robot < robot_costs.size() ? robot_costs[robot] : costs;
  }
  /// Robot `robot`'s motion model with its costs.
  [[nodiscard]] MotionModel model(std::size_t robot) const {
    return MotionModel(model_kind(robot), costs_of(robot));
  }
};

/// Throws Error naming the first thing wrong with `p`: horizon < 1 or above
/// limits::kMaxHorizon, a box outside the map or of the wrong size, more
/// (state, step) pairs than limits::kMaxPlanningStates, robot_models,
/// robot_durations or robot_costs neither empty nor one per robot, a
/// negative or non-finite cost, a move or rotation
/// duration outside 1..kMaxPrimitiveTicks, a
/// non-finite utility, no robots or more than limits::kMaxClusterRobots, a
/// start outside the box or on a forbidden cell, two robots on one cell,
/// terminal tables of the wrong number or shape or with a non-finite value,
/// reservations neither empty nor one entry per step, outside the map or
/// on a robot's start.
void check_cluster_problem(const ClusterProblem& p);

/// The plan in which every robot waits for the whole horizon: always
/// feasible, so the safe answer when a planner has nothing better.
[[nodiscard]] std::vector<Trajectory> all_wait_plan(const ClusterProblem& p);

/// The spec's value of a plan: the utilities of the distinct cells some
/// robot occupies at a step 1..L, other than start cells, counted once,
/// less the cost of every primitive, plus each robot's terminal value of
/// its state at step L. The plan must be valid.
[[nodiscard]] double plan_objective(const ClusterProblem& p, const std::vector<Trajectory>& plan);

/// Everything wrong with `plan` for `p`, one line each; empty when the plan
/// is feasible: L + 1 states per robot, state 0 the start, every state in
/// the box on an allowed cell, every change of state a primitive of the
/// robot's model that held its pre-state for the primitive's ticks, and at
/// every step no cell occupied or swept by two robots (Eq. 11-13), a robot
/// sweeping its primitive's cells for all of the primitive's ticks, and no
/// reserved cell occupied or swept in its step.
[[nodiscard]] std::vector<std::string> check_cluster_plan(const ClusterProblem& p,
                                                          const std::vector<Trajectory>& plan);

}  // namespace rhocop
