#pragma once
/// @file
/// Plans in the mission's clock (docs/teams.md): a robot's state at every
/// tick, the primitives read back from those states with their robot
/// type's durations, and the collision rule in time. A robot holds the
/// cells its primitive sweeps (Definition 3's intermediate()) for every
/// tick the primitive takes, and its cell while it waits; no two robots
/// ever hold one cell at one tick, which also rules out swaps and
/// following into a cell being vacated.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rhocop/motion/motion_model.hpp"
#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/team/robot_team.hpp"

namespace rhocop {

/// A robot's state at ticks 0, 1, 2, ...: during a primitive of d ticks
/// that starts at tick t, the robot is in its pre-state at ticks t .. t + d
/// - 1 and in its post-state from tick t + d on.
using TimedTrajectory = std::vector<RobotState>;

/// One primitive read back from a timed trajectory: it takes ticks
/// (begin, end], the robot in `from` at tick begin and after it at tick end.
struct TimedPrimitive {
  Primitive primitive;
  RobotState from;
  std::int64_t begin = 0;
  std::int64_t end = 0;
};

/// A mission in ticks. On the synchronous schedule (the paper's, Section
/// VI) every robot takes the plan's step k at once, and the step lasts as
/// long as the slowest of their primitives, a robot done sooner waiting
/// for the others; on the asynchronous schedule a step is a tick.
struct MissionClock {
  /// Per robot, its state at every tick from 0 to the last step's end.
  std::vector<TimedTrajectory> trajectories;
  /// The tick at which each step ends, steps 1..L.
  std::vector<std::int64_t> step_ends;
  /// Robot-ticks spent waiting for the slowest robot of a step.
  std::int64_t waiting_for_others = 0;
  /// Ticks spent in the pauses (every robot holding).
  std::int64_t paused = 0;
  /// Robot-ticks spent running a move or a rotation; the rest of a robot's
  /// ticks it holds its cell.
  std::int64_t moving = 0;
};

/// Runs `plan` (per robot, L + 1 states, one step a primitive of its
/// type's motion model, robot i of `team`'s type) on the synchronous
/// schedule. `pause_before[k]`, when given (one entry per step), is how
/// many ticks every robot holds its state before step k + 1 begins: the
/// planner's latency, when it plans a new horizon there. Throws Error when
/// the plan has the wrong number of robots, trajectories of different
/// lengths, a step that is no primitive, or pauses that are negative or
/// not one per step.
[[nodiscard]] MissionClock run_synchronously(const RobotTeam& team,
                                             const std::vector<Trajectory>& plan,
                                             std::span<const int> pause_before = {});

/// `trajectories`, already tick by tick (the asynchronous schedule: robot i
/// of `team`'s type, its primitives taking their ticks as
/// timed_primitives() reads them), as a clock: a step a tick, `planning`
/// ticks of the planner's (MissionClock::paused). Throws Error naming the
/// first robot whose trajectory is not sound.
[[nodiscard]] MissionClock run_tick_by_tick(const RobotTeam& team,
                                            const std::vector<TimedTrajectory>& trajectories,
                                            std::int64_t planning);

/// The cells a robot holds during tick `tick` (from tick - 1 to tick):
/// the cells `primitives` sweeps when one of them runs then (begin < tick
/// <= end), else its cell in `trajectory` at `tick`, or at its last state
/// past the end.
[[nodiscard]] SweptCells held_during(const MotionModel& model,
                                     const std::vector<TimedPrimitive>& primitives,
                                     const TimedTrajectory& trajectory, std::int64_t tick);

/// The primitives of robot `robot` along `trajectory` (ticks 0..T), with
/// its type's durations: every change of state is a primitive of the
/// type's model that began its duration earlier, in the pre-state all the
/// while and after the previous primitive ended; every other tick the
/// robot waits. Appends to `problems` what breaks that, naming the robot
/// and the tick.
[[nodiscard]] std::vector<TimedPrimitive> timed_primitives(const RobotType& type, std::size_t robot,
                                                           const TimedTrajectory& trajectory,
                                                           std::vector<std::string>& problems);

/// Everything wrong with `trajectories` for `team`, one line each; empty
/// when they are sound: one per robot, all of one length, starting at the
/// team's starts, every change of state a primitive of the robot's model
/// taking its type's ticks (timed_primitives), and no cell held by two
/// robots at one tick.
[[nodiscard]] std::vector<std::string> check_timed_trajectories(
    const RobotTeam& team, const std::vector<TimedTrajectory>& trajectories);

}  // namespace rhocop
