#include <gtest/gtest.h>

#include "rhocop/core/error.hpp"
#include "rhocop/views/local_view.hpp"
#include "rhocop/workspace/generators.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

TEST(LocalView, Eq5ClassifiesByTheThresholds) {
  LocalView v(10, 10, {.eta_min = 0.3, .eta_max = 0.7});
  v.record({{1, 1}, 0.1});  // < eta_min: free, visible
  v.record({{2, 1}, 0.9});  // > eta_max: obstacle, visible
  v.record({{3, 1}, 0.3});  // at eta_min: unexplored
  v.record({{4, 1}, 0.7});  // at eta_max: unexplored
  v.record({{5, 1}, 0.5});  // between: unexplored
  EXPECT_EQ(v.status({1, 1}), CoverageStatus::visible);
  EXPECT_EQ(v.knowledge({1, 1}), Knowledge::free);
  EXPECT_EQ(v.status({2, 1}), CoverageStatus::visible);
  EXPECT_EQ(v.knowledge({2, 1}), Knowledge::obstacle);
  for (int x = 3; x <= 5; ++x) {
    EXPECT_EQ(v.status({x, 1}), CoverageStatus::unexplored);
    EXPECT_EQ(v.knowledge({x, 1}), Knowledge::unknown);
  }
  EXPECT_EQ(v.status({9, 9}), CoverageStatus::unexplored);
}

TEST(LocalView, CoveredBeatsVisibleAndIsFree) {
  LocalView v(4, 4);
  v.record({{1, 1}, 1.0});
  v.mark_covered({1, 1});
  EXPECT_EQ(v.status({1, 1}), CoverageStatus::covered);
  EXPECT_EQ(v.knowledge({1, 1}), Knowledge::free);
}

TEST(LocalView, WindowGrowsAndKeepsWhatWasRecorded) {
  LocalView v(100, 100);
  EXPECT_TRUE(v.window().empty());
  v.mark_covered({50, 50});
  v.record({{0, 0}, 0.0});
  v.record({{99, 99}, 1.0});
  EXPECT_EQ(v.status({50, 50}), CoverageStatus::covered);
  EXPECT_EQ(v.knowledge({0, 0}), Knowledge::free);
  EXPECT_EQ(v.knowledge({99, 99}), Knowledge::obstacle);
  EXPECT_EQ(v.window(), (GridRect{0, 0, 99, 99}));
}

TEST(LocalView, RejectsCellsOutsideAndBadThresholds) {
  LocalView v(4, 4);
  EXPECT_FALSE(test::error_message<Error>([&] { v.mark_covered({4, 0}); }).empty());
  EXPECT_FALSE(test::error_message<Error>([&] { v.record({{0, -1}, 0.0}); }).empty());
  EXPECT_FALSE(test::error_message<Error>([] {
                 LocalView(4, 4, {.eta_min = 0.6, .eta_max = 0.5});
               }).empty());
  EXPECT_FALSE(test::error_message<Error>([] { LocalView(0, 4); }).empty());
}

TEST(SenseAlong, CoversEveryStateAndSeesAroundThem) {
  const auto g = WorkspaceGrid::from_rows({
      "........",
      "........",
      "....@...",
      "........",
  });
  const RangeFinder sensor({.range = 2, .fov_deg = 360.0});
  const std::vector<RobotState> path{
      {{0, 0}, Heading::east}, {{1, 0}, Heading::east}, {{2, 0}, Heading::east}};
  const LocalView v = sense_along(g, std::span<const RobotState>(path), sensor);
  for (const auto& s : path) {
    EXPECT_EQ(v.status(s.cell), CoverageStatus::covered);
  }
  EXPECT_EQ(v.status({4, 0}), CoverageStatus::visible);
  EXPECT_EQ(v.knowledge({4, 0}), Knowledge::free);
  EXPECT_EQ(v.status({6, 0}), CoverageStatus::unexplored);  // beyond range of every state
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      // Nothing known contradicts the truth.
      const Knowledge k = v.knowledge({x, y});
      if (k != Knowledge::unknown) {
        EXPECT_EQ(k == Knowledge::free, g.is_free({x, y}));
      }
    }
  }
}

}  // namespace
}  // namespace rhocop
