#pragma once
// The states a cluster's robots can take inside its box, indexed densely,
// with the moves between them: what both exact planners search over. A
// cluster that mixes motion models has one state space per model; cells are
// indexed alike in all of them.

#include <chrono>
#include <span>
#include <vector>

#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop::detail {

class StateSpace {
 public:
  /// One step from a state: a unit primitive, or one tick of a longer one.
  struct Move {
    Primitive primitive;
    int next = 0;        ///< the state after the tick
    double cost = 0.0;   ///< cost(primitive) on the tick it ends, else the wait cost
    bool moves = false;  ///< the cell changes
  };

  /// The states of a robot of motion model `kind` in `problem`'s box whose
  /// moves and rotations take `durations`: its cell and heading, and, for
  /// a primitive of d > 1 ticks, d - 1 states on the way, in which it is
  /// still in its pre-state and holds the primitive's other cell too.
  StateSpace(const ClusterProblem& problem, MotionModelKind kind, PrimitiveDurations durations = {},
             PrimitiveCosts costs = {});

  [[nodiscard]] int headings() const noexcept { return headings_; }
  [[nodiscard]] int cell_count() const noexcept { return width_ * height_; }
  /// States of a cell and heading: indices 0 .. resting_count() - 1.
  [[nodiscard]] int resting_count() const noexcept { return cell_count() * headings_; }
  [[nodiscard]] int state_count() const noexcept {
    return resting_count() + static_cast<int>(on_the_way_.size());
  }

  [[nodiscard]] int cell_index(Cell c) const noexcept {
    return (c.y - box_.y0) * width_ + (c.x - box_.x0);
  }
  [[nodiscard]] Cell cell_at(int index) const noexcept {
    return {box_.x0 + index % width_, box_.y0 + index / width_};
  }
  [[nodiscard]] int state_index(const RobotState& s) const noexcept {
    return cell_index(s.cell) * headings_ + (headings_ == 1 ? 0 : static_cast<int>(s.heading));
  }
  /// The cell a state is in (for a state on the way, the pre-state's).
  [[nodiscard]] int cell_of(int state) const noexcept { return resting(state) / headings_; }
  /// The heading index of a state (0 under the grid model).
  [[nodiscard]] int heading_of(int state) const noexcept { return resting(state) % headings_; }
  /// The other cell a state on the way holds (a move's target), or -1.
  [[nodiscard]] int second_cell(int state) const noexcept {
    return state < resting_count() ? -1 : on_the_way_[on_the_way(state)].second_cell;
  }
  [[nodiscard]] RobotState state_at(int state, Heading grid_heading) const noexcept {
    return {cell_at(cell_of(state)),
            headings_ == 1 ? grid_heading : static_cast<Heading>(heading_of(state))};
  }

  [[nodiscard]] std::span<const Move> moves(int state) const noexcept {
    return {moves_.data() + first_move_[static_cast<std::size_t>(state)],
            moves_.data() + first_move_[static_cast<std::size_t>(state) + 1]};
  }
  /// The states with a move into `state`.
  [[nodiscard]] std::span<const int> predecessors(int state) const noexcept {
    return {preds_.data() + first_pred_[static_cast<std::size_t>(state)],
            preds_.data() + first_pred_[static_cast<std::size_t>(state) + 1]};
  }

  /// layers[t]: the states reachable from `start` in exactly t steps,
  /// t = 0..horizon, ignoring the other robots, sorted.
  [[nodiscard]] std::vector<std::vector<int>> reachable_layers(int start, int horizon) const;

 private:
  /// A state on the way: the resting state it is in, and the other cell.
  struct OnTheWay {
    int resting = 0;
    int second_cell = -1;
  };
  [[nodiscard]] std::size_t on_the_way(int state) const noexcept {
    return static_cast<std::size_t>(state - resting_count());
  }
  [[nodiscard]] int resting(int state) const noexcept {
    return state < resting_count() ? state : on_the_way_[on_the_way(state)].resting;
  }

  GridRect box_;
  int width_;
  int height_;
  int headings_;
  std::vector<OnTheWay> on_the_way_;
  std::vector<Move> moves_;
  std::vector<std::size_t> first_move_;
  std::vector<int> preds_;
  std::vector<std::size_t> first_pred_;
};

/// Every robot's state space: one StateSpace per motion model, durations
/// and costs the cluster has, shared by the robots that have them.
class RobotSpaces {
 public:
  explicit RobotSpaces(const ClusterProblem& problem);

  /// Robot `robot`'s state space.
  [[nodiscard]] const StateSpace& of(std::size_t robot) const noexcept {
    return spaces_[space_of_[robot]];
  }
  /// Any of them, for what depends only on cells.
  [[nodiscard]] const StateSpace& cells() const noexcept { return spaces_.front(); }

 private:
  std::vector<StateSpace> spaces_;
  std::vector<std::size_t> space_of_;  ///< per robot, into spaces_
};

/// What entering each cell of the box earns: its utility, or nothing for a
/// start cell (the spec credits only cells no robot starts on).
[[nodiscard]] std::vector<double> cell_gains(const ClusterProblem& problem,
                                             const StateSpace& space);

/// Assembles trajectories from per-robot state indices per step.
[[nodiscard]] std::vector<Trajectory> trajectories_from_states(
    const ClusterProblem& problem, const RobotSpaces& spaces,
    const std::vector<std::vector<int>>& states);

/// When `result` holds a plan that fails check_cluster_plan() (a planner
/// bug), swaps it for the all-wait plan with status error and says why;
/// returns whether it did. An empty plan is left alone.
bool refuse_invalid_plan(const ClusterProblem& problem, PlanResult& result);

/// Fills the parts of a result every planner fills alike: the objective,
/// the all-wait fallback when `plan` is empty (status timeout, if a limit
/// ended the search) or fails the checker (status error: a planner bug),
/// and the solve time since `started`.
void finish_result(const ClusterProblem& problem, PlanResult& result,
                   std::chrono::steady_clock::time_point started);

}  // namespace rhocop::detail
