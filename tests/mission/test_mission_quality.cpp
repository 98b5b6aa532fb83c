// Bounds on how good a mission is, not golden counts: total horizon length
// within a stated multiple of the floor (F - R) / R, and no worse than a
// simple greedy baseline that this file computes itself, so that a quality
// regression fails a test named for it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "rhocop/core/random.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "rhocop/workspace/workspace_grid.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

/// The greedy baseline, full observability, grid moves: every step, each
/// robot in id order heads one cell along a shortest path toward the
/// nearest free cell that nobody has covered and no earlier robot has
/// claimed this step, into a cell no robot holds; a robot with no way
/// forward waits, and steps aside at random once it has waited twice.
/// Returns the steps until every free cell reachable from a
/// start is covered, or -1 after `cap` steps.
std::int64_t greedy_baseline_steps(const WorkspaceGrid& truth,
                                   const std::vector<RobotState>& starts, std::int64_t cap) {
  const auto w = static_cast<std::size_t>(truth.width());
  const std::size_t cells = w * static_cast<std::size_t>(truth.height());
  const auto at = [w](Cell c) {
    return static_cast<std::size_t>(c.y) * w + static_cast<std::size_t>(c.x);
  };
  std::vector<std::uint8_t> covered(cells, 0);
  std::vector<Cell> robots;
  for (const RobotState& s : starts) {
    robots.push_back(s.cell);
    covered[at(s.cell)] = 1;
  }
  std::int64_t left = 0;
  for (const Cell& c : reachable_free_cells(truth, robots)) {
    left += covered[at(c)] == 0 ? 1 : 0;
  }
  const std::array<Cell, 4> steps{Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}};
  std::vector<int> waited(robots.size(), 0);
  Rng rng(7);
  for (std::int64_t t = 1; t <= cap; ++t) {
    std::vector<std::uint8_t> held(cells, 0);
    std::vector<std::uint8_t> claimed(cells, 0);
    for (const Cell& r : robots) {
      held[at(r)] = 1;
    }
    for (Cell& r : robots) {
      // Breadth-first from the robot; the first step of the path is kept.
      std::vector<int> first(cells, -1);
      std::deque<Cell> queue{r};
      first[at(r)] = 4;
      std::optional<Cell> goal;
      while (!queue.empty() && !goal) {
        const Cell c = queue.front();
        queue.pop_front();
        for (int d = 0; d < 4; ++d) {
          const Cell n{c.x + steps[static_cast<std::size_t>(d)].x,
                       c.y + steps[static_cast<std::size_t>(d)].y};
          if (!truth.contains(n) || !truth.is_free(n) || first[at(n)] != -1) {
            continue;
          }
          first[at(n)] = first[at(c)] == 4 ? d : first[at(c)];
          if (covered[at(n)] == 0 && claimed[at(n)] == 0) {
            goal = n;
            break;
          }
          queue.push_back(n);
        }
      }
      const std::size_t i = static_cast<std::size_t>(&r - robots.data());
      Cell next = r;
      if (goal) {
        claimed[at(*goal)] = 1;
        const Cell step = steps[static_cast<std::size_t>(first[at(*goal)])];
        next = {r.x + step.x, r.y + step.y};
      }
      if (!goal || held[at(next)] != 0) {
        // Nothing to head for, or someone in the way: wait, and after two
        // waits in a row step aside at random, so that robots meeting head
        // on in a corridor do not wait for each other for ever.
        if (++waited[i] <= 2) {
          continue;
        }
        const Cell aside = steps[rng.below(4)];
        next = {r.x + aside.x, r.y + aside.y};
        if (!truth.contains(next) || !truth.is_free(next) || held[at(next)] != 0) {
          continue;
        }
      }
      waited[i] = 0;
      held[at(r)] = 0;
      held[at(next)] = 1;
      r = next;
      if (covered[at(r)] == 0) {
        covered[at(r)] = 1;
        --left;
      }
    }
    if (left == 0) {
      return t;
    }
  }
  return -1;
}

struct QualityCase {
  const char* map;
  int robots;
  friend void PrintTo(const QualityCase& c, std::ostream* os) {
    *os << c.map << " with " << c.robots << " robots";
  }
};

class MissionQuality : public testing::TestWithParam<QualityCase> {};

// Measured 2026-12-15 (ideal mode, grid moves, seeds 1-3): rhocop needs
// 0.71-0.99 of the baseline's steps on four of the maps and 0.73-1.09 on
// maze-32-32-4 (the baseline wins two seeds of three there), and 1.2-2.1
// times the floor. So the bounds: over the three seeds no more steps than
// the baseline in all, no seed above 1.15 of it, none above 2.5 times the
// floor; a planner that lost to the baseline, or took twice today's
// steps, fails.
TEST_P(MissionQuality, NoWorseThanTheGreedyBaselineAndWithinAMultipleOfTheFloor) {
  const QualityCase& c = GetParam();
  const WorkspaceGrid truth =
      load_workspace(test::data_file(std::string("maps/movingai/") + c.map)).grid;
  double ours = 0.0;
  double greedy = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    const auto starts = place_robots(truth, c.robots, seed);
    MissionParams params;
    params.mode = MissionMode::ideal;
    params.motion = MotionModelKind::grid;
    params.seed = seed;
    params.threads = 2;
    const MissionRecord record = run_mission(truth, c.map, starts, params);
    ASSERT_TRUE(record.metrics.complete) << record.stop_reason;
    const auto thl = static_cast<double>(record.metrics.total_horizon_length);
    const double floor =
        static_cast<double>(record.metrics.reachable_free_cells - c.robots) / c.robots;
    const std::int64_t baseline =
        greedy_baseline_steps(truth, starts, static_cast<std::int64_t>(100 * floor));
    ASSERT_GT(baseline, 0) << "the baseline stalled";
    EXPECT_LE(thl, 1.15 * static_cast<double>(baseline))
        << "THL " << thl << ", the greedy baseline " << baseline;
    EXPECT_LE(thl, 2.5 * floor) << "THL " << thl << ", floor " << floor;
    ours += thl;
    greedy += static_cast<double>(baseline);
  }
  EXPECT_LE(ours, greedy) << "over three seeds, worse than the greedy baseline";
}

INSTANTIATE_TEST_SUITE_P(SmallMaps, MissionQuality,
                         testing::Values(QualityCase{"empty-16-16.map", 4},
                                         QualityCase{"empty-32-32.map", 8},
                                         QualityCase{"room-32-32-4.map", 8},
                                         QualityCase{"maze-32-32-4.map", 8},
                                         QualityCase{"random-32-32-10.map", 8}),
                         [](const testing::TestParamInfo<QualityCase>& param) {
                           std::string name = param.param.map;
                           name = name.substr(0, name.find('.'));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name + "_R" + std::to_string(param.param.robots);
                         });

// A fleet that leaves a depot in a corner: 24 robots packed in the 6 x 4
// cells of an empty map's corner, all facing south. The robots at the back
// have no share of their own (their way out runs through others' cells)
// and wait to be sent to help; with the helpers sent a few at a time, the
// first to set out took every round of every horizon, and robots at the
// back stood 48 steps with three quarters of the map still to cover
// (docs/experiments.md, thirty-second session; 6 steps now). So: no robot
// stands still for more than 24 steps while a quarter of the map is left.
TEST(MissionQuality, ACrowdInACornerSetsOutInsteadOfStanding) {
  const WorkspaceGrid truth = load_workspace(test::data_file("maps/movingai/empty-32-32.map")).grid;
  std::vector<RobotState> starts;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      starts.push_back({{x, y}, Heading::south});
    }
  }
  MissionParams params;
  params.threads = 2;
  const MissionRecord record = run_mission(truth, "empty-32-32.map", starts, params);
  ASSERT_TRUE(record.metrics.complete) << record.stop_reason;
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
  const auto free = static_cast<std::size_t>(record.metrics.reachable_free_cells);
  std::set<Cell> covered;
  for (const RobotState& s : starts) {
    covered.insert(s.cell);
  }
  std::vector<int> standing(starts.size(), 0);
  int longest = 0;
  const std::size_t steps = record.trajectories.front().size() - 1;
  for (std::size_t t = 0; t < steps && 4 * covered.size() < 3 * free; ++t) {
    for (std::size_t r = 0; r < starts.size(); ++r) {
      const RobotState& now = record.trajectories[r][t];
      const RobotState& next = record.trajectories[r][t + 1];
      standing[r] = now == next ? standing[r] + 1 : 0;
      longest = std::max(longest, standing[r]);
    }
    for (std::size_t r = 0; r < starts.size(); ++r) {
      covered.insert(record.trajectories[r][t + 1].cell);
    }
  }
  EXPECT_LE(longest, 24) << "a robot stood " << longest << " steps with work left";
}

/// A crowd in a shape one cell wide, and the most steps it may take.
struct Crowd {
  std::string name;
  std::vector<std::string> rows;
  std::vector<RobotState> starts;
  std::int64_t most_steps;
};

std::vector<Crowd> narrow_crowds() {
  std::vector<Crowd> crowds;
  {
    // A comb: 20 teeth 19 cells long off a spine, a robot on each spine
    // cell facing west. Each tooth is one robot's turn and 19 steps.
    std::vector<std::string> rows(22, std::string(41, '@'));
    Crowd c{"comb", {}, {}, 40};
    for (int x = 1; x < 40; ++x) {
      rows[1][static_cast<std::size_t>(x)] = '.';
      c.starts.push_back({{x, 1}, Heading::west});
    }
    for (int x = 1; x < 40; x += 2) {
      for (int y = 2; y < 21; ++y) {
        rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '.';
      }
    }
    c.rows = rows;
    crowds.push_back(c);
  }
  {
    // Two 5 x 7 rooms joined by a corridor one cell wide, packed with 32
    // robots facing west: the ones at the ends go in, the rest wait or
    // turn; none may stand the corridor's length over.
    std::vector<std::string> rows(9, std::string(44, '@'));
    Crowd c{"dumbbell", {}, {}, 64};
    for (std::size_t y = 1; y < 8; ++y) {
      for (std::size_t x = 1; x < 6; ++x) {
        rows[y][x] = '.';
        rows[y][x + 37] = '.';
      }
    }
    for (int x = 6; x < 38; ++x) {
      rows[4][static_cast<std::size_t>(x)] = '.';
      c.starts.push_back({{x, 4}, Heading::west});
    }
    c.rows = rows;
    crowds.push_back(c);
  }
  {
    // A ring corridor of 68 cells holding 60 robots, all facing one way
    // round it.
    std::vector<std::string> rows(20, std::string(20, '@'));
    Crowd c{"ring", {}, {}, 20};
    for (int i = 1; i < 19; ++i) {
      rows[1][static_cast<std::size_t>(i)] = '.';
      rows[18][static_cast<std::size_t>(i)] = '.';
      rows[static_cast<std::size_t>(i)][1] = '.';
      rows[static_cast<std::size_t>(i)][18] = '.';
    }
    for (int x = 1; x < 18 && c.starts.size() < 60; ++x) {
      c.starts.push_back({{x, 1}, Heading::east});
      c.starts.push_back({{x + 1, 18}, Heading::west});
    }
    for (int y = 2; y < 18 && c.starts.size() < 60; ++y) {
      c.starts.push_back({{18, y}, Heading::south});
      c.starts.push_back({{1, y + 1}, Heading::north});
    }
    c.rows = rows;
    crowds.push_back(c);
  }
  return crowds;
}

// Crowds in shapes one cell wide, where robots stand in each other's way:
// the mission completes, validly, in a bounded number of steps (today the
// comb takes 20, the corridor 21 and the ring 3), never deadlocked or
// pacing.
TEST(MissionQuality, CrowdsInNarrowShapesFinish) {
  for (const Crowd& crowd : narrow_crowds()) {
    const WorkspaceGrid truth = WorkspaceGrid::from_rows(crowd.rows);
    MissionParams params;
    params.threads = 2;
    params.stall_horizons = 50;
    const MissionRecord record = run_mission(truth, crowd.name, crowd.starts, params);
    ASSERT_TRUE(record.metrics.complete) << crowd.name << ": " << record.stop_reason;
    EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty()) << crowd.name;
    EXPECT_LE(record.metrics.total_horizon_length, crowd.most_steps) << crowd.name;
  }
}

}  // namespace
}  // namespace rhocop
