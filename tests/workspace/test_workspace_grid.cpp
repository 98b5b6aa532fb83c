#include <gtest/gtest.h>

#include <algorithm>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/workspace_grid.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

using test::error_message;

TEST(WorkspaceGrid, FromRowsReadsCellsAtXAndY) {
  const auto g = WorkspaceGrid::from_rows({"..@", "?.."});
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.state({2, 0}), CellState::obstacle);
  EXPECT_EQ(g.state({0, 1}), CellState::unknown);
  EXPECT_TRUE(g.is_free({1, 1}));
  EXPECT_FALSE(g.state({3, 0}).has_value());
  EXPECT_FALSE(g.state({0, -1}).has_value());
  EXPECT_FALSE(g.is_free({-1, 0}));
  EXPECT_EQ(g.count(CellState::free), 4);
  EXPECT_EQ(g.count(CellState::obstacle), 1);
  EXPECT_EQ(g.count(CellState::unknown), 1);
}

TEST(WorkspaceGrid, RejectsImpossibleDimensionsBeforeAllocating) {
  EXPECT_NE(error_message<Error>([] { WorkspaceGrid(0, 5); }).find("at least 1"),
            std::string::npos);
  EXPECT_NE(error_message<LimitError>([] { WorkspaceGrid(100000000, 100000000); }).find("limit"),
            std::string::npos);
  EXPECT_NE(error_message<LimitError>([] { WorkspaceGrid(30000, 30000); }).find("cells"),
            std::string::npos);
  EXPECT_NE(error_message<Error>([] {
              (void)WorkspaceGrid::from_rows({"..", "..."});
            }).find("row 1"),
            std::string::npos);
  EXPECT_NE(error_message<Error>([] { (void)WorkspaceGrid::from_rows({".x"}); }).find("'x'"),
            std::string::npos);
}

TEST(WorkspaceGrid, SetOutsideThrows) {
  WorkspaceGrid g(2, 2);
  EXPECT_NE(error_message<Error>([&] {
              g.set({2, 0}, CellState::free);
            }).find("outside"),
            std::string::npos);
}

TEST(FreeComponents, LabelsFourConnectedRegions) {
  // Diagonal contact does not connect: 4-connectivity.
  const auto g = WorkspaceGrid::from_rows({
      "..@..",
      "..@@.",
      "@@.@.",
      "...@.",
  });
  const FreeComponents c = free_components(g);
  ASSERT_EQ(c.size.size(), 3U);
  EXPECT_EQ(c.size[static_cast<std::size_t>(*c.largest())], 5);
  EXPECT_EQ(c.label(0, 0), c.label(1, 1));
  EXPECT_NE(c.label(1, 1), c.label(2, 2));
  EXPECT_EQ(c.label(2, 2), c.label(3, 0));
  EXPECT_EQ(c.label(0, 2), -1);
  const WorkspaceSummary s = summarize(g);
  EXPECT_EQ(s.free_cells, 13);
  EXPECT_EQ(s.obstacle_cells, 7);
  EXPECT_EQ(s.largest_component, 5);
}

TEST(FreeComponents, SumOfSizesIsTheFreeCount) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto g =
        make_random_workspace({.width = 23, .height = 17, .obstacle_density = 0.35, .seed = seed});
    const FreeComponents c = free_components(g);
    std::int64_t sum = 0;
    for (auto n : c.size) {
      sum += n;
    }
    EXPECT_EQ(sum, g.count(CellState::free));
    EXPECT_EQ((c.label >= 0).count(), g.count(CellState::free));
  }
}

TEST(ReachableFreeCells, StopsAtObstaclesAndBlockedCells) {
  const auto g = WorkspaceGrid::from_rows({
      ".....",
      "@@@@.",
      ".....",
  });
  EXPECT_EQ(reachable_free_cells(g, {{0, 0}}).size(), 11U);
  // Blocking the gap at (4, 1) cuts the bottom row off.
  EXPECT_EQ(reachable_free_cells(g, {{0, 0}}, {{4, 1}}).size(), 5U);
  // A seed on an obstacle reaches nothing.
  EXPECT_TRUE(reachable_free_cells(g, {{0, 1}}).empty());
}

TEST(WorkspaceGrid, EqualityComparesEveryCell) {
  auto a = make_empty_workspace(4, 3);
  auto b = make_empty_workspace(4, 3);
  EXPECT_EQ(a, b);
  b.set({3, 2}, CellState::obstacle);
  EXPECT_FALSE(a == b);
  EXPECT_FALSE(make_empty_workspace(3, 4) == make_empty_workspace(4, 3));
}

TEST(WorkspaceGrid, BoundsAndRawDescribeEveryCell) {
  WorkspaceGrid g(7, 3);
  g.set({6, 2}, CellState::obstacle);
  g.set({0, 1}, CellState::unknown);
  EXPECT_EQ(g.bounds(), (GridRect{0, 0, 6, 2}));
  EXPECT_TRUE(g.bounds().contains({6, 2}));
  EXPECT_FALSE(g.bounds().contains({7, 0}));
  ASSERT_EQ(g.raw().rows(), 3);
  ASSERT_EQ(g.raw().cols(), 7);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 7; ++x) {
      EXPECT_EQ(static_cast<CellState>(g.raw()(y, x)), *g.state({x, y}));
    }
  }
  EXPECT_EQ(static_cast<CellState>(g.raw()(2, 6)), CellState::obstacle);
}

}  // namespace
}  // namespace rhocop
