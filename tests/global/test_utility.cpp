#include <gtest/gtest.h>

#include "rhocop/global/utility.hpp"
#include "test_helpers/views.hpp"

namespace rhocop {
namespace {

using test::view_of;

TEST(CellUtilities, Eq10CountsTheNeighbours) {
  const GlobalView view = view_of({
      "?cc",
      "?vv",
      "@c?",
  });
  const GridArray<double> u =
      cell_utilities(view, {.unexplored = 0.5, .visible = 0.1, .covered = 0.5});
  // Centre (1,1): unexplored (0,0), (0,1), (2,2): 3; visible (2,1): 1;
  // covered (1,0), (2,0), (1,2): 3; the obstacle (0,2) counts nothing.
  EXPECT_NEAR(u(1, 1), 0.5 * 3 + 0.1 * 1 + 0.5 * 3, 1e-12);
  // (2,1): unexplored (2,2); visible (1,1); covered (1,0), (2,0), (1,2).
  EXPECT_NEAR(u(1, 2), 0.5 * 1 + 0.1 * 1 + 0.5 * 3, 1e-12);
  // Covered (9b), unexplored and obstacle cells are worth nothing here.
  EXPECT_EQ(u(0, 1), 0.0);
  EXPECT_EQ(u(0, 0), 0.0);
  EXPECT_EQ(u(2, 0), 0.0);
}

TEST(CellUtilities, BoundaryNeighboursAreTheMapsEdgeAndKnownObstacles) {
  const GlobalView view = view_of({
      "vvv?",
      "v@vv",
      "vvvv",
  });
  EXPECT_EQ(boundary_neighbours(view, {0, 0}), 6);  // five beyond the map, the obstacle
  EXPECT_EQ(boundary_neighbours(view, {2, 0}), 4);  // three beyond, the obstacle; '?' is not one
  EXPECT_EQ(boundary_neighbours(view, {3, 1}), 3);  // the right edge only
  EXPECT_EQ(boundary_neighbours(view, {2, 1}), 1);  // the obstacle only
}

TEST(CellUtilities, WeightStrategiesOfTableIV) {
  const GlobalView view = view_of({"?v", "cc"});
  // (1,0): unexplored 1, covered 2.
  const auto at = [&](UtilityWeights w) { return cell_utilities(view, w)(0, 1); };
  EXPECT_NEAR(at({.unexplored = 1.0, .visible = 0.1, .covered = 0.1}), 1.2, 1e-12);  // HLL
  EXPECT_NEAR(at({.unexplored = 0.1, .visible = 0.1, .covered = 1.0}), 2.1, 1e-12);  // LLH
  EXPECT_NEAR(at({.unexplored = 0.5, .visible = 0.5, .covered = 0.1}), 0.7, 1e-12);  // MML
  EXPECT_NEAR(at({.unexplored = 0.5, .visible = 0.1, .covered = 0.5}), 1.5, 1e-12);  // MLM
}

TEST(PotentialField, IsolatedCellPullsCoveredCellsAround) {
  const GlobalView view = view_of({
      "ccccc",
      "ccccc",
      "ccvcc",
      "ccccc",
      "ccccc",
  });
  EXPECT_TRUE(is_isolated(view, {2, 2}));
  EXPECT_FALSE(is_isolated(view, {1, 1}));
  GridArray<double> u = GridArray<double>::Zero(5, 5);
  add_isolated_cell_fields(view, u, 2, 1.0);
  EXPECT_NEAR(u(2, 1), 1.0 - 1.0 / 3.0, 1e-12);  // distance 1 of radius 2
  EXPECT_NEAR(u(2, 0), 1.0 - 2.0 / 3.0, 1e-12);  // distance 2
  EXPECT_EQ(u(0, 0), 0.0);                       // distance sqrt(8) > 2
  EXPECT_GT(u(1, 2), u(0, 2));                   // stronger closer in
  // The field peaks on the cell itself, above a horizon's worth of steps
  // through its covered cells, so that it draws robots into the cell.
  EXPECT_NEAR(u(2, 2), 1.0 * (2 + 1), 1e-12);
}

TEST(PotentialField, SurroundedRobotIsLedToTheNearestVisibleCell) {
  const GlobalView view = view_of({
      "cccccv",
      "c@@@@@",
      "cccccc",
  });
  EXPECT_TRUE(is_surrounded(view, {0, 2}));
  const auto paths = paths_to_nearest_targets(view, {0, 2}, GuidanceTarget::visible, {}, 1);
  ASSERT_EQ(paths.size(), 1U);
  const auto* path = &paths.front();
  EXPECT_EQ(path->front(), (Cell{0, 1}));
  EXPECT_EQ(path->back(), (Cell{5, 0}));
  EXPECT_EQ(path->size(), 7U);
  GridArray<double> u = GridArray<double>::Zero(3, 6);
  add_path_field(view, u, *path, 3, 1.0);
  EXPECT_NEAR(u(1, 0), 1.0 + 1.0 / 3, 1e-12);
  EXPECT_NEAR(u(0, 0), 1.0 + 2.0 / 3, 1e-12);
  EXPECT_NEAR(u(0, 1), 2.0, 1e-12);
  EXPECT_EQ(u(0, 2), 0.0);  // only the first L covered cells
}

TEST(PotentialField, FrontierTargetsReachUnexploredCellsAndRespectBlocks) {
  const GlobalView view = view_of({
      "cc?",
      "ccc",
  });
  // No visible cell, but an unexplored one next to the known floor.
  EXPECT_TRUE(paths_to_nearest_targets(view, {0, 0}, GuidanceTarget::visible, {}, 3).empty());
  const auto paths = paths_to_nearest_targets(view, {0, 0}, GuidanceTarget::frontier, {}, 3);
  ASSERT_EQ(paths.size(), 1U);
  EXPECT_EQ(paths[0].back(), (Cell{2, 0}));
  GridArray<std::uint8_t> blocked = GridArray<std::uint8_t>::Zero(2, 3);
  blocked(0, 1) = 1;
  blocked(1, 1) = 1;
  EXPECT_TRUE(paths_to_nearest_targets(view, {0, 0}, GuidanceTarget::frontier, blocked, 3).empty());
}

TEST(Guidance, PairsRobotsAndTargetsNearestFirstAndKeepsLastTargets) {
  // Two visible cells at the ends of a corridor, two robots between them.
  const GlobalView view = view_of({"vccccccv"});
  const std::vector<Cell> robots{{2, 0}, {3, 0}};
  const std::vector<std::uint8_t> guided{1, 1};
  auto paths = assign_guidance(view, robots, guided, GuidanceTarget::visible, {}, {}, true);
  ASSERT_TRUE(paths[0] && paths[1]);
  EXPECT_EQ(paths[0]->back(), (Cell{0, 0}));  // 2 steps for robot 0
  EXPECT_EQ(paths[1]->back(), (Cell{7, 0}));  // what is left for robot 1
  // A lone robot 3 steps from (0,0) and 4 from (7,0) heads for (0,0),
  // unless (7,0) was its target last time: 4 steps then count as 2.8.
  const std::vector<Cell> lone{{3, 0}};
  const std::vector<std::uint8_t> one{1};
  paths = assign_guidance(view, lone, one, GuidanceTarget::visible, {}, {}, true);
  EXPECT_EQ(paths[0]->back(), (Cell{0, 0}));
  const std::vector<std::optional<Cell>> previous{Cell{7, 0}};
  paths = assign_guidance(view, lone, one, GuidanceTarget::visible, {}, previous, true);
  EXPECT_EQ(paths[0]->back(), (Cell{7, 0}));
  // Not exclusive: both head for their nearest.
  paths = assign_guidance(view, robots, guided, GuidanceTarget::visible, {}, {}, false);
  EXPECT_EQ(paths[0]->back(), (Cell{0, 0}));
  EXPECT_EQ(paths[1]->back(), (Cell{0, 0}));
  // A robot that is not guided gets nothing.
  paths = assign_guidance(view, robots, std::vector<std::uint8_t>{0, 1}, GuidanceTarget::visible,
                          {}, {}, true);
  EXPECT_FALSE(paths[0].has_value());
  EXPECT_EQ(paths[1]->back(), (Cell{0, 0}));
}

}  // namespace
}  // namespace rhocop
