#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_helpers/errors.hpp"

#include <set>
#include <stop_token>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/workspace/generators.hpp"

namespace rhocop {
namespace {

/// A 12 x 12 view, all covered and free but for the cells in `visible`.
GlobalView covered_floor(const std::vector<Cell>& visible) {
  GlobalView view(12, 12);
  LocalView local(12, 12);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      const bool v = std::find(visible.begin(), visible.end(), Cell{x, y}) != visible.end();
      v ? local.record({{x, y}, 0.0}) : local.mark_covered({x, y});
    }
  }
  view.merge(local);
  return view;
}

/// Table VII without the potential field, so that hand-worked cases stay
/// small.
GlobalPlannerParams plain() {
  GlobalPlannerParams p = preset_paper();
  p.potential_field = false;
  return p;
}

TEST(GlobalPlanner, ActiveRobotsAreThoseWithMostVisibleCellsNearby) {
  // IV-A4: nu = 2 visible cells, L = 2, rho = 1.5: N = ceil(1.5 * 2 / 2) = 2.
  const GlobalView view = covered_floor({{1, 1}, {2, 4}});
  const std::vector<RobotState> robots{
      {{2, 2}, Heading::north}, {{4, 2}, Heading::north}, {{6, 2}, Heading::north}};
  GlobalPlanner gp(plain(), MotionModelKind::grid, 1, 1);
  const HorizonPlan plan = gp.plan(view, robots, 0);
  EXPECT_EQ(plan.length, 2);
  ASSERT_EQ(plan.clusters.size(), 1U);
  EXPECT_EQ(plan.clusters[0].active, (std::vector<int>{0, 1}));
  EXPECT_EQ(plan.clusters[0].dormant, (std::vector<int>{2}));
  EXPECT_EQ(plan.trajectories[2], Trajectory(3, robots[2]));
}

// An external loop learns from the plan when the mission is done: the
// work the robots can still reach, and none once every cell is covered or
// the work lies behind a failed robot.
TEST(GlobalPlanner, SaysHowMuchWorkTheRobotsCanStillReach) {
  GlobalPlanner gp(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  const std::vector<RobotState> robots{{{2, 2}, Heading::north}, {{8, 8}, Heading::north}};
  const HorizonPlan two = gp.plan(covered_floor({{1, 1}, {10, 10}}), robots, 0);
  EXPECT_EQ(two.reachable_work, 2);
  EXPECT_TRUE(two.work_left());
  GlobalPlanner done_planner(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  const HorizonPlan done = done_planner.plan(covered_floor({}), robots, 0);
  EXPECT_EQ(done.reachable_work, 0);
  EXPECT_FALSE(done.work_left());

  // The last cell in a corner whose one way in a failed robot blocks.
  GlobalView walled(3, 3);
  LocalView local(3, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      const bool wall = (x == 1 && y == 0) || (x == 1 && y == 2) || (x == 2 && y != 1);
      if (wall) {
        local.record({{x, y}, 1.0});
      } else if (x == 0) {
        local.record({{x, y}, 0.0});
      } else {
        local.mark_covered({x, y});
      }
    }
  }
  walled.merge(local);
  GlobalPlanner blocked_planner(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  const std::vector<RobotState> pair{{{1, 1}, Heading::north}, {{2, 1}, Heading::north}};
  GlobalPlanner open_planner(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  EXPECT_EQ(open_planner.plan(walled, pair, 0).reachable_work, 3);
  const std::vector<int> failed{0};
  EXPECT_EQ(blocked_planner.plan(walled, pair, 0, failed).reachable_work, 0);
}

// Bad states once wrote out of bounds, wrapped to the next row or threw a
// cluster problem's internal message (issue 13): each is refused, named.
TEST(GlobalPlanner, RefusesStatesItCannotPlanFromNamingTheRobot) {
  const GlobalView view = covered_floor({{1, 1}});
  GlobalPlanner gp(GlobalPlannerParams{}, MotionModelKind::turtlebot, 1, 1);
  const auto says = [&](std::vector<RobotState> robots, const std::string& message) {
    const std::string what = test::error_message<Error>([&] { (void)gp.plan(view, robots, 0); });
    EXPECT_NE(what.find(message), std::string::npos) << what;
  };
  says({}, "no robots to plan for");
  says({{{2, 2}, Heading::north}, {{40, 40}, Heading::north}},
       "robot 1 at (40, 40) is outside the");
  says({{{2, 2}, Heading::north}, {{view.width(), 3}, Heading::north}}, "robot 1 at");
  says({{{-1, 0}, Heading::north}}, "robot 0 at (-1, 0) is outside");
  says({{{2, 2}, Heading::north}, {{2, 2}, Heading::south}}, "robots 0 and 1 both stand at (2, 2)");
  says({{{2, 2}, static_cast<Heading>(7)}}, "robot 0 has no valid heading");
  const GlobalView unknown(8, 8);
  const std::string what = test::error_message<Error>([&] {
    (void)gp.plan(unknown, std::vector<RobotState>{{{2, 3}, Heading::north}}, 0);
  });
  EXPECT_NE(what.find("robot 0 at (2, 3) stands on a cell the view does not know as free"),
            std::string::npos)
      << what;
}

TEST(GlobalPlanner, PlansForOneTeamWhoseFailedRobotsStayFailed) {
  const GlobalView view = covered_floor({{1, 1}, {10, 10}, {5, 5}});
  GlobalPlanner gp(GlobalPlannerParams{}, MotionModelKind::turtlebot, 1, 1);
  const std::vector<RobotState> three{
      {{2, 2}, Heading::north}, {{9, 9}, Heading::north}, {{6, 6}, Heading::north}};
  // A refused call leaves the planner as it was: robot 7 is nobody.
  const std::vector<int> nobody{7};
  EXPECT_THAT(test::error_message<Error>([&] { (void)gp.plan(view, three, 0, nobody); }),
              testing::HasSubstr("failed robot 7: there are 3 robots"));
  // A count of cells cannot be negative (Eq. 14's kappa would drop robots).
  EXPECT_THAT(test::error_message<Error>([&] { (void)gp.plan(view, three, -5); }),
              testing::HasSubstr("newly covered cells -5"));
  const std::vector<int> second{1};
  EXPECT_EQ(gp.plan(view, three, 0, second).failed, std::vector<int>{1});
  // Not listed again, robot 1 is still broken: it neither moves nor clusters.
  const HorizonPlan later = gp.plan(view, three, 0);
  EXPECT_EQ(later.failed, std::vector<int>{1});
  for (const RobotState& s : later.trajectories[1]) {
    EXPECT_EQ(s, three[1]);
  }
  for (const ClusterAssignment& c : later.clusters) {
    EXPECT_THAT(c.robots, testing::Not(testing::Contains(1)));
  }
  const std::vector<RobotState> two(three.begin(), three.begin() + 2);
  EXPECT_THAT(test::error_message<Error>([&] { (void)gp.plan(view, two, 0); }),
              testing::HasSubstr("has planned for 3 robots, not 2"));
}

// A robot that lags is found, and planning again from where the robots
// are gives a plan that starts there.
TEST(GlobalPlanner, ARobotOffItsPlanIsNamedAndAPlanFromWhereItIsStartsThere) {
  const GlobalView view = covered_floor({{1, 1}, {10, 10}, {1, 10}, {10, 1}});
  GlobalPlannerParams params;
  params.lmin = 3;  // plans of several steps, to lag within
  GlobalPlanner gp(params, MotionModelKind::turtlebot, 1, 1);
  const std::vector<RobotState> starts{{{3, 3}, Heading::north}, {{8, 8}, Heading::south}};
  const HorizonPlan plan = gp.plan(view, starts, 0);
  ASSERT_GE(plan.length, 2);
  EXPECT_TRUE(robots_off_plan(plan, 0, starts).empty());
  std::vector<RobotState> now{plan.trajectories[0][2], plan.trajectories[1][2]};
  EXPECT_TRUE(robots_off_plan(plan, 2, now).empty());
  now[1] = plan.trajectories[1][1];  // robot 1 is a step behind
  if (!(now[1] == plan.trajectories[1][2])) {
    EXPECT_EQ(robots_off_plan(plan, 2, now), std::vector<int>{1});
  }
  const HorizonPlan again = gp.plan(view, now, 0);
  EXPECT_TRUE(robots_off_plan(again, 0, now).empty());
  EXPECT_THAT(
      test::error_message<Error>([&] { (void)robots_off_plan(plan, plan.length + 1, now); }),
      testing::HasSubstr("must be 0 to"));
  const std::vector<RobotState> one{starts[0]};
  EXPECT_THAT(test::error_message<Error>([&] { (void)robots_off_plan(plan, 0, one); }),
              testing::HasSubstr("1 robot states for a plan of 2 robots"));
}

TEST(GlobalPlanner, MovesWithItsState) {
  const GlobalView view = covered_floor({{1, 1}, {10, 10}});
  GlobalPlanner first(GlobalPlannerParams{}, MotionModelKind::turtlebot, 1, 1);
  const std::vector<RobotState> two{{{2, 2}, Heading::north}, {{9, 9}, Heading::north}};
  const std::vector<int> failed{0};
  (void)first.plan(view, two, 0, failed);
  GlobalPlanner moved(std::move(first));
  EXPECT_EQ(moved.plan(view, two, 0).failed, std::vector<int>{0});
  // NOLINTNEXTLINE(bugprone-use-after-move): on purpose
  EXPECT_THAT(test::error_message<Error>([&] { (void)first.plan(view, two, 0); }),
              testing::HasSubstr("moved from"));
  GlobalPlanner other(GlobalPlannerParams{}, MotionModelKind::turtlebot, 2, 1);
  other = std::move(moved);
  EXPECT_EQ(other.plan(view, two, 0).failed, std::vector<int>{0});
}

TEST(GlobalPlanner, DropsADormantRobotWhenKappaIsLow) {
  const GlobalView view = covered_floor({{1, 1}});
  const std::vector<RobotState> robots{
      {{1, 2}, Heading::north}, {{3, 2}, Heading::north}, {{5, 2}, Heading::north}};
  GlobalPlanner gp(plain(), MotionModelKind::grid, 1, 1);
  const HorizonPlan first = gp.plan(view, robots, 0);
  EXPECT_TRUE(first.dropped.empty());  // no kappa before the first horizon
  // Eq. 14: the first horizon covered 0 cells with 3 robots, below 0.5.
  const HorizonPlan second = gp.plan(view, robots, 0);
  ASSERT_EQ(second.dropped.size(), 1U);
  const int gone = second.dropped.front();
  EXPECT_NE(gone, 0);  // the active robot is kept
  for (const ClusterAssignment& c : second.clusters) {
    EXPECT_EQ(std::count(c.robots.begin(), c.robots.end(), gone), 0);
  }
  // Dropped robots stay dropped, and enough coverage stops further drops.
  const HorizonPlan third = gp.plan(view, robots, 10);
  EXPECT_EQ(third.dropped, second.dropped);
}

TEST(GlobalPlanner, NeverDropsWhenDroppingIsOff) {
  GlobalPlannerParams p = plain();
  p.drop_robots = false;
  const GlobalView view = covered_floor({{1, 1}});
  const std::vector<RobotState> robots{{{1, 2}, Heading::north}, {{3, 2}, Heading::north}};
  GlobalPlanner gp(p, MotionModelKind::grid, 1, 1);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(gp.plan(view, robots, 0).dropped.empty());
  }
}

// The asynchronous schedule's requests: only the robots that asked are
// planned, in ticks, around the cells the others hold.
TEST(GlobalPlanner, PlansARequestAroundTheOthersCommittedPlans) {
  // Robot 0 at (2, 2) wants the visible cells east of it; robot 1, not
  // asking, drives down column 4 through (4, 2) in ticks 1 to 3.
  const GlobalView view = covered_floor({{3, 2}, {4, 2}, {5, 2}, {6, 2}});
  const std::vector<RobotState> robots{{{2, 2}, Heading::east}, {{4, 5}, Heading::north}};
  PlanRequest request{{0}, {{{4, 1}}, {{4, 2}, {4, 1}}, {{4, 2}}, {{4, 3}, {4, 2}}, {{4, 3}}}};
  GlobalPlanner gp(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  const HorizonPlan plan = gp.plan_requested(view, robots, request);
  EXPECT_TRUE(plan.trajectories[1].empty());
  ASSERT_FALSE(plan.trajectories[0].empty());
  EXPECT_EQ(plan.length + 1, static_cast<int>(plan.trajectories[0].size()));
  const Trajectory& tr = plan.trajectories[0];
  for (std::size_t t = 1; t < tr.size(); ++t) {
    const auto& held = request.held[std::min(t, request.held.size()) - 1];
    for (const Cell c : {tr[t - 1].cell, tr[t].cell}) {
      EXPECT_EQ(std::count(held.begin(), held.end(), c), 0) << "tick " << t;
    }
  }
  // It ends nowhere the other robot is still to come, and gets some work done.
  EXPECT_NE(tr.back().cell, (Cell{4, 3}));
  EXPECT_NE(tr.back().cell, tr.front().cell);

  const auto refused = [&](PlanRequest r) {
    GlobalPlanner fresh(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
    return test::error_message<Error>([&] { (void)fresh.plan_requested(view, robots, r); });
  };
  EXPECT_THAT(refused({{}, {}}), testing::HasSubstr("asks for no robot"));
  EXPECT_THAT(refused({{1, 0}, {}}), testing::HasSubstr("in increasing order"));
  EXPECT_THAT(refused({{2}, {}}), testing::HasSubstr("robot 2: there are 2 robots"));
  EXPECT_THAT(refused({{0}, {{}, {{2, 2}}}}),
              testing::HasSubstr("tick 2: another robot holds (2, 2), where robot 0 starts"));
  EXPECT_THAT(refused({{0}, {{{12, 0}}}}), testing::HasSubstr("outside the 12 x 12 view"));
  EXPECT_THAT(refused({{0}, {}, -1}), testing::HasSubstr("min_steps is -1, not 0 to 64"));
}

// A planner that answers in d ticks is asked d ticks before plans end:
// a request's plans last at least its min_steps, or they would run out
// before the next came.
TEST(GlobalPlanner, PlansARequestAtLeastItsMinimumOfSteps) {
  const GlobalView view = covered_floor(
      {{7, 9}, {8, 9}, {9, 9}, {10, 9}, {11, 9}, {11, 8}, {11, 7}, {11, 6}, {11, 5}, {11, 4}});
  const std::vector<RobotState> robots{{{1, 2}, Heading::north}, {{6, 9}, Heading::north}};
  GlobalPlannerParams p = plain();
  p.drop_robots = false;
  for (const int min_steps : {0, 4, 8}) {
    SCOPED_TRACE(testing::Message() << "min_steps " << min_steps);
    GlobalPlanner gp(p, MotionModelKind::grid, 1, 1);
    const HorizonPlan plan = gp.plan_requested(view, robots, PlanRequest{{1}, {}, min_steps});
    EXPECT_GE(plan.length, std::max(2, min_steps));  // L(0) = L_min = 2
    ASSERT_EQ(plan.trajectories[1].size(), static_cast<std::size_t>(plan.length) + 1);
  }
}

TEST(GlobalPlanner, StretchesTheHorizonWhenNothingMovesOrIsCovered) {
  // A lone robot with nothing worth a move in reach: its plans are idle.
  const GlobalView view = covered_floor({{11, 11}});
  const std::vector<RobotState> robots{{{1, 2}, Heading::north}};
  GlobalPlannerParams p = plain();
  p.drop_robots = false;
  GlobalPlanner gp(p, MotionModelKind::grid, 1, 1);
  EXPECT_EQ(gp.plan(view, robots, 0).length, 2);  // L(0) = L_min
  EXPECT_EQ(gp.plan(view, robots, 0).length, 6);  // L_min + rho - 1, stalled once
  EXPECT_EQ(gp.plan(view, robots, 3).length, 5);  // progress: back to the rule
  p.stretch_when_stalled = false;
  GlobalPlanner strict(p, MotionModelKind::grid, 1, 1);
  EXPECT_EQ(strict.plan(view, robots, 0).length, 2);
  EXPECT_EQ(strict.plan(view, robots, 0).length, 5);
}

// A plan request stalls, as a horizon does, only while none of the robots
// planned moves: one robot left idle does not lengthen its team's request.
TEST(GlobalPlanner, StretchesARequestOnlyWhenNoRobotAskingHasMoved) {
  // Robot 0 has nothing worth a move in reach; robot 1 has a row to cover.
  const GlobalView view = covered_floor({{11, 0}, {7, 9}, {8, 9}, {9, 9}, {10, 9}, {11, 9}});
  const std::vector<RobotState> robots{{{1, 2}, Heading::north}, {{6, 9}, Heading::north}};
  GlobalPlannerParams p = plain();
  p.drop_robots = false;
  GlobalPlanner gp(p, MotionModelKind::grid, 1, 1);
  const PlanRequest both{{0, 1}, {}};
  const HorizonPlan first = gp.plan_requested(view, robots, both);
  EXPECT_EQ(first.length, 2);  // L(0) = L_min
  ASSERT_FALSE(first.trajectories[0].empty());
  EXPECT_EQ(first.trajectories[0].back().cell, robots[0].cell);
  EXPECT_NE(first.trajectories[1].back().cell, robots[1].cell);
  EXPECT_EQ(gp.plan_requested(view, robots, both).length, 5);  // L_min + rho - 1
  // Alone, robot 0 has stayed in its cell for two plans: two steps more.
  EXPECT_EQ(gp.plan_requested(view, robots, PlanRequest{{0}, {}}).length, 7);
}

TEST(GlobalPlanner, PaperPresetIsTableVII) {
  const GlobalPlannerParams p = preset_paper();
  EXPECT_EQ(p.lmin, 2);
  EXPECT_EQ(p.rho_cluster, 4);
  EXPECT_DOUBLE_EQ(p.rho_active, 1.5);
  EXPECT_DOUBLE_EQ(p.M, 5.0);
  EXPECT_DOUBLE_EQ(p.weights.unexplored, 0.5);
  EXPECT_DOUBLE_EQ(p.weights.visible, 0.1);
  EXPECT_DOUBLE_EQ(p.weights.covered, 0.5);
  EXPECT_DOUBLE_EQ(p.kappa, 0.5);
  EXPECT_EQ(p.guidance, "paper");
  EXPECT_FALSE(p.grow_boxes);
  EXPECT_FALSE(p.skip_idle_steps);
  EXPECT_EQ(p.max_cluster_robots, limits::kMaxClusterRobots);
}

// A lone robot's horizon is L_min + rho - 1 steps; its L_min box let it
// move L_min cells and wait the rest. Grown to the horizon, the box lets
// it use every step (docs/experiments.md).
TEST(GlobalPlanner, ALoneRobotUsesItsWholeHorizonInAGrownBox) {
  std::vector<Cell> row;
  for (int x = 2; x < 12; ++x) {
    row.push_back({x, 6});
  }
  const GlobalView view = covered_floor(row);
  const std::vector<RobotState> robots{{{1, 6}, Heading::east}};
  for (const bool grow : {true, false}) {
    SCOPED_TRACE(grow);
    GlobalPlannerParams p;
    p.grow_boxes = grow;
    p.skip_idle_steps = false;  // a team's other robots would use all L steps
    GlobalPlanner gp(p, MotionModelKind::grid, 1, 1);
    (void)gp.plan(view, robots, 0);  // L(0) = L_min
    const HorizonPlan plan = gp.plan(view, robots, 3);
    ASSERT_EQ(plan.length, p.lmin + p.rho_cluster - 1);
    ASSERT_EQ(plan.clusters.size(), 1U);
    const int reach = grow ? plan.length : p.lmin;
    EXPECT_EQ(plan.clusters[0].box.x1, robots[0].cell.x + reach);
    EXPECT_EQ(plan.trajectories[0].back().cell, (Cell{1 + reach, 6}));
  }
}

TEST(GlobalPlanner, RejectsImpossibleParameters) {
  GlobalPlannerParams p;
  p.lmin = 0;
  EXPECT_THAT(test::error_message<Error>([&] { GlobalPlanner(p, MotionModelKind::grid, 1); }),
              testing::HasSubstr("L_min 0: must be in 1..64"));
  p = {};
  p.lmin = 64;
  EXPECT_THAT(test::error_message<Error>([&] { GlobalPlanner(p, MotionModelKind::grid, 1); }),
              testing::HasSubstr("L_min 64 and rho 1: L_min + rho must be at most 64"));
  p = {};
  p.rho_cluster = 0;
  EXPECT_THAT(test::error_message<Error>([&] { GlobalPlanner(p, MotionModelKind::grid, 1); }),
              testing::HasSubstr("rho 0: must be at least 1"));
  p = {};
  p.rho_active = -1;
  EXPECT_THAT(test::error_message<Error>([&] { GlobalPlanner(p, MotionModelKind::grid, 1); }),
              testing::HasSubstr("rho_active -1: must be above 0"));
  p = {};
  p.planner = "cplex";
  EXPECT_THAT(test::error_message<Error>([&] { GlobalPlanner(p, MotionModelKind::grid, 1); }),
              testing::HasSubstr("planner 'cplex': expected bnb, z3"));
  p = {};
  p.weights.visible = std::nan("");
  EXPECT_THAT(test::error_message<Error>([&] { GlobalPlanner(p, MotionModelKind::grid, 1); }),
              testing::HasSubstr("weight w_V nan: must be a number"));
}

// Over many random partial views: plans keep robots in their boxes, on
// cells known free, still when dormant, apart from each other.
TEST(GlobalPlanner, PlansAreSafeOnRandomPartialViews) {
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const WorkspaceGrid truth =
        make_random_workspace({.width = 30, .height = 24, .obstacle_density = 0.15, .seed = seed});
    Rng rng(seed);
    std::vector<RobotState> robots;
    std::set<Cell> used;
    while (robots.size() < 10) {
      const Cell c{static_cast<int>(rng.below(30)), static_cast<int>(rng.below(24))};
      if (truth.is_free(c) && used.insert(c).second) {
        robots.push_back({c, kHeadings[rng.below(4)]});
      }
    }
    GlobalView view(30, 24);
    const RangeFinder sensor(default_range_finder(MotionModelKind::turtlebot));
    for (const RobotState& r : robots) {
      view.merge(sense_along(truth, std::span<const RobotState>(&r, 1), sensor));
    }
    GlobalPlanner gp({}, MotionModelKind::turtlebot, seed, 2);
    const MotionModel model(MotionModelKind::turtlebot);
    for (int k = 0; k < 3; ++k) {
      const HorizonPlan plan = gp.plan(view, robots, 5);
      ASSERT_EQ(plan.trajectories.size(), robots.size());
      std::set<int> seen;
      for (const ClusterAssignment& c : plan.clusters) {
        for (int r : c.robots) {
          EXPECT_TRUE(seen.insert(r).second);
          for (const RobotState& s : plan.trajectories[static_cast<std::size_t>(r)]) {
            EXPECT_TRUE(c.box.contains(s.cell));
          }
        }
        for (int r : c.dormant) {
          EXPECT_EQ(plan.trajectories[static_cast<std::size_t>(r)],
                    Trajectory(static_cast<std::size_t>(plan.length) + 1,
                               robots[static_cast<std::size_t>(r)]));
        }
      }
      EXPECT_EQ(seen.size() + plan.dropped.size(), robots.size());
      for (int t = 1; t <= plan.length; ++t) {
        std::set<Cell> swept;
        for (const Trajectory& tr : plan.trajectories) {
          const auto a = static_cast<std::size_t>(t);
          ASSERT_TRUE(model.primitive_between(tr[a - 1], tr[a]).has_value());
          if (tr[a].cell != tr[a - 1].cell) {
            EXPECT_TRUE(view.known_free(tr[a].cell));
          }
          for (const Cell& c : {tr[a - 1].cell, tr[a].cell}) {
            swept.insert(c);
          }
        }
        std::size_t expected = 0;
        for (const Trajectory& tr : plan.trajectories) {
          const auto a = static_cast<std::size_t>(t);
          expected += tr[a].cell == tr[a - 1].cell ? 1U : 2U;
        }
        EXPECT_EQ(swept.size(), expected) << "two robots share or sweep a cell";
      }
      for (std::size_t r = 0; r < robots.size(); ++r) {
        robots[r] = plan.trajectories[r].back();
        view.merge(sense_along(truth, std::span<const RobotState>(plan.trajectories[r]), sensor));
      }
    }
  }
}

// A stop requested before plan() is called cuts the cluster solves short
// (branch and bound polls it every 1024 nodes after its first dive, so a
// small search may still finish and prove its optimum): the plan still
// comes back, the full length for every robot, no cluster in error, each
// solve a limit stopped counted, and no robot leaves the floor the view
// knows as free.
void expect_whole_and_safe(const GlobalView& view, const std::vector<RobotState>& robots,
                           const HorizonPlan& plan);

// A stop token, a passed deadline or the caller's condition: the horizon is
// cut short, and still a plan for every robot that breaks no rule.
TEST(GlobalPlanner, AStoppedPlanIsStillAWholeSafePlan) {
  std::vector<Cell> visible;
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      visible.push_back({x, y});
    }
  }
  const GlobalView view = covered_floor(visible);
  std::vector<RobotState> robots;
  robots.reserve(8);
  for (int i = 0; i < 8; ++i) {
    robots.push_back({{4 + i % 4, 4 + i / 4}, Heading::north});
  }
  std::stop_source stop;
  stop.request_stop();
  HorizonLimits past = HorizonLimits::within(0.0);
  HorizonLimits refused;
  refused.stop_when = [] { return true; };
  for (const HorizonLimits& limits : {HorizonLimits(stop.get_token()), past, refused}) {
    GlobalPlanner gp(GlobalPlannerParams{}, MotionModelKind::turtlebot, 1, 1);
    expect_whole_and_safe(view, robots, gp.plan(view, robots, 0, {}, limits));
  }
}

void expect_whole_and_safe(const GlobalView& view, const std::vector<RobotState>& robots,
                           const HorizonPlan& plan) {
  ASSERT_EQ(plan.trajectories.size(), robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r) {
    ASSERT_EQ(plan.trajectories[r].size(), static_cast<std::size_t>(plan.length) + 1);
    EXPECT_EQ(plan.trajectories[r].front(), robots[r]);
    for (const RobotState& s : plan.trajectories[r]) {
      EXPECT_TRUE(view.known_free(s.cell));
    }
  }
  int limited = 0;
  for (const ClusterAssignment& c : plan.clusters) {
    EXPECT_NE(c.status, PlanStatus::error);
    EXPECT_NE(c.status, PlanStatus::infeasible);
    limited += c.status == PlanStatus::optimal ? 0 : 1;
  }
  EXPECT_EQ(plan.fallbacks, limited);
}

}  // namespace
}  // namespace rhocop
