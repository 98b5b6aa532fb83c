#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <set>

#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/global/guidance.hpp"
#include "rhocop/global/work_shares.hpp"

#include "test_helpers/errors.hpp"
#include "test_helpers/views.hpp"

namespace rhocop {
namespace {

using test::view_of;

/// How many work cells robot r's share holds.
std::int64_t work_of(const WorkShares& s, std::size_t r) {
  return static_cast<std::int64_t>(s.cells[r].size());
}

GridArray<std::uint8_t> none_blocked(const GlobalView& v) {
  return GridArray<std::uint8_t>::Zero(v.height(), v.width());
}

/// The cells of robot r's share are 4-connected and hold its own cell.
void expect_connected(const WorkShares& s, int r, Cell own) {
  ASSERT_EQ(s.owner(own.y, own.x), r);
  std::set<std::pair<int, int>> seen{{own.x, own.y}};
  std::deque<Cell> todo{own};
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      if (n.x >= 0 && n.y >= 0 && n.x < s.owner.cols() && n.y < s.owner.rows() &&
          s.owner(n.y, n.x) == r && seen.insert({n.x, n.y}).second) {
        todo.push_back(n);
      }
    }
  }
  std::int64_t owned = (s.owner == r).count();
  EXPECT_EQ(static_cast<std::int64_t>(seen.size()), owned) << "robot " << r;
}

TEST(WorkShares, WorkIsWhatIsNotCoveredAndNotAnObstacle) {
  const GlobalView v = view_of({"cv@?"});
  EXPECT_FALSE(is_work(v, {0, 0}));
  EXPECT_TRUE(is_work(v, {1, 0}));
  EXPECT_FALSE(is_work(v, {2, 0}));
  EXPECT_TRUE(is_work(v, {3, 0}));
  EXPECT_FALSE(is_passable(v, none_blocked(v), {2, 0}));
  EXPECT_TRUE(is_passable(v, none_blocked(v), {3, 0}));
  GridArray<std::uint8_t> blocked = none_blocked(v);
  blocked(0, 1) = 1;
  EXPECT_FALSE(is_passable(v, blocked, {1, 0}));
}

TEST(WorkShares, ACorridorSplitsBetweenItsEnds) {
  const GlobalView v = view_of({"vvvvvvvvvv"});
  const std::vector<RobotState> robots{{{0, 0}, Heading::east}, {{9, 0}, Heading::west}};
  const std::vector<std::uint8_t> all{1, 1};
  const std::vector<double> bias{0.0, 0.0};
  const WorkShares s = partition_work(v, robots, all, none_blocked(v), MotionModelKind::grid, bias);
  EXPECT_EQ(work_of(s, 0), 5);
  EXPECT_EQ(work_of(s, 1), 5);
  EXPECT_EQ(s.nearest[0], 0);
  for (int x = 0; x < 10; ++x) {
    EXPECT_EQ(s.owner(0, x), x < 5 ? 0 : 1) << x;
  }
  // A bias of two steps moves the border toward robot 0.
  const std::vector<double> biased{2.0, 0.0};
  const WorkShares t =
      partition_work(v, robots, all, none_blocked(v), MotionModelKind::grid, biased);
  EXPECT_EQ(work_of(t, 0), 4);  // x = 3: 2 + 3 against 6
  EXPECT_EQ(work_of(t, 1), 6);
}

TEST(WorkShares, ASlowRobotsShareEndsWhereAFastOneGetsSooner) {
  // Robot 1 takes two ticks a step: the cells go to whoever is there first
  // in time, so the border sits a third of the way from robot 1.
  const GlobalView v = view_of({"vvvvvvvvvvvv"});
  const std::vector<RobotState> robots{{{0, 0}, Heading::east}, {{11, 0}, Heading::west}};
  const std::vector<std::uint8_t> all{1, 1};
  const std::vector<MotionModelKind> grid(2, MotionModelKind::grid);
  const std::vector<double> bias{0.0, 0.0};
  const std::vector<double> pace{1.0, 2.0};
  const WorkShares s = partition_work(v, robots, all, none_blocked(v), grid, bias, pace);
  // x = k: k ticks for robot 0, 2 (11 - k) for robot 1; x = 7: 7 against 8.
  EXPECT_EQ(work_of(s, 0), 8);
  EXPECT_EQ(work_of(s, 1), 4);
  EXPECT_EQ(s.owner(0, 7), 0);
  EXPECT_EQ(s.owner(0, 8), 1);
  EXPECT_EQ(s.nearest[1], 0);  // its own cell is work
  // From a covered cell the way to the nearest work is counted in steps,
  // not ticks: share_load multiplies it by the pace.
  const GlobalView swept = view_of({"vvvvvvvvvvvc"});
  const WorkShares from_covered =
      partition_work(swept, robots, all, none_blocked(swept), grid, bias, pace);
  EXPECT_EQ(from_covered.nearest[1], 1);
  const auto cells = static_cast<double>(from_covered.cells[1].size());
  EXPECT_GT(cells, 0.0);
  EXPECT_DOUBLE_EQ(share_load(from_covered, 1, pace), pace[1] * (cells + 1.0));
  EXPECT_DOUBLE_EQ(share_load(from_covered, 1, {}), cells + 1.0);
  // One pace each is the partition in steps.
  const std::vector<double> even{1.0, 1.0};
  EXPECT_EQ(work_of(partition_work(v, robots, all, none_blocked(v), grid, bias, even), 0), 6);
  const std::vector<double> one{1.0};
  EXPECT_THAT(test::error_message<Error>(
                  [&] { (void)partition_work(v, robots, all, none_blocked(v), grid, bias, one); }),
              testing::HasSubstr("1 paces for 2 robots"));
  const std::vector<double> stopped{1.0, 0.0};
  EXPECT_THAT(test::error_message<Error>([&] {
                (void)partition_work(v, robots, all, none_blocked(v), grid, bias, stopped);
              }),
              testing::HasSubstr("a pace of 0 ticks a step"));
}

TEST(WorkShares, TurnsCountAsSteps) {
  // Robot 0 faces away from the cells between them: it turns round first.
  const GlobalView v = view_of({"vvvvvvv"});
  const std::vector<RobotState> robots{{{0, 0}, Heading::west}, {{6, 0}, Heading::west}};
  const std::vector<std::uint8_t> all{1, 1};
  const WorkShares s = partition_work(v, robots, all, none_blocked(v), MotionModelKind::turtlebot,
                                      std::vector<double>{0.0, 0.0});
  // Robot 0 reaches x = k in k + 2 steps, robot 1 in 6 - k.
  EXPECT_EQ(work_of(s, 0), 3);  // x = 0, 1, 2 (x = 2: 4 against 4, the lower id)
  EXPECT_EQ(s.owner(0, 2), 0);
  EXPECT_EQ(s.owner(0, 3), 1);
}

TEST(WorkShares, SharesAreConnectedAndSkipObstaclesAndTheInoperational) {
  const GlobalView v = view_of({
      "vvvv@vvvv",
      "vv@v@v@vv",
      "vvvvvvvv?",
      "v@@@@@vvv",
      "vvvvvvvvv",
  });
  const std::vector<RobotState> robots{{{0, 0}, Heading::south},
                                       {{8, 0}, Heading::south},
                                       {{0, 4}, Heading::east},
                                       {{8, 4}, Heading::north}};
  const std::vector<std::uint8_t> operational{1, 1, 1, 0};
  const WorkShares s = partition_work(v, robots, operational, none_blocked(v),
                                      MotionModelKind::turtlebot, std::vector<double>(4, 0.0));
  for (int r = 0; r < 3; ++r) {
    expect_connected(s, r, robots[static_cast<std::size_t>(r)].cell);
  }
  EXPECT_EQ(work_of(s, 3), 0);
  std::int64_t work = 0;
  std::int64_t owned_work = 0;
  for (int y = 0; y < v.height(); ++y) {
    for (int x = 0; x < v.width(); ++x) {
      if (v.knowledge({x, y}) == Knowledge::obstacle) {
        EXPECT_EQ(s.owner(y, x), -1);
      }
      if (is_work(v, {x, y})) {
        ++work;
        owned_work += s.owner(y, x) >= 0 ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(owned_work, work);  // every cell is reachable here
  EXPECT_EQ(work_of(s, 0) + work_of(s, 1) + work_of(s, 2), work);
}

TEST(WorkShares, BalancingEvensOutTheShares) {
  // Two robots far apart in a long room: unbiased, the one nearer the
  // middle takes most of it.
  std::vector<std::string> rows(6, std::string(24, 'v'));
  const GlobalView v = view_of(rows);
  const std::vector<RobotState> robots{{{0, 1}, Heading::east}, {{9, 4}, Heading::east}};
  const std::vector<std::uint8_t> all{1, 1};
  std::vector<double> bias{0.0, 0.0};
  const auto spread = [&] {
    const WorkShares s =
        partition_work(v, robots, all, none_blocked(v), MotionModelKind::turtlebot, bias);
    return std::abs(work_of(s, 0) - work_of(s, 1));
  };
  const std::int64_t before = spread();
  for (int round = 0; round < 30; ++round) {
    balance_biases(
        partition_work(v, robots, all, none_blocked(v), MotionModelKind::turtlebot, bias), all, {},
        {}, bias, 60.0, 4.0);
  }
  EXPECT_GT(before, 50);
  EXPECT_LT(spread(), before / 3);
  // With almost nothing left, the biases fade instead.
  const GlobalView done = view_of({"cccccv"});
  const std::vector<RobotState> two{{{0, 0}, Heading::east}, {{4, 0}, Heading::east}};
  std::vector<double> faded{8.0, -8.0};
  balance_biases(partition_work(done, two, all, none_blocked(done), MotionModelKind::grid, faded),
                 all, {}, {}, faded, 60.0, 4.0);
  EXPECT_DOUBLE_EQ(faded[0], 4.0);
  EXPECT_DOUBLE_EQ(faded[1], -4.0);
}

// Loads are balanced in time: a robot whose steps take two ticks ends with
// about half the work of one whose steps take one.
TEST(WorkShares, ASlowRobotIsBalancedTowardLessWork) {
  std::vector<std::string> rows(8, std::string(40, 'v'));
  const GlobalView v = view_of(rows);
  const std::vector<RobotState> robots{{{0, 4}, Heading::east}, {{39, 4}, Heading::west}};
  const std::vector<std::uint8_t> all{1, 1};
  const std::vector<double> pace{1.0, 2.0};
  std::vector<double> bias{0.0, 0.0};
  for (int round = 0; round < 40; ++round) {
    balance_biases(
        partition_work(v, robots, all, none_blocked(v), MotionModelKind::turtlebot, bias), all, {},
        pace, bias, 60.0, 4.0);
  }
  const WorkShares s =
      partition_work(v, robots, all, none_blocked(v), MotionModelKind::turtlebot, bias);
  // Equal shares would be 160 cells each; time-balanced, about 213 and 107.
  EXPECT_GT(work_of(s, 0), 190);
  EXPECT_LT(work_of(s, 1), 130);
}

// A robot whose share has no work is loaded by its travel to the nearest
// work: counted as idle, its bias fell every horizon until it took a
// region from a nearer robot, and far robots passed regions round.
TEST(WorkShares, ARobotWithoutWorkIsLoadedByItsWayToTheWork) {
  const std::vector<std::uint8_t> all{1, 1};
  // Robot 1 holds the 10 cells to cover at the end of a 40-cell corridor
  // (load 10 + 1 step); robot 0 is 30 steps from them.
  const GlobalView far = view_of({std::string(30, 'c') + std::string(10, 'v')});
  const std::vector<RobotState> apart{{{0, 0}, Heading::east}, {{29, 0}, Heading::east}};
  std::vector<double> bias{0.0, 0.0};
  const WorkShares s =
      partition_work(far, apart, all, none_blocked(far), MotionModelKind::grid, bias);
  EXPECT_EQ(work_of(s, 0), 0);
  EXPECT_EQ(s.nearest[0], -1);
  const std::vector<int> far_way = steps_from_work(far, apart, none_blocked(far));
  EXPECT_EQ(far_way, (std::vector<int>{30, 1}));
  balance_biases(s, all, far_way, {}, bias, 60.0, 4.0);
  EXPECT_DOUBLE_EQ(bias[0], 0.0);  // taking work would load it more than robot 1
  EXPECT_DOUBLE_EQ(bias[1], 0.0);
  // Two steps from the 18 cells robot 1 holds alone: robot 0 pulls work.
  const GlobalView near = view_of({"cc" + std::string(18, 'v')});
  const std::vector<RobotState> close{{{0, 0}, Heading::east}, {{2, 0}, Heading::east}};
  const WorkShares t =
      partition_work(near, close, all, none_blocked(near), MotionModelKind::grid, bias);
  EXPECT_EQ(work_of(t, 0), 0);
  const std::vector<int> near_way = steps_from_work(near, close, none_blocked(near));
  EXPECT_EQ(near_way, (std::vector<int>{2, 0}));
  balance_biases(t, all, near_way, {}, bias, 60.0, 4.0);
  EXPECT_LT(bias[0], 0.0);
  EXPECT_DOUBLE_EQ(bias[1], 0.0);  // the mean is its own load
}

// Robot 2 stands between two shares, walled in with none of its own: 3
// steps from robot 0's 10 cells and 4 from robot 1's 20.
struct Between {
  GlobalView view = view_of({std::string(10, 'v') + "cccccc" + std::string(20, 'v')});
  std::vector<RobotState> robots{
      {{9, 0}, Heading::west}, {{16, 0}, Heading::east}, {{12, 0}, Heading::east}};
  std::vector<std::uint8_t> all{1, 1, 1};
  WorkShares shares = partition_work(view, robots, all, none_blocked(view), MotionModelKind::grid,
                                     std::vector<double>(3, 0.0));
  std::vector<double> finish{10.0, 20.0, 0.0};
  std::vector<std::uint8_t> seeking{0, 0, 1};
};

// A robot without work goes where it shortens the team's work most: to the
// share with the most left when it arrives, not to the nearest work.
TEST(WorkShares, ARobotWithoutWorkHelpsWhereMostIsLeftWhenItArrives) {
  const Between b;
  ASSERT_EQ(work_of(b.shares, 2), 0);
  ASSERT_EQ(work_of(b.shares, 0), 10);
  ASSERT_EQ(work_of(b.shares, 1), 20);
  const GridArray<std::uint8_t> blocked = none_blocked(b.view);
  std::vector<HelpChoice> help =
      shares_to_help(b.view, b.robots, blocked, b.shares, b.finish, b.seeking, {}, 4.0);
  ASSERT_EQ(help.size(), 3U);
  EXPECT_EQ(help[2].share, 1);  // 16 left there against 7 at the nearer share
  EXPECT_EQ(help[2].steps, 4);
  EXPECT_EQ(help[0].share, -1);  // not seeking
  EXPECT_EQ(help[1].share, -1);
  // At 4 ticks a step it arrives with 4 of robot 1's 20 left: still worth it.
  const std::vector<double> slow{1.0, 1.0, 4.0};
  help = shares_to_help(b.view, b.robots, blocked, b.shares, b.finish, b.seeking, slow, 4.0);
  EXPECT_EQ(help[2].share, 1);
  // At 5 it would arrive as robot 1 finishes: it stays out.
  const std::vector<double> slower{1.0, 1.0, 5.0};
  help = shares_to_help(b.view, b.robots, blocked, b.shares, b.finish, b.seeking, slower, 4.0);
  EXPECT_EQ(help[2].share, -1);
  EXPECT_EQ(help[2].steps, -1);
  // Finishes by share_load (cells plus steps to them), one helper a share.
  EXPECT_DOUBLE_EQ(share_load(b.shares, 1, {}), 20.0);
  EXPECT_DOUBLE_EQ(share_load(b.shares, 2, {}), 0.0);
  EXPECT_EQ(assign_helpers(b.view, b.robots, b.all, blocked, b.shares, {}, 4.0, 4),
            (std::vector<std::int32_t>{-1, -1, 1}));
  EXPECT_EQ(assign_helpers(b.view, b.robots, b.all, blocked, b.shares, slower, 4.0, 4),
            (std::vector<std::int32_t>{-1, -1, -1}));
}

// A crowd without work (robots 1-8 in a line behind robot 0, whose share is
// the 200 cells ahead) sets out while the share has enough left for each
// on arrival: every helper halves what the next would find, so the rounds
// end by themselves, once a round sends nobody.
TEST(WorkShares, HelpersSetOutUntilARoundSendsNobody) {
  const GlobalView view = view_of({"ccccccccc" + std::string(200, 'v')});
  std::vector<RobotState> robots;
  for (int x = 8; x >= 0; --x) {
    robots.push_back({{x, 0}, Heading::east});
  }
  const std::vector<std::uint8_t> all(robots.size(), 1);
  const GridArray<std::uint8_t> blocked = none_blocked(view);
  const WorkShares shares = partition_work(view, robots, all, blocked, MotionModelKind::grid,
                                           std::vector<double>(robots.size(), 0.0));
  ASSERT_EQ(work_of(shares, 0), 200);
  for (std::size_t r = 1; r < robots.size(); ++r) {
    ASSERT_EQ(work_of(shares, r), 0) << "robot " << r;
  }
  // Robot r arrives r + 1 steps after the share's first cell: 199, 98.5,
  // 48.3, 23.1, 10.6 and 4.3 ticks left for robots 1-6, 1.2 for robot 7.
  const std::vector<std::int32_t> six{-1, 0, 0, 0, 0, 0, 0, -1, -1};
  EXPECT_EQ(assign_helpers(view, robots, all, blocked, shares, {}, 4.0, 9), six);
  EXPECT_EQ(assign_helpers(view, robots, all, blocked, shares, {}, 4.0, 100), six);
  // A bound on the rounds stops them sooner.
  EXPECT_EQ(assign_helpers(view, robots, all, blocked, shares, {}, 4.0, 4),
            (std::vector<std::int32_t>{-1, 0, 0, 0, 0, -1, -1, -1, -1}));
}

TEST(WorkShares, StepsToTargetsAreTurnAware) {
  const GlobalView v = view_of({
      "vvvvv",
      "vv@vv",
  });
  const std::vector<Cell> targets{{4, 0}};
  const GridArray<std::int32_t> d =
      steps_to_targets(v, none_blocked(v), MotionModelKind::turtlebot, targets, {0, 0, 4, 1});
  const auto at = [&](int x, int y, Heading h) { return d(y, x * 4 + static_cast<int>(h)); };
  EXPECT_EQ(at(4, 0, Heading::north), 0);
  EXPECT_EQ(at(3, 0, Heading::east), 1);
  EXPECT_EQ(at(3, 0, Heading::west), 3);  // turn round, then forward
  EXPECT_EQ(at(0, 0, Heading::east), 4);
  EXPECT_EQ(at(3, 1, Heading::north), 3);   // forward, turn, forward
  EXPECT_EQ(at(2, 1, Heading::north), -1);  // an obstacle
  const GridArray<std::int32_t> g =
      steps_to_targets(v, none_blocked(v), MotionModelKind::grid, targets, {0, 0, 4, 1});
  EXPECT_EQ(g(1, 0), 5);  // (0, 1): up, then 4 right
}

/// Turn-aware steps from state (c, h) to the nearest target, by a forward
/// search of the test's own over the whole map; -1 when none is reachable.
int steps_by_search(const GlobalView& v, MotionModelKind model, const std::set<Cell>& targets,
                    Cell c, int h) {
  const int headings = model == MotionModelKind::turtlebot ? 4 : 1;
  std::set<std::pair<Cell, int>> seen{{c, h}};
  std::vector<std::pair<Cell, int>> layer{{c, h}};
  for (int d = 0; !layer.empty(); ++d) {
    std::vector<std::pair<Cell, int>> next;
    for (const auto& [cell, heading] : layer) {
      if (targets.contains(cell)) {
        return d;
      }
      std::vector<std::pair<Cell, int>> moves;
      if (headings == 1) {
        for (Heading d4 : kHeadings) {
          moves.emplace_back(step(cell, d4), 0);
        }
      } else {
        moves.emplace_back(step(cell, static_cast<Heading>(heading)), heading);
        moves.emplace_back(cell, (heading + 1) % 4);
        moves.emplace_back(cell, (heading + 3) % 4);
      }
      for (const auto& m : moves) {
        if (v.contains(m.first) && v.knowledge(m.first) != Knowledge::obstacle &&
            seen.insert(m).second) {
          next.push_back(m);
        }
      }
    }
    layer = std::move(next);
  }
  return -1;
}

/// A width x height view with a wall in one cell of five and, when
/// `covered`, a third of the others covered; the rest is visible floor.
GlobalView random_view(Rng& rng, int width, int height, bool covered) {
  std::vector<std::string> rows(static_cast<std::size_t>(height),
                                std::string(static_cast<std::size_t>(width), 'v'));
  for (auto& row : rows) {
    for (char& ch : row) {
      ch = rng.below(5) == 0 ? '@' : (covered && rng.below(3) == 0 ? 'c' : 'v');
    }
  }
  return view_of(rows);
}

/// A box of at most side x side cells somewhere in a width x height map.
GridRect random_box(Rng& rng, int width, int height, int side) {
  const auto below = [&](int n) {
    return static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
  };
  const int x0 = below(width - side);
  const int y0 = below(height - side);
  const int x1 = x0 + below(side);
  return {x0, y0, x1, y0 + below(side)};
}

// The search widens its window and prunes what cannot reach the box in
// time; whatever the targets' spread, it must give the plain search's steps.
TEST(WorkShares, StepsToTargetsAgreeWithAPlainSearch) {
  Rng rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    const GlobalView v = random_view(rng, 40, 24, true);
    std::set<Cell> targets;
    const int count = 1 + static_cast<int>(rng.below(trial % 2 == 0 ? 3 : 30));
    for (int i = 0; i < count; ++i) {
      const Cell c{static_cast<int>(rng.below(40)), static_cast<int>(rng.below(24))};
      if (v.knowledge(c) != Knowledge::obstacle) {  // targets are work: never walls
        targets.insert(c);
      }
    }
    const std::vector<Cell> list(targets.begin(), targets.end());
    const GridRect box = random_box(rng, 40, 24, 6);
    const auto model = trial % 4 == 3 ? MotionModelKind::grid : MotionModelKind::turtlebot;
    const int headings = model == MotionModelKind::turtlebot ? 4 : 1;
    const GridArray<std::int32_t> d = steps_to_targets(v, none_blocked(v), model, list, box);
    for (int y = box.y0; y <= box.y1; ++y) {
      for (int x = box.x0; x <= box.x1; ++x) {
        for (int h = 0; h < headings; ++h) {
          const int expected = v.knowledge({x, y}) == Knowledge::obstacle
                                   ? -1
                                   : steps_by_search(v, model, targets, {x, y}, h);
          EXPECT_EQ(d(y - box.y0, (x - box.x0) * headings + h), expected)
              << "trial " << trial << " at (" << x << ", " << y << ") heading " << h;
        }
      }
    }
  }
}

// A robot sent to help heads for a whole share, often far away: the
// search joins each target only when it comes to the target's order and
// expands nothing that could only reach the box later than its last
// state. Whole regions of targets, near the box, inside it or across the
// map, with their edge cells preferred: the plain search's steps still.
TEST(WorkShares, StepsToAWholeRegionAgreeWithAPlainSearch) {
  Rng rng(29);
  for (int trial = 0; trial < 30; ++trial) {
    const GlobalView v = random_view(rng, 48, 20, trial % 2 == 0);
    const GridRect region = random_box(rng, 48, 20, 16);
    std::set<Cell> targets;
    std::set<Cell> preferred;
    for (int y = region.y0; y <= region.y1; ++y) {
      for (int x = region.x0; x <= region.x1; ++x) {
        if (v.knowledge({x, y}) == Knowledge::obstacle) {
          continue;
        }
        targets.insert({x, y});
        if (y == region.y0 || y == region.y1 || x == region.x0 || x == region.x1) {
          preferred.insert({x, y});
        }
      }
    }
    const std::vector<Cell> all(targets.begin(), targets.end());
    const std::vector<Cell> edge(preferred.begin(), preferred.end());
    const int slack = trial % 3;
    const GridRect box = random_box(rng, 48, 20, 4);
    const auto model = trial % 4 == 3 ? MotionModelKind::grid : MotionModelKind::turtlebot;
    const int headings = model == MotionModelKind::turtlebot ? 4 : 1;
    const GridArray<std::int32_t> plain = steps_to_targets(v, none_blocked(v), model, all, box);
    const GridArray<std::int32_t> with_edge =
        steps_to_targets(v, none_blocked(v), model, all, edge, slack, box);
    for (int y = box.y0; y <= box.y1; ++y) {
      for (int x = box.x0; x <= box.x1; ++x) {
        for (int h = 0; h < headings; ++h) {
          const bool wall = v.knowledge({x, y}) == Knowledge::obstacle;
          const int to_any = wall ? -1 : steps_by_search(v, model, targets, {x, y}, h);
          const int to_edge = wall ? -1 : steps_by_search(v, model, preferred, {x, y}, h);
          const int expected =
              to_any < 0 ? to_edge
                         : (to_edge < 0 ? to_any + slack : std::min(to_edge, to_any + slack));
          const Eigen::Index col = (x - box.x0) * headings + h;
          EXPECT_EQ(plain(y - box.y0, col), to_any)
              << "trial " << trial << " at (" << x << ", " << y << ") heading " << h;
          EXPECT_EQ(with_edge(y - box.y0, col), expected)
              << "trial " << trial << " at (" << x << ", " << y << ") heading " << h;
        }
      }
    }
  }
}

// Preferred cells start the search `slack` steps ahead of the other
// targets: each state's steps are the fewer of its way to a preferred cell
// and its way to any target plus the slack.
TEST(WorkShares, StepsToPreferredTargetsAreTheFewerOfBothWays) {
  Rng rng(23);
  for (int trial = 0; trial < 40; ++trial) {
    const GlobalView v = random_view(rng, 30, 20, false);
    std::set<Cell> targets;
    std::set<Cell> preferred;
    for (int i = 0; i < 1 + static_cast<int>(rng.below(20)); ++i) {
      const Cell c{static_cast<int>(rng.below(30)), static_cast<int>(rng.below(20))};
      if (v.knowledge(c) != Knowledge::obstacle) {
        targets.insert(c);
        if (rng.below(3) == 0) {
          preferred.insert(c);
        }
      }
    }
    const std::vector<Cell> all(targets.begin(), targets.end());
    const std::vector<Cell> edge(preferred.begin(), preferred.end());
    const int slack = static_cast<int>(rng.below(4));
    const GridRect box = random_box(rng, 30, 20, 5);
    const auto model = trial % 3 == 2 ? MotionModelKind::grid : MotionModelKind::turtlebot;
    const int headings = model == MotionModelKind::turtlebot ? 4 : 1;
    const GridArray<std::int32_t> d =
        steps_to_targets(v, none_blocked(v), model, all, edge, slack, box);
    for (int y = box.y0; y <= box.y1; ++y) {
      for (int x = box.x0; x <= box.x1; ++x) {
        for (int h = 0; h < headings; ++h) {
          int expected = -1;
          if (v.knowledge({x, y}) != Knowledge::obstacle) {
            const int to_any = steps_by_search(v, model, targets, {x, y}, h);
            const int to_edge =
                preferred.empty() ? -1 : steps_by_search(v, model, preferred, {x, y}, h);
            // With no preferred cells at all, the plain steps.
            const int late = preferred.empty() ? 0 : slack;
            expected = to_any < 0
                           ? to_edge
                           : (to_edge < 0 ? to_any + late : std::min(to_edge, to_any + late));
          }
          EXPECT_EQ(d(y - box.y0, (x - box.x0) * headings + h), expected)
              << "trial " << trial << " at (" << x << ", " << y << ") heading " << h;
        }
      }
    }
  }
}

TEST(WorkShares, StepsToPreferredTargetsRefuseANegativeSlack) {
  const GlobalView v = view_of({"vvv"});
  const std::vector<Cell> cells{{0, 0}};
  EXPECT_THAT(test::error_message<Error>([&] {
                (void)steps_to_targets(v, none_blocked(v), MotionModelKind::grid, cells, cells, -1,
                                       {0, 0, 2, 0});
              }),
              testing::HasSubstr("slack -1 is negative"));
}

// A cell is at the edge of the work when two of its neighbours are
// covered, walls or off the map: the corners and sides of what is left.
TEST(WorkShares, EdgeCellsHaveTwoClosedNeighbours) {
  const GlobalView v = view_of({"cccc@", "cvvv?", "cvvvv"});
  const std::vector<Cell> work{{1, 1}, {2, 1}, {3, 1}, {4, 1}, {1, 2}, {2, 2}, {3, 2}, {4, 2}};
  EXPECT_THAT(edge_cells(v, work),
              testing::ElementsAre(Cell{1, 1}, Cell{4, 1}, Cell{1, 2}, Cell{4, 2}));
  EXPECT_TRUE(edge_cells(v, {}).empty());
}

TEST(Guidance, PoliciesByName) {
  for (const std::string_view name : guidance_names()) {
    EXPECT_EQ(make_guidance(name)->name(), name);
  }
  EXPECT_THAT(test::error_message<Error>([&] { (void)make_guidance("nearest"); }),
              testing::HasSubstr("unknown guidance 'nearest'"));
}

// A view and its robots, every one operational and none blocked, all of
// one motion model: what a guidance policy is given, kept alive for the
// GuidanceContext that refers to it.
struct GuidanceScene {
  GuidanceScene(GlobalView v, std::vector<RobotState> r, MotionModelKind motion)
      : view(std::move(v)),
        robots(std::move(r)),
        all(robots.size(), 1),
        blocked(none_blocked(view)),
        motions(robots.size(), motion) {}
  [[nodiscard]] GuidanceContext context(int horizon) const {
    return {view, robots, all, blocked, horizon, motions, 1.0};
  }
  GlobalView view;
  std::vector<RobotState> robots;
  std::vector<std::uint8_t> all;
  GridArray<std::uint8_t> blocked;
  std::vector<MotionModelKind> motions;
};

TEST(Guidance, SharesPlansEveryRobotAndValuesTheWayToItsShare) {
  const GuidanceScene s(view_of({
                            "ccccccvvvv",
                            "ccccccvvvv",
                        }),
                        {{{0, 0}, Heading::east}, {{1, 1}, Heading::east}},
                        MotionModelKind::turtlebot);
  const GuidanceContext ctx = s.context(3);
  GridArray<double> utility = GridArray<double>::Zero(2, 10);
  const auto policy = make_guidance("shares");
  const GuidanceDecision d = policy->guide(ctx, utility);
  EXPECT_TRUE(d.all_active);
  EXPECT_GT(utility(0, 6), 1.0);  // every visible cell is worth more than a step
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::turtlebot, 3, 10, 2, {0, 0, 5, 1});
  p.starts = s.robots;
  const std::vector<int> ids{0, 1};
  policy->value_last_states(ctx, ids, p);
  ASSERT_EQ(p.terminal.size(), 2U);
  EXPECT_TRUE(policy->sets_terminal_values());
  // Nearer the work ends better, facing it better still.
  EXPECT_GT(p.terminal_value(0, {{3, 0}, Heading::east}),
            p.terminal_value(0, {{0, 0}, Heading::east}));
  EXPECT_GT(p.terminal_value(0, {{3, 0}, Heading::east}),
            p.terminal_value(0, {{3, 0}, Heading::west}));
  // Frontier guidance sets no terminal values.
  ClusterProblem q = p;
  q.terminal.clear();
  const auto frontier = make_guidance("frontier");
  frontier->value_last_states(ctx, ids, q);
  EXPECT_TRUE(q.terminal.empty());
  EXPECT_FALSE(frontier->sets_terminal_values());
  EXPECT_FALSE(make_guidance("paper")->sets_terminal_values());
}

// A bias is a head start in steps; one that grows without limit hands
// whole regions to robots across the map. Robot 0 stands behind robot 1
// in a corridor, so balancing can never move work to it and robot 1's
// bias would rise every round: it stops at 4 share widths.
TEST(Guidance, SharesBiasesStayWithinFourShareWidths) {
  const GuidanceScene s(view_of({std::string(40, 'v')}),
                        {{{0, 0}, Heading::east}, {{1, 0}, Heading::east}}, MotionModelKind::grid);
  const GuidanceContext ctx = s.context(3);
  const auto policy = make_guidance("shares");
  for (int horizon = 0; horizon < 100; ++horizon) {
    GridArray<double> utility = GridArray<double>::Zero(1, 40);
    (void)policy->guide(ctx, utility);
  }
  const auto bias = nlohmann::json::parse(policy->save_state()).get<std::vector<double>>();
  ASSERT_EQ(bias.size(), 2U);
  const double limit = 4.0 * std::sqrt(40.0 / 2.0);
  EXPECT_NEAR(bias[1], limit, 1e-9);  // the overloaded robot, held at the limit
  EXPECT_GE(bias[0], -limit);
}

// Sweeps follow the boundary: a cell by the map's edge or a wall is worth
// at least what a cell in the open is, where Eq. 10 alone counts its
// missing neighbours as nothing and leaves edges and corners for the end.
TEST(Guidance, SharesValuesCellsByTheBoundaryAsHighAsCellsInTheOpen) {
  const GuidanceScene s(view_of({
                            "vvvvv",
                            "vvvvv",
                            "vvvv@",
                            "vvvvv",
                            "vvvvv",
                        }),
                        {{{2, 2}, Heading::east}}, MotionModelKind::turtlebot);
  const GuidanceContext ctx = s.context(3);
  const UtilityWeights weights{.unexplored = 0.5, .visible = 0.1, .covered = 0.5};
  GridArray<double> utility = cell_utilities(s.view, weights);
  ASSERT_LT(utility(0, 0), utility(1, 1));  // Eq. 10: the corner is worth less
  (void)make_guidance("shares")->guide(ctx, utility);
  EXPECT_GT(utility(0, 0), utility(1, 1));  // a corner, 5 of 8 neighbours boundary
  EXPECT_GT(utility(1, 3), utility(1, 1));  // beside the wall
  EXPECT_GT(utility(2, 0), utility(1, 1));  // the left edge
}

// A robot whose share is empty (its way to the work runs through another
// robot's share) still heads for the work, shared out among the idle
// robots: the other robot may be boxed out of that work, and the end game
// would stall with both waiting.
TEST(Guidance, ARobotWithAnEmptyShareHeadsForAnyonesWork) {
  // Robot 1 stands between robot 0 and all the work: robot 0's share is empty.
  const GuidanceScene s(view_of({
                            "ccccccccvv",
                        }),
                        {{{0, 0}, Heading::east}, {{6, 0}, Heading::east}}, MotionModelKind::grid);
  const GuidanceContext ctx = s.context(3);
  GridArray<double> utility = GridArray<double>::Zero(1, 10);
  const auto policy = make_guidance("shares");
  (void)policy->guide(ctx, utility);
  // robot 0's box reaches only as far as x = 4, none of the work
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::grid, 3, 10, 1, {0, 0, 4, 0});
  p.starts = {s.robots[0]};
  const std::vector<int> ids{0};
  policy->value_last_states(ctx, ids, p);
  ASSERT_EQ(p.terminal.size(), 1U);
  EXPECT_GT(p.terminal_value(0, {{3, 0}, Heading::north}),
            p.terminal_value(0, {{0, 0}, Heading::north}));
  EXPECT_GT(p.terminal_value(0, {{3, 0}, Heading::north}),
            p.terminal_value(0, {{2, 0}, Heading::north}));
  // (4, 0) is beyond its three steps: it can never end there.
  EXPECT_LE(p.terminal_value(0, {{4, 0}, Heading::north}),
            p.terminal_value(0, {{0, 0}, Heading::north}));
}

// A robot beside another in a corridor is not led along the corridor's
// work ahead of both, which the other covers first, even where the
// biases give that work to it: it heads for its own work behind it.
TEST(Guidance, ARobotLeavesToAnotherTheCellsThatOneCoversFirst) {
  // Robot 0 drives along the covered row, robot 1 along the row below,
  // which it covers as it goes; robot 0's own work is the cell behind it.
  const GuidanceScene s(view_of({
                            "vccccccccccccccccccc",
                            "cccccvvvvvvvvvvvvvvv",
                        }),
                        {{{3, 0}, Heading::east}, {{4, 1}, Heading::east}},
                        MotionModelKind::turtlebot);
  const GuidanceContext ctx = s.context(1);
  const auto policy = make_guidance("shares");
  // Horizons from the same state, until the biases (the policy's state)
  // give robot 0 the row below just ahead of robot 1, three steps farther
  // from it than from robot 1.
  bool ahead_is_robot_0s = false;
  for (int horizon = 0; horizon < 40 && !ahead_is_robot_0s; ++horizon) {
    GridArray<double> utility = GridArray<double>::Zero(s.view.height(), s.view.width());
    (void)policy->guide(ctx, utility);
    const auto bias = nlohmann::json::parse(policy->save_state()).get<std::vector<double>>();
    const WorkShares shares =
        partition_work(s.view, s.robots, s.all, s.blocked, MotionModelKind::turtlebot, bias);
    ahead_is_robot_0s = shares.owner(1, 5) == 0;
  }
  ASSERT_TRUE(ahead_is_robot_0s);
  ClusterProblem p =
      ClusterProblem::empty_over(MotionModelKind::turtlebot, 1, s.view.width(), s.view.height(),
                                 {0, 0, s.view.width() - 1, s.view.height() - 1});
  p.starts = {s.robots[0]};
  const std::vector<int> ids{0};
  policy->value_last_states(ctx, ids, p);
  ASSERT_EQ(p.terminal.size(), 1U);
  // Turning toward (0, 0) is worth more than driving on beside robot 1.
  EXPECT_GT(p.terminal_value(0, {{3, 0}, Heading::north}),
            p.terminal_value(0, {{4, 0}, Heading::east}));
}

// A robot without work of its own is led toward the share that will take
// longest, past nearer work that its holder will finish before it arrives.
TEST(Guidance, ARobotWithoutWorkHeadsForTheLongestShare) {
  const Between b;
  const GridArray<std::uint8_t> blocked = none_blocked(b.view);
  const std::vector<MotionModelKind> motions(b.robots.size(), MotionModelKind::grid);
  const GuidanceContext ctx{b.view, b.robots, b.all, blocked, 1, motions, 1.0};
  GridArray<double> utility = GridArray<double>::Zero(1, b.view.width());
  const auto policy = make_guidance("shares");
  (void)policy->guide(ctx, utility);
  ClusterProblem p =
      ClusterProblem::empty_over(MotionModelKind::grid, 1, b.view.width(), 1, {11, 0, 13, 0});
  p.starts = {b.robots[2]};
  const std::vector<int> ids{2};
  policy->value_last_states(ctx, ids, p);
  ASSERT_EQ(p.terminal.size(), 1U);
  EXPECT_GT(p.terminal_value(0, {{13, 0}, Heading::north}),
            p.terminal_value(0, {{11, 0}, Heading::north}));
}

}  // namespace
}  // namespace rhocop
