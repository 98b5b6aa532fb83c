#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/grid_frame.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

constexpr double kPi = std::numbers::pi;

GridFrame frame(int width, int height, double resolution, WorldPoint origin, double yaw = 0.0) {
  GridFrame f;
  f.width = width;
  f.height = height;
  f.resolution = resolution;
  f.origin = origin;
  f.origin_yaw = yaw;
  return f;
}

void expect_near(WorldPoint a, WorldPoint b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
}

TEST(GridFrame, RowZeroIsTheTopOfTheMapAndTheOriginItsLowerLeftCorner) {
  const GridFrame f = frame(4, 3, 0.5, {10.0, -2.0});
  expect_near(f.cell_center({0, 2}), {10.25, -1.75});  // the bottom-left cell
  expect_near(f.cell_center({0, 0}), {10.25, -0.75});  // the top-left cell
  expect_near(f.cell_center({3, 0}), {11.75, -0.75});
  EXPECT_EQ(f.cell_at({10.0, -2.0}), (Cell{0, 2}));  // the corner belongs to its cell
  EXPECT_EQ(f.cell_at({10.49, -1.51}), (Cell{0, 2}));
  EXPECT_EQ(f.cell_at({10.5, -1.5}), (Cell{1, 1}));  // a shared corner: up and right
  EXPECT_EQ(f.cell_at({9.99, -1.0}), std::nullopt);
  EXPECT_EQ(f.cell_at({12.0, -1.0}), std::nullopt);  // the right edge is outside
  EXPECT_EQ(f.cell_at({11.0, -0.5}), std::nullopt);  // and the top edge
}

TEST(GridFrame, CellsAndWorldPointsRoundTripInARotatedFrame) {
  const GridFrame f = frame(7, 5, 0.05, {-3.0, 4.0}, 0.7);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      EXPECT_EQ(f.cell_at(f.cell_center({x, y})), (Cell{x, y}));
    }
  }
  // A quarter turn: the grid's +x runs along the world's +y.
  const GridFrame q = frame(2, 2, 1.0, {0.0, 0.0}, kPi / 2);
  expect_near(q.cell_center({1, 1}), {-0.5, 1.5});
  EXPECT_EQ(q.cell_at({-1.5, 0.5}), (Cell{0, 0}));
}

TEST(GridFrame, HeadingsFaceTheirYawsAndBack) {
  const GridFrame f = frame(3, 3, 1.0, {0.0, 0.0});
  EXPECT_NEAR(f.yaw_of(Heading::east), 0.0, 1e-12);
  EXPECT_NEAR(f.yaw_of(Heading::north), kPi / 2, 1e-12);
  EXPECT_NEAR(std::abs(f.yaw_of(Heading::west)), kPi, 1e-12);
  EXPECT_NEAR(f.yaw_of(Heading::south), -kPi / 2, 1e-12);
  // North points up the map, toward row 0: from cell (1, 1) one step along
  // its yaw lands in (1, 0).
  const WorldPoint c = f.cell_center({1, 1});
  const double yaw = f.yaw_of(Heading::north);
  EXPECT_EQ(f.cell_at({c.x + std::cos(yaw), c.y + std::sin(yaw)}), (Cell{1, 0}));
  const GridFrame r = frame(3, 3, 1.0, {0.0, 0.0}, 2.0);
  for (Heading h : kHeadings) {
    EXPECT_EQ(r.heading_of(r.yaw_of(h)), h);
    EXPECT_EQ(r.heading_of(r.yaw_of(h) + 0.7), h);
    EXPECT_EQ(r.heading_of(r.yaw_of(h) - 0.7 + 4 * kPi), h);
  }
  EXPECT_EQ(f.heading_of(kPi / 4), Heading::north);  // a tie goes counterclockwise
  EXPECT_EQ(f.heading_of(-kPi / 4), Heading::east);
}

TEST(GridFrame, ACoarseCellIsCentredOnItsFineCells) {
  const GridFrame fine = frame(11, 8, 0.1, {2.0, 3.0}, 0.3);
  const GridFrame coarse = fine.coarsened(3);
  EXPECT_EQ(coarse.width, 3);
  EXPECT_EQ(coarse.height, 2);
  EXPECT_NEAR(coarse.resolution, 0.3, 1e-12);
  for (int cy = 0; cy < coarse.height; ++cy) {
    for (int cx = 0; cx < coarse.width; ++cx) {
      WorldPoint mean;
      for (int dy = 0; dy < 3; ++dy) {
        for (int dx = 0; dx < 3; ++dx) {
          const WorldPoint p = fine.cell_center({3 * cx + dx, 3 * cy + dy});
          mean.x += p.x / 9;
          mean.y += p.y / 9;
        }
      }
      expect_near(coarse.cell_center({cx, cy}), mean);
    }
  }
  EXPECT_THAT(test::error_message<Error>([&] { (void)fine.coarsened(9); }),
              testing::HasSubstr("no coarse cells of 9 x 9"));
}

TEST(GridFrame, BadFramesAreRefused) {
  EXPECT_THAT(test::error_message<Error>([] {
                frame(3, 3, 0.0, {0, 0}).check();
              }),
              testing::HasSubstr("resolution must be a positive number of metres, not 0"));
  EXPECT_THAT(test::error_message<Error>([] {
                frame(3, 3, 1.0, {NAN, 0}).check();
              }),
              testing::HasSubstr("origin must be finite"));
  EXPECT_THROW(frame(0, 3, 1.0, {0, 0}).check(), Error);
}

TEST(OccupancyGrid, TheFirstRowOfTheBufferIsTheBottomOfTheMap) {
  // 3 x 2: bottom row free, unknown, occupied; top row 19, 20, 66.
  const std::vector<std::int8_t> data{0, -1, 100, 19, 20, 66};
  const GridFrame f = frame(3, 2, 0.05, {1.0, 1.0});
  const LoadedWorkspace w = workspace_from_occupancy_grid(data, f);
  EXPECT_EQ(w.grid.state({0, 1}), CellState::free);
  EXPECT_EQ(w.grid.state({1, 1}), CellState::unknown);
  EXPECT_EQ(w.grid.state({2, 1}), CellState::obstacle);
  EXPECT_EQ(w.grid.state({0, 0}), CellState::free);      // 0.19 < free_thresh 0.196
  EXPECT_EQ(w.grid.state({1, 0}), CellState::unknown);   // between the thresholds
  EXPECT_EQ(w.grid.state({2, 0}), CellState::obstacle);  // 0.66 > occupied_thresh 0.65
  ASSERT_TRUE(w.frame.has_value());
  EXPECT_EQ(*w.frame, f);
  EXPECT_EQ(w.cell_size_m, 0.05);
  // The buffer's cell 0 is at the frame's origin.
  EXPECT_EQ(w.frame->cell_at({1.01, 1.01}), (Cell{0, 1}));
}

TEST(OccupancyGrid, BadBuffersAreNamed) {
  const GridFrame f = frame(2, 2, 1.0, {0, 0});
  const std::vector<std::int8_t> short_data{0, 0, 0};
  EXPECT_THAT(
      test::error_message<Error>([&] { (void)workspace_from_occupancy_grid(short_data, f); }),
      testing::HasSubstr("3 occupancy values for a 2 x 2 grid, which has 4"));
  const std::vector<std::int8_t> bad{0, 0, 0, 101};
  EXPECT_THAT(
      test::error_message<Error>([&] { (void)workspace_from_occupancy_grid(bad, f); }),
      testing::HasSubstr("occupancy value 101 at index 3 (row 1 from the bottom, column 1)"));
  const std::vector<std::int8_t> ok{0, 0, 0, 0};
  OccupancyThresholds t;
  t.free_thresh = 0.9;
  EXPECT_THAT(test::error_message<Error>([&] { (void)workspace_from_occupancy_grid(ok, f, t); }),
              testing::HasSubstr("free_thresh (0.9) <= occupied_thresh (0.65)"));
}

TEST(OccupancyGrid, ARosMapKeepsItsFrameWhetherCoarsenedOrNot) {
  const auto yaml = test::data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml");
  const LoadedWorkspace fine = load_workspace(yaml);
  ASSERT_TRUE(fine.frame.has_value());
  EXPECT_EQ(fine.frame->width, fine.grid.width());
  EXPECT_EQ(fine.frame->height, fine.grid.height());
  EXPECT_DOUBLE_EQ(fine.frame->resolution, 0.1);
  const LoadedWorkspace coarse = load_workspace(yaml, 1.0);
  ASSERT_TRUE(coarse.frame.has_value());
  EXPECT_EQ(*coarse.frame, fine.frame->coarsened(10));
  EXPECT_EQ(coarse.frame->width, coarse.grid.width());
  EXPECT_FALSE(load_workspace(test::data_file("maps/movingai/empty-8-8.map")).frame.has_value());
}

}  // namespace
}  // namespace rhocop
