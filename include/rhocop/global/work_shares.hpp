#pragma once
/// @file
/// The remaining work shared among the robots (rhocop's far-sighted
/// guidance, docs/algorithm.md): a balanced, turn-aware geodesic partition
/// of the cells still to cover, and the travel distances to a robot's
/// share that become its terminal values.

#include <cstdint>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// A cell still to be covered: known free and not covered, or unexplored
/// (it may turn out free).
[[nodiscard]] inline bool is_work(const GlobalView& view, Cell c) noexcept {
  const Knowledge k = view.knowledge(c);
  return k == Knowledge::unknown ||
         (k == Knowledge::free && view.status(c) != CoverageStatus::covered);
}

/// A cell a robot may plan to travel through: not a known obstacle and not
/// `blocked` (dropped and failed robots); unexplored cells count as free,
/// the optimistic assumption of planning in unknown terrain.
[[nodiscard]] inline bool is_passable(const GlobalView& view,
                                      const GridArray<std::uint8_t>& blocked, Cell c) noexcept {
  return view.contains(c) && view.knowledge(c) != Knowledge::obstacle &&
         (blocked.size() == 0 || blocked(c.y, c.x) == 0);
}

/// The work shared out: every passable cell a robot reaches first.
struct WorkShares {
  /// The robot whose share holds each cell, indexed (y, x); -1 for none.
  GridArray<std::int32_t> owner;
  /// Per robot: the work cells of its share, row by row.
  std::vector<std::vector<Cell>> cells;
  /// Per robot: steps from its state to the nearest work cell of its share
  /// (turns counted), -1 when its share has none.
  std::vector<int> nearest;
};

/// The additively weighted geodesic partition: a cell belongs to the robot
/// that minimises bias[r] + pace[r] x steps from its state to the cell, the
/// steps turn-aware for turtlebots (a rotation is a step), through
/// passable cells; a robot's own cell is always its own, and a share grows
/// only through its own cells, so every share is connected. Robots that
/// `operational` does not mark get nothing. Ties go to the lower id.
/// `motions` gives each robot's motion model, by id (a team may mix them);
/// `pace` its ticks per step (empty: one each), so that in a team of fast
/// and slow robots a cell goes to the robot that reaches it first in time.
[[nodiscard]] WorkShares partition_work(const GlobalView& view, std::span<const RobotState> states,
                                        std::span<const std::uint8_t> operational,
                                        const GridArray<std::uint8_t>& blocked,
                                        std::span<const MotionModelKind> motions,
                                        std::span<const double> bias,
                                        std::span<const double> pace = {});
/// partition_work for a team whose robots all have the motion model `motion`.
[[nodiscard]] WorkShares partition_work(const GlobalView& view, std::span<const RobotState> states,
                                        std::span<const std::uint8_t> operational,
                                        const GridArray<std::uint8_t>& blocked,
                                        MotionModelKind motion, std::span<const double> bias);

/// Per robot: steps from the nearest work cell to its cell through
/// passable cells (4-neighbour moves, turns not counted), -1 where no work
/// can be reached; one breadth-first search from all the work. It depends
/// on the view only, not on a partition.
[[nodiscard]] std::vector<int> steps_from_work(const GlobalView& view,
                                               std::span<const RobotState> states,
                                               const GridArray<std::uint8_t>& blocked);

/// How long robot r's share will take it: its work cells plus its steps to
/// the nearest of them, times its ticks per step (`pace[r]`, one when
/// `pace` is empty; balance_biases' load); 0 when the share holds no work.
[[nodiscard]] double share_load(const WorkShares& shares, std::size_t r,
                                std::span<const double> pace) noexcept;

/// Where a robot without work of its own would help: the robot whose share
/// it heads for, and its steps to that share's nearest work cell.
struct HelpChoice {
  std::int32_t share = -1;  ///< -1: nowhere
  int steps = -1;
};

/// For each robot that `seeking` marks: the share with the most of its
/// `finish` (per robot, in ticks) left when the robot would arrive, finish
/// - steps x pace (`pace`: ticks per step by robot, empty for one each;
/// steps are 4-neighbour moves through passable cells, turns not counted),
/// if at least `min_left` ticks of it are. One breadth-first search from
/// all the shares' work finds it, each share's wave starting as many
/// layers late as its finish falls short of the longest; the choice is
/// the share whose wave reaches the robot first (exact for one tick a
/// step).
[[nodiscard]] std::vector<HelpChoice> shares_to_help(const GlobalView& view,
                                                     std::span<const RobotState> states,
                                                     const GridArray<std::uint8_t>& blocked,
                                                     const WorkShares& shares,
                                                     std::span<const double> finish,
                                                     std::span<const std::uint8_t> seeking,
                                                     std::span<const double> pace, double min_left);

/// Operational robots whose shares hold no work sent to help the others,
/// in up to `rounds` rounds of shares_to_help (finishes by share_load),
/// ending with the first round that sends nobody: each round, each share
/// takes the one robot that arrives with the most of it left, and its
/// finish drops to when the two would end it together (half of what is
/// left, on arrival). Per robot, the robot whose share it helps; -1 for
/// none, and for robots with work of their own.
[[nodiscard]] std::vector<std::int32_t> assign_helpers(
    const GlobalView& view, std::span<const RobotState> states,
    std::span<const std::uint8_t> operational, const GridArray<std::uint8_t>& blocked,
    const WorkShares& shares, std::span<const double> pace, double min_left, int rounds);

/// One balancing step of the biases, in place, toward equal loads (a
/// share's work cells plus the steps to reach it), as DARP balances its
/// areas: an overloaded robot's bias rises, shrinking its share, by about
/// half the excess over the share's perimeter, within +-`limit`, against
/// the mean load of the robots whose shares hold work. A robot whose share
/// holds none is loaded by its way to the work (`to_work`, steps_from_work;
/// it may be empty when every share holds work): its bias falls only while
/// that is below the mean, and never rises. With
/// fewer than `min_share` work cells per robot left, balancing would only
/// hand cells to robots farther away: the biases halve instead, toward the
/// plain nearest-robot partition. Loads are in time: `pace` gives each
/// robot's ticks per step (empty: one each), so a robot that moves at half
/// the speed is balanced toward half the work.
void balance_biases(const WorkShares& shares, std::span<const std::uint8_t> operational,
                    std::span<const int> to_work, std::span<const double> pace,
                    std::span<double> bias, double limit, double min_share);

/// Turn-aware steps from every state of `box` to the nearest of the
/// `targets` cells through passable cells (any heading on arrival), as
/// box.height() rows of box.width() x H columns, H = 4 headings for
/// turtlebots and 1 for the grid model (ClusterProblem::terminal's
/// layout); -1 where no target can be reached. The search runs backward
/// from the targets toward the box (A*, by steps plus the Manhattan
/// distance to the box) and stops once every passable state of the box is
/// settled, so a far robot's search costs the way between, not every state
/// nearer the targets than the robot.
[[nodiscard]] GridArray<std::int32_t> steps_to_targets(const GlobalView& view,
                                                       const GridArray<std::uint8_t>& blocked,
                                                       MotionModelKind motion,
                                                       std::span<const Cell> targets,
                                                       const GridRect& box);

/// steps_to_targets with the `preferred` cells `slack` steps nearer than
/// the other targets: per state, the fewer of its steps to a preferred cell
/// and its steps to any target plus `slack`, in one search; with no
/// preferred cells, steps_to_targets' own. Throws Error for a negative
/// slack.
[[nodiscard]] GridArray<std::int32_t> steps_to_targets(
    const GlobalView& view, const GridArray<std::uint8_t>& blocked, MotionModelKind motion,
    std::span<const Cell> targets, std::span<const Cell> preferred, int slack, const GridRect& box);

/// The cells of `cells` at the edge of the work: at least two of their
/// four neighbours are closed (not work: covered, a known obstacle or off
/// the map). Covering the uncovered region from its edge inward, as
/// boustrophedon and spiral sweeps do, leaves no strip or pocket behind;
/// a robot that drives through the middle of it leaves one on each side.
[[nodiscard]] std::vector<Cell> edge_cells(const GlobalView& view, std::span<const Cell> cells);

}  // namespace rhocop
