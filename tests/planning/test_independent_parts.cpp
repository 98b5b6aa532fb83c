#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <set>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/independent_parts.hpp"

#include "test_helpers/cluster_problems.hpp"

namespace rhocop {
namespace {

using test::ExhaustivePlanner;
using test::random_problem;

constexpr double kTolerance = 1e-6;

/// The cells robot r can reach within the horizon, by a search of the
/// test's own.
std::set<Cell> reach_of(const ClusterProblem& p, std::size_t r) {
  std::set<Cell> seen{p.starts[r].cell};
  std::vector<Cell> layer{p.starts[r].cell};
  for (int d = 0; d < p.horizon; ++d) {
    std::vector<Cell> next;
    for (const Cell& c : layer) {
      for (const Cell n :
           {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
        if (p.is_allowed(n) && seen.insert(n).second) {
          next.push_back(n);
        }
      }
    }
    layer = std::move(next);
  }
  return seen;
}

ClusterProblem open_problem(MotionModelKind model, int horizon, GridRect box) {
  ClusterProblem p = ClusterProblem::empty_over(model, horizon, box.x1 + 1, box.y1 + 1, box);
  for (int y = box.y0; y <= box.y1; ++y) {
    for (int x = box.x0; x <= box.x1; ++x) {
      p.set_utility({x, y}, 1.0);
    }
  }
  return p;
}

TEST(IndependentParts, RobotsOutOfEachOthersReachArePartsOfTheirOwn) {
  ClusterProblem p = open_problem(MotionModelKind::grid, 2, {0, 0, 19, 4});
  p.starts = {{{1, 2}, Heading::north}, {{18, 2}, Heading::north}, {{6, 2}, Heading::north}};
  // Robots 0 and 2 are 5 apart: 2 + 2 moves cannot meet. 14 apart from 1.
  const auto groups = independent_groups(p);
  ASSERT_EQ(groups.size(), 3U);
  const ClusterProblem part = part_of(p, groups[1]);
  EXPECT_EQ(part.box, (GridRect{16, 0, 19, 4}));  // x 16..20, clipped to the box
  ASSERT_EQ(part.starts.size(), 1U);
  EXPECT_EQ(part.starts[0].cell, (Cell{18, 2}));
  // 4 apart: their reaches share (3, 2).
  p.starts[2].cell = {5, 2};
  EXPECT_EQ(independent_groups(p).size(), 2U);
}

TEST(IndependentParts, AWallSeparatesRobotsThatAreClose) {
  ClusterProblem p = open_problem(MotionModelKind::turtlebot, 3, {0, 0, 6, 2});
  for (int y = 0; y <= 2; ++y) {
    p.forbid({3, y});
  }
  p.starts = {{{2, 1}, Heading::east}, {{4, 1}, Heading::west}};
  EXPECT_EQ(independent_groups(p).size(), 2U);
  p.set_utility({3, 2}, 0.5);  // a door
  EXPECT_EQ(independent_groups(p).size(), 1U);
}

TEST(IndependentParts, TerminalValuesGoWithTheirRobot) {
  ClusterProblem p = open_problem(MotionModelKind::turtlebot, 1, {0, 0, 9, 0});
  p.starts = {{{0, 0}, Heading::east}, {{9, 0}, Heading::west}};
  p.set_terminal_value(1, {{8, 0}, Heading::west}, -7.0);
  const ClusterProblem part = part_of(p, {1});
  EXPECT_EQ(part.box, (GridRect{8, 0, 9, 0}));
  EXPECT_EQ(part.terminal_value(0, {{8, 0}, Heading::west}), -7.0);
  EXPECT_EQ(part.terminal_value(0, {{9, 0}, Heading::west}), 0.0);
}

TEST(IndependentParts, SolvedInPartsTheOptimumIsTheWholeProblemsOptimum) {
  const BranchAndBoundPlanner bnb;
  int split = 0;
  for (int i = 0; i < 120; ++i) {
    const auto model = i % 2 == 0 ? MotionModelKind::grid : MotionModelKind::turtlebot;
    const int horizon = 1 + i % 3;
    const ClusterProblem p = random_problem({.model = model,
                                             .robots = 2 + i % 2,
                                             .horizon = horizon,
                                             .max_side = 9,
                                             .terminal = i % 3 == 0,
                                             .mixed = i % 4 == 1,
                                             .slow = i % 5 == 2},
                                            std::uint64_t{500} + static_cast<std::uint64_t>(i));
    SCOPED_TRACE(testing::Message() << "problem " << i << " horizon " << horizon);
    const auto groups = independent_groups(p);
    // The groups partition the robots, and robots of different groups
    // share no cell they can reach.
    std::vector<std::size_t> all;
    for (const auto& g : groups) {
      all.insert(all.end(), g.begin(), g.end());
    }
    std::sort(all.begin(), all.end());
    ASSERT_EQ(all.size(), p.starts.size());
    EXPECT_TRUE(std::adjacent_find(all.begin(), all.end()) == all.end());
    for (std::size_t a = 0; a < groups.size(); ++a) {
      for (std::size_t b = a + 1; b < groups.size(); ++b) {
        for (const std::size_t ra : groups[a]) {
          for (const std::size_t rb : groups[b]) {
            const std::set<Cell> one = reach_of(p, ra);
            for (const Cell& c : reach_of(p, rb)) {
              EXPECT_FALSE(one.contains(c)) << "robots " << ra << " and " << rb;
            }
          }
        }
      }
    }
    split += groups.size() > 1 ? 1 : 0;
    const PlanResult parts = solve_in_parts(bnb, p, {});
    ASSERT_EQ(parts.status, PlanStatus::optimal) << parts.message;
    const auto problems = check_cluster_plan(p, parts.plan);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_NEAR(parts.objective, plan_objective(p, parts.plan), kTolerance);
    EXPECT_NEAR(parts.objective, ExhaustivePlanner(p, true).best(), kTolerance);
  }
  // The sweep must cut problems apart, or it would not test the cutting.
  EXPECT_GT(split, 20);
}

// A planner that finds no plan for a robot east of x = 10.
class EastIsHopeless final : public CoveragePlanner {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "test-east"; }
  [[nodiscard]] PlanResult solve(const ClusterProblem& p,
                                 const SolveLimits& limits) const override {
    if (p.starts[0].cell.x > 10) {
      PlanResult r;
      r.status = PlanStatus::infeasible;
      r.message = "nothing east";
      r.stats.nodes = 5;
      return r;
    }
    return BranchAndBoundPlanner().solve(p, limits);
  }
};

TEST(IndependentParts, APartWithoutAPlanLeavesTheWholeWithout) {
  ClusterProblem p = open_problem(MotionModelKind::grid, 2, {0, 0, 19, 2});
  p.starts = {{{1, 1}, Heading::north}, {{18, 1}, Heading::north}};
  const PlanResult r = solve_in_parts(EastIsHopeless(), p, {});
  EXPECT_EQ(r.status, PlanStatus::infeasible);
  EXPECT_EQ(r.message, "nothing east");
  EXPECT_TRUE(r.plan.empty());
  EXPECT_GE(r.stats.nodes, 5);
  EXPECT_THROW((void)part_of(p, {2}), Error);
}

}  // namespace
}  // namespace rhocop
