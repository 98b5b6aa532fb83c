#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/occupancy_belief.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

// A cell seen occupied a hundred times turns free after a handful of free
// readings (the clamp of BeliefParams): a person who walked by does not
// block it for good. Unclamped, it would take over a hundred.
TEST(OccupancyBelief, ChangesItsMindAfterAFewReadingsHoweverLongItWasSure) {
  OccupancyBelief belief(4, 4);
  EXPECT_EQ(belief.knowledge({1, 2}), Knowledge::unknown);
  EXPECT_DOUBLE_EQ(belief.probability({1, 2}), 0.5);
  belief.fuse({{1, 2}, 0.9});
  EXPECT_EQ(belief.knowledge({1, 2}), Knowledge::obstacle);
  for (int i = 0; i < 100; ++i) {
    belief.fuse({{1, 2}, 1.0});
  }
  EXPECT_NEAR(belief.probability({1, 2}), belief.params().p_clamp_max, 1e-6);
  int readings = 0;
  while (belief.knowledge({1, 2}) != Knowledge::free && readings < 100) {
    belief.fuse({{1, 2}, 0.3});
    ++readings;
  }
  EXPECT_EQ(belief.knowledge({1, 2}), Knowledge::free);
  EXPECT_LE(readings, 8);
  EXPECT_GE(readings, 2);  // one reading against a hundred does not flip it
  EXPECT_EQ(belief.knowledge({0, 0}), Knowledge::unknown);  // others untouched
}

// One uncertain reading leaves a cell unknown (Eq. 5's band between eta);
// readings agreeing make it definite; clearing forgets them.
TEST(OccupancyBelief, AppliesEtaToTheFusedProbabilityAndClearsBackToThePrior) {
  OccupancyBelief belief(5, 3);
  belief.fuse({{2, 1}, 0.6});
  EXPECT_EQ(belief.knowledge({2, 1}), Knowledge::unknown);
  belief.fuse({{2, 1}, 0.75});
  EXPECT_EQ(belief.knowledge({2, 1}), Knowledge::obstacle);
  const std::vector<CellObservation> free_row{{{0, 0}, 0.1}, {{1, 0}, 0.1}, {{4, 2}, 0.0}};
  belief.fuse(free_row);
  EXPECT_EQ(belief.knowledge({0, 0}), Knowledge::free);
  EXPECT_EQ(belief.knowledge({4, 2}), Knowledge::free);
  belief.clear({2, 1});
  EXPECT_EQ(belief.knowledge({2, 1}), Knowledge::unknown);
  EXPECT_DOUBLE_EQ(belief.probability({2, 1}), 0.5);
  belief.clear_area({-3, -3, 0, 0});  // clipped to the map
  EXPECT_EQ(belief.knowledge({0, 0}), Knowledge::unknown);
  EXPECT_EQ(belief.knowledge({1, 0}), Knowledge::free);
}

TEST(OccupancyBelief, SaysWhichCellsChangedOnceThenNothing) {
  OccupancyBelief belief(8, 8);
  EXPECT_TRUE(belief.take_changed().empty());
  belief.fuse({{2, 5}, 0.9});
  belief.fuse({{6, 1}, 0.1});
  EXPECT_EQ(belief.take_changed(), (GridRect{2, 1, 6, 5}));
  EXPECT_TRUE(belief.take_changed().empty());
  belief.clear_area({0, 0, 1, 1});
  EXPECT_EQ(belief.take_changed(), (GridRect{0, 0, 1, 1}));
}

TEST(OccupancyBelief, RefusesBadReadingsAndParametersNamingThem) {
  OccupancyBelief belief(4, 4);
  EXPECT_NE(test::error_message<Error>([&] {
              belief.fuse({{4, 0}, 0.5});
            }).find("(4, 0)"),
            std::string::npos);
  EXPECT_NE(test::error_message<Error>([&] {
              belief.fuse({{1, 1}, std::numeric_limits<double>::quiet_NaN()});
            }).find("Pr(OBS)"),
            std::string::npos);
  EXPECT_NE(test::error_message<Error>([&] {
              belief.fuse({{1, 1}, 1.5});
            }).find("1.5"),
            std::string::npos);
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(belief.probability({0, -1}));
            }).find("outside"),
            std::string::npos);
  BeliefParams low;
  low.p_clamp_min = 0.3;  // above eta_min: a cell could never be free
  EXPECT_NE(test::error_message<Error>([&] { OccupancyBelief b(4, 4, low); }).find("p_clamp_min"),
            std::string::npos);
  BeliefParams high;
  high.p_clamp_max = 1.0;
  EXPECT_NE(test::error_message<Error>([&] { OccupancyBelief b(4, 4, high); }).find("p_clamp_max"),
            std::string::npos);
  EXPECT_FALSE(test::error_message<Error>([&] { OccupancyBelief b(0, 4); }).empty());
}

/// A 20 x 10 grid of 0.5 m cells whose lower-left corner is at (-1, -2),
/// turned by `yaw`.
GridFrame test_frame(double yaw) {
  GridFrame f;
  f.width = 20;
  f.height = 10;
  f.resolution = 0.5;
  f.origin = {-1.0, -2.0};
  f.origin_yaw = yaw;
  return f;
}

RangeScan one_beam(WorldPoint from, double yaw, double range) {
  RangeScan s;
  s.origin = from;
  s.yaw = yaw;
  s.angle_min = 0.0;
  s.angle_increment = 0.01;
  s.range_min = 0.05;
  s.range_max = 4.0;
  s.ranges = {range};
  return s;
}

// A beam along the grid's row from a cell centre: the cells it passes
// are misses, the one its return lands in the hit, in a plain frame and a
// rotated one alike.
TEST(ScanToObservations, TracesABeamAlongARowToItsHit) {
  for (const double yaw : {0.0, std::numbers::pi / 2.0, -0.7}) {
    SCOPED_TRACE(yaw);
    const GridFrame f = test_frame(yaw);
    const WorldPoint from = f.cell_center({3, 4});
    const auto obs =
        scan_to_observations(f, one_beam(from, f.yaw_of(Heading::east), 2.0), ScanModel{});
    std::vector<CellObservation> want;
    for (int x = 3; x <= 6; ++x) {
      want.push_back({{x, 4}, 0.3});
    }
    want.push_back({{7, 4}, 0.85});
    EXPECT_EQ(obs, want);
  }
}

// Beams in every direction from random poses: the hit cell is the one
// holding the beam's end, every other cell reported lies within range of
// the sensor, none twice, none off the grid; a beam without a return only
// misses.
TEST(ScanToObservations, EveryBeamEndsInTheCellHoldingItsEndPoint) {
  Rng rng(7);
  const GridFrame f = test_frame(0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const Cell at{static_cast<int>(rng.below(20)), static_cast<int>(rng.below(10))};
    const WorldPoint from = f.cell_center(at);
    const double yaw = rng.uniform() * 2.0 * std::numbers::pi;
    const double range = 0.1 + rng.uniform() * 3.8;
    const auto obs = scan_to_observations(f, one_beam(from, yaw, range));
    std::set<Cell> seen;
    const WorldPoint end{from.x + range * std::cos(yaw), from.y + range * std::sin(yaw)};
    const auto end_cell = f.cell_at(end);
    for (const CellObservation& o : obs) {
      EXPECT_TRUE(seen.insert(o.cell).second);
      EXPECT_TRUE(o.cell.x >= 0 && o.cell.x < 20 && o.cell.y >= 0 && o.cell.y < 10);
      const WorldPoint c = f.cell_center(o.cell);
      EXPECT_LE(std::hypot(c.x - from.x, c.y - from.y), range + f.resolution);
      EXPECT_EQ(o.p_obstacle == 0.85, end_cell && o.cell == *end_cell);
    }
    EXPECT_EQ(obs.front().cell, at);
    if (end_cell) {
      EXPECT_TRUE(seen.contains(*end_cell));
    }
  }
  RangeScan none = one_beam(f.cell_center({10, 5}), 0.0, std::numeric_limits<double>::infinity());
  none.ranges.push_back(std::numeric_limits<double>::quiet_NaN());
  none.ranges.push_back(9.0);   // beyond range_max: no return either
  none.ranges.push_back(0.01);  // below range_min: skipped
  const auto misses = scan_to_observations(f, none);
  EXPECT_GE(misses.size(), 8U);
  EXPECT_TRUE(std::all_of(misses.begin(), misses.end(),
                          [](const CellObservation& o) { return o.p_obstacle == 0.3; }));
}

TEST(ScanToObservations, RefusesBadGeometryNamingIt) {
  const GridFrame f = test_frame(0.0);
  RangeScan s = one_beam(f.cell_center({1, 1}), 0.0, 1.0);
  s.range_max = 0.0;
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(scan_to_observations(f, s));
            }).find("range_max"),
            std::string::npos);
  s = one_beam({100.0, 0.0}, 0.0, 1.0);
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(scan_to_observations(f, s));
            }).find("outside"),
            std::string::npos);
  s = one_beam(f.cell_center({1, 1}), std::numeric_limits<double>::infinity(), 1.0);
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(scan_to_observations(f, s));
            }).find("finite"),
            std::string::npos);
  s = one_beam(f.cell_center({1, 1}), 0.0, 1.0);
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(scan_to_observations(f, s, ScanModel{1.0, 0.3}));
            }).find("p_hit"),
            std::string::npos);
  GridFrame bad = f;
  bad.resolution = -1.0;
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(scan_to_observations(bad, s));
            }).find("resolution"),
            std::string::npos);
}

// A person stands on a covered cell, then walks off: the global view
// revised from the belief blocks the cell while they stand there and frees
// it after, without ever making it work to cover again; a merged local
// view cannot undo the revision to an obstacle.
TEST(GlobalViewRevision, BlocksACoveredCellWhileOccupiedAndFreesItAfter) {
  GlobalView view(4, 4);
  LocalView walked(4, 4);
  walked.mark_covered({2, 2});
  walked.record({{1, 1}, 0.0});
  view.merge(walked);
  OccupancyBelief belief(4, 4);
  belief.fuse({{2, 2}, 0.95});
  view.revise(belief, belief.take_changed());
  EXPECT_EQ(view.knowledge({2, 2}), Knowledge::obstacle);
  EXPECT_EQ(view.status({2, 2}), CoverageStatus::covered);
  EXPECT_TRUE(view.known_free({1, 1}));  // outside what changed: untouched
  view.merge(walked);
  EXPECT_EQ(view.knowledge({2, 2}), Knowledge::obstacle);
  for (int i = 0; i < 6; ++i) {
    belief.fuse({{2, 2}, 0.2});
  }
  view.revise(belief, belief.take_changed());
  EXPECT_TRUE(view.known_free({2, 2}));
  EXPECT_EQ(view.status({2, 2}), CoverageStatus::covered);

  view.revise({1, 1}, Knowledge::unknown);
  EXPECT_EQ(view.status({1, 1}), CoverageStatus::unexplored);
  view.revise({1, 1}, Knowledge::obstacle);
  EXPECT_EQ(view.knowledge({1, 1}), Knowledge::obstacle);
  EXPECT_EQ(view.status({1, 1}), CoverageStatus::visible);
  EXPECT_FALSE(test::error_message<Error>([&] { view.revise({4, 0}, Knowledge::free); }).empty());
  const OccupancyBelief other(5, 4);
  EXPECT_NE(test::error_message<Error>([&] {
              view.revise(other, {0, 0, 1, 1});
            }).find("5 x 4"),
            std::string::npos);
}

// The planner routes round a cell revised to an obstacle: in a 3-wide
// strip whose middle cell a person occupies, no plan passes through it.
TEST(GlobalViewRevision, ThePlannerNeverPlansThroughARevisedObstacle) {
  GlobalView view(7, 3);
  LocalView local(7, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 7; ++x) {
      x < 3 ? local.mark_covered({x, y}) : local.record({{x, y}, 0.0});
    }
  }
  view.merge(local);
  for (const Cell person : {Cell{2, 1}, Cell{3, 1}}) {
    view.revise(person, Knowledge::obstacle);
  }
  GlobalPlanner planner(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  std::vector<RobotState> robots{{{0, 1}, Heading::east}};
  bool reached_work = false;
  for (int horizon = 0; horizon < 4; ++horizon) {
    const HorizonPlan plan = planner.plan(view, robots, 0);
    for (const RobotState& s : plan.trajectories[0]) {
      EXPECT_NE(s.cell, (Cell{2, 1}));
      EXPECT_NE(s.cell, (Cell{3, 1}));
      reached_work = reached_work || s.cell.x >= 3;
    }
    robots[0] = plan.trajectories[0].back();
  }
  EXPECT_TRUE(reached_work);
}

}  // namespace
}  // namespace rhocop
