#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/team/timed_plan.hpp"

#include "test_helpers/cluster_problems.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

using testing::HasSubstr;

RobotType turtlebot(const std::string& name, int forward) {
  RobotType type;
  type.name = name;
  type.durations = {.forward = forward, .rotate = 1, .wait = 1};
  return type;
}

/// A fast (forward 1) and a slow (forward 2) turtlebot, both facing east.
RobotTeam fast_and_slow(Cell fast, Cell slow) {
  RobotTeam team;
  team.types = {turtlebot("fast", 1), turtlebot("slow", 2)};
  team.robots = {{{fast, Heading::east}, 0}, {{slow, Heading::east}, 1}};
  return team;
}

RobotState east(int x, int y) {
  return {{x, y}, Heading::east};
}

TEST(TimedPlan, EveryStepLastsAsLongAsItsSlowestPrimitive) {
  const RobotTeam team = fast_and_slow({0, 0}, {0, 1});
  const std::vector<Trajectory> plan{{east(0, 0), east(1, 0), east(2, 0)},
                                     {east(0, 1), east(1, 1), east(1, 1)}};
  const MissionClock run = run_synchronously(team, plan);
  EXPECT_EQ(run.step_ends, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(run.trajectories[0], (TimedTrajectory{east(0, 0), east(1, 0), east(1, 0), east(2, 0)}));
  EXPECT_EQ(run.trajectories[1], (TimedTrajectory{east(0, 1), east(0, 1), east(1, 1), east(1, 1)}));
  EXPECT_EQ(run.waiting_for_others, 1);  // the fast robot, in step 1
  EXPECT_EQ(run.moving, 4);  // the fast robot's two forward ticks, the slow one's two-tick step
  EXPECT_THAT(check_timed_trajectories(team, run.trajectories), testing::IsEmpty());
  std::vector<std::string> problems;
  const auto moves = timed_primitives(team.type_of(1), 1, run.trajectories[1], problems);
  ASSERT_EQ(moves.size(), 1U);
  EXPECT_EQ(moves[0].begin, 0);
  EXPECT_EQ(moves[0].end, 2);
  EXPECT_THAT(test::error_message<Error>([&] {
                (void)run_synchronously(team, {plan[0], {east(0, 1), east(2, 1), east(2, 1)}});
              }),
              HasSubstr("robot 1, step 1: [0, 1, E] -> [2, 1, E] is no primitive of turtlebot"));
}

TEST(TimedPlan, ASlowRobotCannotMoveInOneTick) {
  const RobotTeam team = fast_and_slow({0, 0}, {0, 1});
  const std::vector<TimedTrajectory> timed{{east(0, 0), east(0, 0), east(0, 0)},
                                           {east(0, 1), east(1, 1), east(1, 1)}};
  EXPECT_THAT(
      check_timed_trajectories(team, timed),
      testing::ElementsAre(HasSubstr("robot 1 (slow): F:E ends at tick 1 but takes 2 ticks")));
}

TEST(TimedPlan, ASlowMoveHoldsBothCellsForItsWholeDuration) {
  // The slow robot leaves (1, 0) for (2, 0) over ticks 0-2; the fast one
  // follows into (1, 0) at tick 1, while (1, 0) is still held.
  const RobotTeam team = fast_and_slow({0, 0}, {1, 0});
  std::vector<TimedTrajectory> timed{{east(0, 0), east(1, 0), east(1, 0)},
                                     {east(1, 0), east(1, 0), east(2, 0)}};
  EXPECT_THAT(check_timed_trajectories(team, timed),
              testing::ElementsAre("tick 0->1: robots 0 and 1 both hold (1, 0)",
                                   "tick 1->2: robots 0 and 1 both hold (1, 0)"));
  // One tick later the cell is free.
  timed[0] = {east(0, 0), east(0, 0), east(1, 0)};
  EXPECT_THAT(check_timed_trajectories(team, timed),
              testing::ElementsAre("tick 1->2: robots 0 and 1 both hold (1, 0)"));
  timed[0] = {east(0, 0), east(0, 0), east(0, 0), east(1, 0)};
  timed[1].push_back(east(2, 0));
  EXPECT_THAT(check_timed_trajectories(team, timed), testing::IsEmpty());
}

TEST(TimedPlan, TrajectoriesMustStartAtTheStartsAndBeOfOneLength) {
  const RobotTeam team = fast_and_slow({0, 0}, {0, 1});
  EXPECT_THAT(
      check_timed_trajectories(team, {{east(0, 0)}, {east(0, 2)}}),
      testing::ElementsAre(HasSubstr("robot 1: starts at [0, 2, E], not at its start [0, 1, E]")));
  EXPECT_THAT(check_timed_trajectories(team, {{east(0, 0)}, {east(0, 1), east(0, 1)}}),
              testing::ElementsAre(HasSubstr("robot 1: 2 ticks where robot 0 has 1")));
  EXPECT_THAT(check_timed_trajectories(team, {{east(0, 0)}}),
              testing::ElementsAre("1 trajectories for 2 robots"));
}

TEST(TimedPlan, AJumpIsNoPrimitiveAndTwoRobotsCannotStartInOneCell) {
  const RobotTeam team = fast_and_slow({0, 0}, {0, 1});
  EXPECT_THAT(check_timed_trajectories(team, {{east(0, 0), east(2, 0)}, {east(0, 1), east(0, 1)}}),
              testing::ElementsAre(
                  "robot 0 at tick 0->1: [0, 0, E] -> [2, 0, E] is no primitive of turtlebot"));
  const RobotTeam stacked = fast_and_slow({0, 0}, {0, 0});
  EXPECT_THAT(check_timed_trajectories(stacked, {{east(0, 0)}, {east(0, 0)}}),
              testing::ElementsAre("tick 0: robots 0 and 1 both start at (0, 0)"));
}

// Any plan that keeps Eq. 13 step by step keeps the rule in time on the
// synchronous schedule, whatever the robots' durations: the cluster
// planner's plans of random problems, run with random types, pass the
// tick-by-tick check.
TEST(TimedPlan, ThePlannersPlansRunSynchronouslyWithoutCollisions) {
  const BranchAndBoundPlanner bnb;
  Rng rng(3);
  int slower = 0;
  for (int i = 0; i < 60; ++i) {
    const auto model = i % 2 == 0 ? MotionModelKind::turtlebot : MotionModelKind::grid;
    const ClusterProblem p =
        test::random_problem({.model = model, .robots = 3, .horizon = 1 + i % 4, .max_side = 5},
                             std::uint64_t{900} + static_cast<std::uint64_t>(i));
    const PlanResult r = bnb.solve(p, {});
    ASSERT_TRUE(static_cast<bool>(r));
    RobotTeam team;
    for (std::size_t k = 0; k < p.starts.size(); ++k) {
      RobotType type;
      type.name = std::string(1, static_cast<char>('a' + k));
      type.motion = model;
      type.durations = {.forward = 1 + static_cast<int>(rng.below(3)),
                        .rotate = 1 + static_cast<int>(rng.below(2)),
                        .wait = 1 + static_cast<int>(rng.below(2))};
      team.types.push_back(type);
      team.robots.push_back({p.starts[k], static_cast<int>(k)});
    }
    const MissionClock run = run_synchronously(team, r.plan);
    EXPECT_THAT(check_timed_trajectories(team, run.trajectories), testing::IsEmpty())
        << "problem " << i;
    slower += run.step_ends.back() > p.horizon ? 1 : 0;
  }
  EXPECT_GT(slower, 10);  // durations above one tick were exercised
}

}  // namespace
}  // namespace rhocop
