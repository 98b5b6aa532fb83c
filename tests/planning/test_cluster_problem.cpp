#include <gtest/gtest.h>

#include "rhocop/core/error.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/planning/z3_planner.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

using test::error_message;

/// A 4 x 3 grid problem in a 6 x 5 map, robots at (1, 1) and (3, 1).
ClusterProblem corridor() {
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::grid, 2, 6, 5, {1, 1, 4, 3});
  for (int y = 1; y <= 3; ++y) {
    for (int x = 1; x <= 4; ++x) {
      p.set_utility({x, y}, 1.0);
    }
  }
  p.forbid({2, 3});
  p.starts = {{{1, 1}, Heading::north}, {{3, 1}, Heading::north}};
  p.costs = {.move = 0.25, .rotate = 0.5, .wait = 0.0};
  return p;
}

Trajectory path(std::initializer_list<Cell> cells) {
  Trajectory t;
  for (Cell c : cells) {
    t.push_back({c, Heading::north});
  }
  return t;
}

TEST(ClusterProblem, ChecksItsInvariants) {
  check_cluster_problem(corridor());
  auto p = corridor();
  p.horizon = 0;
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("horizon 0"),
            std::string::npos);
  p = corridor();
  p.starts[1].cell = {0, 0};
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("outside the box"),
            std::string::npos);
  p = corridor();
  p.starts[1].cell = {2, 3};
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("forbidden"),
            std::string::npos);
  p = corridor();
  p.starts[1].cell = {1, 1};
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("both start"),
            std::string::npos);
  p = corridor();
  p.starts.clear();
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("no robots"),
            std::string::npos);
  p = corridor();
  p.utility(0, 0) = std::nan("");
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("finite"),
            std::string::npos);
  p = corridor();
  p.costs.move = -1;
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("move cost"),
            std::string::npos);
  EXPECT_FALSE(error_message<Error>([] {
                 (void)ClusterProblem::empty_over(MotionModelKind::grid, 1, 4, 4, {2, 2, 4, 3});
               }).empty());
  // A box so large over so many steps that the planners' tables would not
  // fit is refused before anything is built.
  auto huge =
      ClusterProblem::empty_over(MotionModelKind::turtlebot, 64, 1024, 1024, {0, 0, 1023, 1023});
  huge.starts = {{{0, 0}, Heading::north}};
  EXPECT_NE(error_message<LimitError>([&] { check_cluster_problem(huge); }).find("limit"),
            std::string::npos);
}

TEST(ClusterPlan, AllWaitIsValidAndCostsOnlyWaiting) {
  auto p = corridor();
  p.costs.wait = 0.1;
  const auto plan = all_wait_plan(p);
  EXPECT_TRUE(check_cluster_plan(p, plan).empty());
  EXPECT_DOUBLE_EQ(plan_objective(p, plan), -0.4);
}

TEST(ClusterPlan, ObjectiveCountsEachCellOnceAndNotStartCells) {
  const auto p = corridor();
  // Robot 0 goes right and back (cell (2,1) counted once); robot 1 goes down.
  const std::vector<Trajectory> plan{path({{1, 1}, {1, 2}, {1, 1}}),
                                     path({{3, 1}, {3, 2}, {3, 3}})};
  ASSERT_TRUE(check_cluster_plan(p, plan).empty());
  // Cells (1,2), (3,2), (3,3): 3.0; the return to the start cell earns
  // nothing; four moves at 0.25.
  EXPECT_DOUBLE_EQ(plan_objective(p, plan), 2.0);
  const std::vector<Trajectory> parked{path({{1, 1}, {1, 2}, {1, 2}}),
                                       path({{3, 1}, {3, 1}, {3, 1}})};
  EXPECT_DOUBLE_EQ(plan_objective(p, parked), 0.75);
}

TEST(ClusterPlan, CheckerNamesEachKindOfCollision) {
  const auto p = corridor();
  const auto says = [&](const std::vector<Trajectory>& plan, const std::string& what) {
    const auto problems = check_cluster_plan(p, plan);
    ASSERT_FALSE(problems.empty()) << what;
    EXPECT_NE(problems.front().find(what), std::string::npos) << problems.front();
  };
  // Same cell at the same step.
  says({path({{1, 1}, {2, 1}, {2, 1}}), path({{3, 1}, {2, 1}, {2, 1}})},
       "robots 0 and 1 both occupy or sweep (2, 1)");
  // A swap.
  says({path({{1, 1}, {2, 1}, {3, 1}}), path({{3, 1}, {3, 1}, {2, 1}})}, "both occupy or sweep");
  // Following into the cell being vacated.
  says({path({{1, 1}, {2, 1}, {3, 1}}), path({{3, 1}, {3, 1}, {4, 1}})}, "both occupy or sweep");
  // Not a primitive, outside the box, on a forbidden cell, wrong start.
  says({path({{1, 1}, {2, 2}, {2, 2}}), path({{3, 1}, {3, 1}, {3, 1}})}, "no primitive of grid");
  says({path({{1, 1}, {1, 0}, {1, 1}}), path({{3, 1}, {3, 1}, {3, 1}})}, "outside the box");
  says({path({{1, 1}, {1, 2}, {2, 2}}), path({{3, 1}, {3, 2}, {2, 2}})}, "both occupy");
  says({path({{1, 1}, {1, 2}, {1, 3}, {1, 3}}), path({{3, 1}, {3, 2}, {3, 3}, {3, 3}})},
       "4 states, horizon 2 needs 3");
}

TEST(ClusterPlan, CheckerRejectsShapeErrors) {
  const auto p = corridor();
  EXPECT_FALSE(check_cluster_plan(p, {path({{1, 1}, {1, 1}, {1, 1}})}).empty());
  EXPECT_FALSE(check_cluster_plan(p, {path({{1, 1}, {1, 1}}), path({{3, 1}, {3, 1}})}).empty());
  EXPECT_FALSE(
      check_cluster_plan(p, {path({{1, 2}, {1, 2}, {1, 2}}), path({{3, 1}, {3, 1}, {3, 1}})})
          .empty());
  auto forbidden = corridor();
  forbidden.forbid({1, 2});
  EXPECT_FALSE(check_cluster_plan(forbidden,
                                  {path({{1, 1}, {1, 2}, {1, 1}}), path({{3, 1}, {3, 1}, {3, 1}})})
                   .empty());
}

TEST(ClusterPlan, InTicksAPrimitiveHoldsItsCellsForAllItsTicks) {
  // Robot 0 takes 2 ticks a move, robot 1 one; L = 3 ticks.
  ClusterProblem p = corridor();
  p.horizon = 3;
  p.robot_durations = {{.forward = 2}, {}};
  check_cluster_problem(p);
  // Robot 0 holds (1, 1) for ticks 0-1 and is at (2, 1) at tick 2.
  EXPECT_TRUE(check_cluster_plan(p, {path({{1, 1}, {1, 1}, {2, 1}, {2, 1}}),
                                     path({{3, 1}, {4, 1}, {4, 2}, {4, 3}})})
                  .empty());
  const auto says = [&](const std::vector<Trajectory>& plan, const std::string& what) {
    const auto problems = check_cluster_plan(p, plan);
    ASSERT_FALSE(problems.empty()) << what;
    EXPECT_NE(problems.front().find(what), std::string::npos) << problems.front();
  };
  // Faster than its type allows.
  says({path({{1, 1}, {2, 1}, {2, 1}, {2, 1}}), path({{3, 1}, {3, 1}, {3, 1}, {3, 1}})},
       "robot 0 t=0->1: R takes 2 ticks, but the robot did not hold [1, 1] from t=-1");
  says({path({{1, 1}, {1, 1}, {2, 1}, {3, 1}}), path({{3, 1}, {4, 1}, {4, 2}, {4, 3}})},
       "robot 0 t=2->3: R takes 2 ticks");
  // Robot 1 enters (2, 1) in tick 0 -> 1, while robot 0 is on its way
  // there (ticks 0 -> 2): robot 0 holds it the whole time.
  says({path({{1, 1}, {1, 1}, {2, 1}, {2, 1}}), path({{3, 1}, {2, 1}, {2, 2}, {2, 2}})},
       "t=0->1: robots 0 and 1 both occupy or sweep (2, 1)");
  p.robot_durations = {{.forward = 0}, {}};
  EXPECT_NE(error_message<Error>([&] {
              check_cluster_problem(p);
            }).find("robot 0's move takes 0 ticks: must be 1..64"),
            std::string::npos);
  p.robot_durations = {{}};
  EXPECT_NE(error_message<Error>([&] {
              check_cluster_problem(p);
            }).find("1 robot durations for 2 robots"),
            std::string::npos);
}

TEST(ClusterPlan, NoRobotEntersACellReservedForItsStep) {
  // Another robot, outside the problem, passes through (2, 1) in step 2.
  ClusterProblem p = corridor();
  p.horizon = 3;
  p.reserved = {{}, {{2, 1}}, {}};
  check_cluster_problem(p);
  const auto says = [&](const std::vector<Trajectory>& plan, const std::string& what) {
    const auto problems = check_cluster_plan(p, plan);
    ASSERT_FALSE(problems.empty()) << what;
    EXPECT_NE(problems.front().find(what), std::string::npos) << problems.front();
  };
  const Trajectory still = path({{3, 1}, {3, 1}, {3, 1}, {3, 1}});
  // Entering it in step 1 means holding it in step 2, leaving it in step 2
  // sweeps it, entering it in step 2 too: each collides.
  says({path({{1, 1}, {2, 1}, {2, 1}, {2, 1}}), still},
       "t=1->2: robot 0 occupies or sweeps reserved (2, 1)");
  says({path({{1, 1}, {2, 1}, {2, 2}, {2, 2}}), still}, "reserved (2, 1)");
  says({path({{1, 1}, {1, 1}, {2, 1}, {2, 1}}), still}, "reserved (2, 1)");
  // Once the other robot has passed, the cell is free again.
  EXPECT_TRUE(check_cluster_plan(p, {path({{1, 1}, {1, 1}, {1, 1}, {2, 1}}), still}).empty());
  // Both planners keep out of its way.
  for (const PlanResult& planned :
       {BranchAndBoundPlanner().solve(p, {}), Z3Planner().solve(p, {})}) {
    EXPECT_EQ(planned.status, PlanStatus::optimal);
    EXPECT_TRUE(check_cluster_plan(p, planned.plan).empty());
  }
  p.reserved = {{}, {{3, 1}}, {}};
  EXPECT_NE(error_message<Error>([&] {
              check_cluster_problem(p);
            }).find("step 2: robot 1's start (3, 1) is reserved"),
            std::string::npos);
  p.reserved = {{}};
  EXPECT_NE(error_message<Error>([&] {
              check_cluster_problem(p);
            }).find("reservations for 1 steps, horizon 3"),
            std::string::npos);
  p.reserved = {{}, {{9, 1}}, {}};
  EXPECT_NE(error_message<Error>([&] { check_cluster_problem(p); }).find("outside the"),
            std::string::npos);
}

TEST(ClusterPlan, TurtlebotStepsMustBeItsPrimitives) {
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::turtlebot, 2, 4, 4, {0, 0, 3, 3});
  p.starts = {{{1, 1}, Heading::east}};
  const std::vector<Trajectory> good{
      {{{1, 1}, Heading::east}, {{2, 1}, Heading::east}, {{2, 1}, Heading::south}}};
  EXPECT_TRUE(check_cluster_plan(p, good).empty());
  const std::vector<Trajectory> sideways{
      {{{1, 1}, Heading::east}, {{1, 2}, Heading::east}, {{1, 2}, Heading::east}}};
  EXPECT_FALSE(check_cluster_plan(p, sideways).empty());
  const std::vector<Trajectory> wrong_start{
      {{{1, 1}, Heading::north}, {{1, 1}, Heading::north}, {{1, 1}, Heading::north}}};
  EXPECT_FALSE(check_cluster_plan(p, wrong_start).empty());
}

}  // namespace
}  // namespace rhocop
