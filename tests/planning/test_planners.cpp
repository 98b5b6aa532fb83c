#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include <chrono>
#include <ostream>
#include <thread>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/z3_planner.hpp"

#include "test_helpers/cluster_problems.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

using test::ExhaustivePlanner;
using test::random_problem;

constexpr double kTolerance = 1e-6;

/// Every result that leaves a planner, whatever its status: a valid plan
/// (the all-wait plan at worst) whose objective is the plan's value.
void expect_safe(const ClusterProblem& p, const PlanResult& r) {
  ASSERT_FALSE(r.plan.empty()) << plan_status_name(r.status) << ": " << r.message;
  const auto problems = check_cluster_plan(p, r.plan);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_NEAR(r.objective, plan_objective(p, r.plan), kTolerance);
  EXPECT_GE(r.objective, plan_objective(p, all_wait_plan(p)) - kTolerance);
}

/// A result with a plan of the planner's own (optimal or feasible), safe.
void expect_valid(const ClusterProblem& p, const PlanResult& r) {
  ASSERT_TRUE(static_cast<bool>(r)) << plan_status_name(r.status) << ": " << r.message;
  expect_safe(p, r);
}

struct Sweep {
  MotionModelKind model;
  int robots;
  int max_horizon;
  int max_side;
  int problems;
  bool terminal = false;
  bool mixed = false;     ///< each robot turtlebot or grid at random
  bool slow = false;      ///< primitives of 1 to 3 ticks (robot_durations)
  bool reserved = false;  ///< cells reserved by robots outside the problem
  friend void PrintTo(const Sweep& s, std::ostream* os) {
    *os << (s.mixed ? "mixed" : motion_model_name(s.model)) << (s.slow ? " in ticks" : "")
        << (s.reserved ? " with reservations" : "") << ", " << s.robots
        << " robots, L <= " << s.max_horizon << ", side <= " << s.max_side << ", " << s.problems
        << " problems" << (s.terminal ? ", terminal values" : "");
  }
};

class AgainstExhaustive : public testing::TestWithParam<Sweep> {};

TEST_P(AgainstExhaustive, BothPlannersFindTheOptimum) {
  const Sweep& sweep = GetParam();
  const BranchAndBoundPlanner bnb;
  const Z3Planner z3;
  int binding = 0;
  for (int i = 0; i < sweep.problems; ++i) {
    const int horizon = 1 + i % sweep.max_horizon;
    const int seed = 1000 * sweep.robots + 100 * horizon + i;
    const ClusterProblem p = random_problem({.model = sweep.model,
                                             .robots = sweep.robots,
                                             .horizon = horizon,
                                             .max_side = sweep.max_side,
                                             .terminal = sweep.terminal,
                                             .mixed = sweep.mixed,
                                             .slow = sweep.slow,
                                             .reserved = sweep.reserved},
                                            static_cast<std::uint64_t>(seed));
    SCOPED_TRACE(testing::Message()
                 << "problem " << i << " horizon " << horizon << " robots " << p.starts.size());
    const double optimum = ExhaustivePlanner(p, true).best();
    if (ExhaustivePlanner(p, false).best() > optimum + kTolerance) {
      ++binding;
    }
    const PlanResult by_bnb = bnb.solve(p, {});
    expect_valid(p, by_bnb);
    EXPECT_EQ(by_bnb.status, PlanStatus::optimal);
    EXPECT_NEAR(by_bnb.objective, optimum, kTolerance);
    const PlanResult by_z3 = z3.solve(p, {});
    expect_valid(p, by_z3);
    EXPECT_EQ(by_z3.status, PlanStatus::optimal);
    EXPECT_NEAR(by_z3.objective, optimum, kTolerance);
  }
  if (sweep.robots > 1 || sweep.reserved) {
    // The collision rule must decide some of these problems, or the sweep
    // would not test it.
    EXPECT_GT(binding, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    RandomProblems, AgainstExhaustive,
    testing::Values(
        Sweep{MotionModelKind::grid, 1, 5, 5, 60}, Sweep{MotionModelKind::turtlebot, 1, 5, 5, 60},
        Sweep{MotionModelKind::grid, 2, 4, 4, 80}, Sweep{MotionModelKind::turtlebot, 2, 5, 3, 80},
        Sweep{MotionModelKind::grid, 3, 3, 4, 60}, Sweep{MotionModelKind::turtlebot, 3, 3, 3, 60},
        Sweep{MotionModelKind::grid, 2, 4, 4, 60, true},
        Sweep{MotionModelKind::turtlebot, 1, 5, 5, 60, true},
        Sweep{MotionModelKind::turtlebot, 2, 4, 3, 60, true},
        Sweep{MotionModelKind::grid, 2, 4, 3, 60, true, true},
        Sweep{MotionModelKind::grid, 3, 3, 3, 60, false, true},
        Sweep{MotionModelKind::grid, 2, 4, 4, 60, false, false, true},
        Sweep{MotionModelKind::turtlebot, 2, 6, 3, 60, true, false, true},
        Sweep{MotionModelKind::grid, 3, 4, 3, 60, true, true, true},
        Sweep{MotionModelKind::turtlebot, 1, 5, 4, 60, false, false, false, true},
        Sweep{MotionModelKind::grid, 2, 4, 4, 60, true, false, false, true},
        Sweep{MotionModelKind::grid, 2, 5, 3, 60, true, true, true, true}),
    [](const testing::TestParamInfo<Sweep>& param) {
      return std::string(param.param.mixed ? "mixed" : motion_model_name(param.param.model)) +
             (param.param.slow ? "_in_ticks" : "") + (param.param.reserved ? "_reserved" : "") +
             "_" + std::to_string(param.param.robots) + "_robots" +
             (param.param.terminal ? "_terminal" : "");
    });

/// A corridor one cell wide: robot 0 at x = 0 and robot 1 at x = 1, under
/// the grid model, with a prize at the far end.
ClusterProblem one_lane(int length, int horizon) {
  ClusterProblem p =
      ClusterProblem::empty_over(MotionModelKind::grid, horizon, length, 1, {0, 0, length - 1, 0});
  for (int x = 0; x < length; ++x) {
    p.set_utility({x, 0}, 1.0);
  }
  p.starts = {{{0, 0}, Heading::east}, {{1, 0}, Heading::east}};
  p.costs = {.move = 0.1, .rotate = 0.1, .wait = 0.0};
  return p;
}

TEST(Planners, OneLaneCorridorWithoutFollowing) {
  // Robot 1 reaches x = 2 and 3 in two steps; robot 0 may not follow it
  // into x = 1 in the same step, and later x = 1, a start, earns nothing.
  const ClusterProblem p = one_lane(5, 2);
  for (const auto& planner : {make_planner("bnb"), make_planner("z3")}) {
    const PlanResult r = planner->solve(p, {});
    expect_valid(p, r);
    EXPECT_NEAR(r.objective, ExhaustivePlanner(p, true).best(), kTolerance) << planner->name();
    EXPECT_NEAR(r.objective, 1.8, kTolerance) << planner->name();
    EXPECT_EQ(r.plan[0][1].cell, (Cell{0, 0})) << planner->name();
  }
}

TEST(Planners, NoSwapAndNoSharedCell) {
  // Two robots facing each other across one free cell worth 5: only one of
  // them may take it, and they may not swap through each other.
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::grid, 2, 3, 1, {0, 0, 2, 0});
  p.set_utility({1, 0}, 5.0);
  p.starts = {{{0, 0}, Heading::east}, {{2, 0}, Heading::west}};
  p.costs = {.move = 1.0, .rotate = 1.0, .wait = 0.0};
  for (const auto& planner : {make_planner("bnb"), make_planner("z3")}) {
    const PlanResult r = planner->solve(p, {});
    expect_valid(p, r);
    EXPECT_NEAR(r.objective, 4.0, kTolerance) << planner->name();
  }
}

TEST(Planners, StayInsideTheBoxAndOffForbiddenCells) {
  // A rich cell outside the box and a rich forbidden cell are never used.
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::turtlebot, 4, 8, 8, {2, 2, 5, 5});
  for (int y = 2; y <= 5; ++y) {
    for (int x = 2; x <= 5; ++x) {
      p.set_utility({x, y}, 0.5);
    }
  }
  p.forbid({4, 3});
  p.starts = {{{3, 3}, Heading::east}, {{2, 5}, Heading::north}};
  for (const auto& planner : {make_planner("bnb"), make_planner("z3")}) {
    const PlanResult r = planner->solve(p, {});
    expect_valid(p, r);
    for (const Trajectory& t : r.plan) {
      for (const RobotState& s : t) {
        EXPECT_TRUE(p.box.contains(s.cell));
        EXPECT_NE(s.cell, (Cell{4, 3}));
      }
    }
    EXPECT_NEAR(r.objective, ExhaustivePlanner(p, true).best(), kTolerance);
  }
}

/// A cluster too large to solve exactly in a moment.
ClusterProblem large_cluster() {
  test::RandomProblemParams params{
      .model = MotionModelKind::turtlebot, .robots = 6, .horizon = 8, .max_side = 12};
  ClusterProblem p = random_problem(params, 77);
  p.box = {0, 0, 11, 11};
  ClusterProblem big = ClusterProblem::empty_over(params.model, params.horizon, 14, 14, p.box);
  Rng rng(5);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      big.set_utility({x, y}, 0.5 + static_cast<double>(rng.below(5)));
    }
  }
  for (int r = 0; r < 6; ++r) {
    big.starts.push_back({{3 + r, 4 + r % 2}, kHeadings[static_cast<std::size_t>(r % 4)]});
  }
  return big;
}

/// A limit ended the search: the best plan found (feasible), or none and
/// the all-wait plan (timeout); never a claim of optimality or an error.
void expect_stopped_by_a_limit(const PlanResult& r) {
  EXPECT_TRUE(r.status == PlanStatus::feasible || r.status == PlanStatus::timeout)
      << plan_status_name(r.status) << ": " << r.message;
  EXPECT_EQ(r.stats.fell_back, r.status == PlanStatus::timeout) << r.message;
  EXPECT_FALSE(r.message.empty());
}

TEST(Planners, ResourceLimitGivesASafeFeasiblePlan) {
  const ClusterProblem p = large_cluster();
  SolveLimits limits;
  limits.resource_limit = 2000;
  const PlanResult by_bnb = BranchAndBoundPlanner().solve(p, limits);
  expect_valid(p, by_bnb);
  EXPECT_EQ(by_bnb.status, PlanStatus::feasible);
  EXPECT_LE(by_bnb.stats.nodes, 2001);
  // The node budget is deterministic: the same budget, the same plan.
  EXPECT_EQ(BranchAndBoundPlanner().solve(p, limits).plan, by_bnb.plan);
  // How far 20000 rlimit units take Z3 changes between its releases: a
  // limit stopped it, with a plan in hand, its own or (without a model)
  // branch and bound's greedy first dive.
  limits.resource_limit = 20000;
  const PlanResult by_z3 = Z3Planner().solve(p, limits);
  expect_safe(p, by_z3);
  expect_stopped_by_a_limit(by_z3);
  EXPECT_EQ(by_z3.status, PlanStatus::feasible) << by_z3.message;
  // Z3 itself says only "unknown": the message names the limit that ran out.
  EXPECT_THAT(by_z3.message, testing::AnyOf(testing::HasSubstr("resource limit of 20000 rlimit"),
                                            testing::HasSubstr("while the Z3 encoding was built")));
}

// Z3 stopped before it had any model: the plan is branch and bound's
// greedy first dive, which covers cells, not the all-wait plan, which
// under such a budget would hold a mission's robots still for good.
TEST(Planners, Z3WithoutAModelTakesTheGreedyPlanNotTheAllWaitPlan) {
  const ClusterProblem p = large_cluster();
  SolveLimits limits;
  limits.resource_limit = 1;
  const PlanResult r = Z3Planner().solve(p, limits);
  expect_valid(p, r);
  EXPECT_EQ(r.status, PlanStatus::feasible) << r.message;
  EXPECT_FALSE(r.stats.fell_back);
  EXPECT_THAT(r.message, testing::HasSubstr("branch and bound's greedy first dive"));
  EXPECT_GT(r.objective, plan_objective(p, all_wait_plan(p)) + kTolerance);
  EXPECT_EQ(r.plan, BranchAndBoundPlanner().solve(p, limits).plan);
}

TEST(Planners, PassedDeadlineOrStopGivesTheAllWaitPlanAtWorst) {
  const ClusterProblem p = large_cluster();
  SolveLimits past;
  past.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  std::stop_source stop;
  stop.request_stop();
  SolveLimits stopped;
  stopped.stop = stop.get_token();
  for (const auto& planner : {make_planner("bnb"), make_planner("z3")}) {
    for (const SolveLimits* limits : {&past, &stopped}) {
      const PlanResult r = planner->solve(p, *limits);
      expect_safe(p, r);
      expect_stopped_by_a_limit(r);
      EXPECT_LT(r.stats.solve_time_s, 5.0) << planner->name();
    }
  }
}

// The caller's own termination condition, polled during the search, stops
// a search that has no other bound: here it says stop on its second poll.
TEST(Planners, TheCallersStopConditionEndsAnUnboundedSearch) {
  const ClusterProblem p = large_cluster();
  for (const auto& planner : {make_planner("bnb"), make_planner("z3")}) {
    SCOPED_TRACE(planner->name());
    std::atomic<int> polls{0};
    SolveLimits limits;
    limits.resource_limit.reset();  // nothing but the condition stops it
    limits.stop_when = [&] { return ++polls >= 2; };
    const PlanResult r = planner->solve(p, limits);
    expect_safe(p, r);
    expect_stopped_by_a_limit(r);
    EXPECT_GE(polls.load(), 2);
  }
}

// One planner object serves clusters on many threads (CoveragePlanner's
// promise, and what GlobalPlanner does): solves side by side give what they
// give one at a time. Under ThreadSanitizer this is the test of it.
TEST(Planners, OnePlannerSolvesOnManyThreadsAtOnceAsItDoesAlone) {
  std::vector<ClusterProblem> problems;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    problems.push_back(random_problem(
        {.model = MotionModelKind::turtlebot, .robots = 3, .horizon = 3, .max_side = 5}, seed));
  }
  for (const auto& planner : {make_planner("bnb"), make_planner("z3")}) {
    std::vector<PlanResult> alone;
    alone.reserve(problems.size());
    for (const ClusterProblem& p : problems) {
      alone.push_back(planner->solve(p, SolveLimits{}));
    }
    std::vector<PlanResult> together(problems.size());
    {
      std::vector<std::jthread> threads;
      for (std::size_t t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
          for (std::size_t i = t; i < problems.size(); i += 4) {
            together[i] = planner->solve(problems[i], SolveLimits{});
          }
        });
      }
    }
    for (std::size_t i = 0; i < problems.size(); ++i) {
      SCOPED_TRACE(testing::Message() << planner->name() << " problem " << i);
      expect_valid(problems[i], together[i]);
      EXPECT_EQ(together[i].status, alone[i].status);
      EXPECT_NEAR(together[i].objective, alone[i].objective, kTolerance);
    }
  }
}

TEST(Planners, Z3RefusesAnEncodingTooLargeWithTheAllWaitPlan) {
  // 200 turtlebots over 16 steps in a 256 x 256 box: within the problem's
  // limit, some 2.4 million state variables for the Z3 encoding.
  ClusterProblem p =
      ClusterProblem::empty_over(MotionModelKind::turtlebot, 16, 256, 256, {0, 0, 255, 255});
  for (int r = 0; r < 200; ++r) {
    p.starts.push_back({{(r % 100) * 2 + 20, 100 + 40 * (r / 100)}, Heading::north});
  }
  const PlanResult r = Z3Planner().solve(p, {});
  EXPECT_EQ(r.status, PlanStatus::error);
  EXPECT_NE(r.message.find("limit"), std::string::npos) << r.message;
  EXPECT_TRUE(r.stats.fell_back);
  EXPECT_TRUE(check_cluster_plan(p, r.plan).empty());
}

// Below what a fresh context needs, Z3 crashes instead of reporting its
// memory bound: such a bound is refused up front.
TEST(Planners, Z3RefusesAMemoryBoundTooSmallToStart) {
  EXPECT_THAT(test::error_message<Error>([&] { Z3Planner({.memory_limit_mib = 8}); }),
              testing::HasSubstr("Z3 memory limit 8 MiB: must be 0 (none) or at least 64 MiB"));
  EXPECT_NO_THROW(Z3Planner({.memory_limit_mib = 0}));
  EXPECT_NO_THROW(Z3Planner({.memory_limit_mib = kMinZ3MemoryMib}));
  EXPECT_NO_THROW(Z3Planner{});  // and back to the default bound for the tests that follow
}

// Z3 replaces an engine it does not know by maxres and warns on stderr,
// where a library's host does not look: the planner refuses it up front.
TEST(Planners, Z3RefusesAMaxSatEngineItDoesNotKnow) {
  EXPECT_THAT(test::error_message<Error>([&] { Z3Planner({.maxsat_engine = "core_maxsat"}); }),
              testing::HasSubstr("Z3 MaxSAT engine 'core_maxsat': must be one of wmax, maxres"));
  for (const char* engine : {"wmax", "maxres", "pd-maxres", "sortmax"}) {
    EXPECT_NO_THROW(Z3Planner({.maxsat_engine = engine})) << engine;
  }
}

TEST(Planners, FactoryKnowsTheNames) {
  // rhocop's own; the test program registers planners of its own after them
  const auto names = planner_names();
  ASSERT_GE(names.size(), 2U);
  for (const std::string_view name : {"bnb", "z3"}) {
    EXPECT_EQ(make_planner(name)->name(), name);
    EXPECT_EQ(std::count(names.begin(), names.end(), name), 1);
  }
  EXPECT_THAT(test::error_message<Error>([&] { (void)make_planner("cplex"); }),
              testing::HasSubstr("unknown planner 'cplex'"));
  EXPECT_THAT(test::error_message<Error>(
                  [&] { (void)BranchAndBoundPlanner().solve(ClusterProblem{}, {}); }),
              testing::HasSubstr("is not a non-empty part of the 1 x 1 map"));
}

}  // namespace
}  // namespace rhocop
