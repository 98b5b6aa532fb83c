#include <gtest/gtest.h>

#include <cmath>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/generators.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

using test::error_message;

std::int64_t adjacent_free_pairs(const WorkspaceGrid& g) {
  std::int64_t pairs = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.is_free({x, y})) {
        pairs += (g.is_free({x + 1, y}) ? 1 : 0) + (g.is_free({x, y + 1}) ? 1 : 0);
      }
    }
  }
  return pairs;
}

TEST(Generators, EmptyIsAllFree) {
  const auto g = make_empty_workspace(7, 5);
  EXPECT_EQ(g.count(CellState::free), 35);
}

TEST(Generators, RandomHasExactlyTheDensityAndDependsOnTheSeed) {
  for (double density : {0.0, 0.1, 0.2, 0.5}) {
    const auto g =
        make_random_workspace({.width = 32, .height = 32, .obstacle_density = density, .seed = 9});
    EXPECT_EQ(g.count(CellState::obstacle), std::llround(density * 1024));
  }
  const auto a = make_random_workspace({.seed = 1});
  const auto b = make_random_workspace({.seed = 1});
  const auto c = make_random_workspace({.seed = 2});
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a == c);
  EXPECT_FALSE(
      error_message<Error>([] { (void)make_random_workspace({.obstacle_density = 1.0}); }).empty());
  EXPECT_FALSE(error_message<Error>([] {
                 (void)make_random_workspace({.obstacle_density = std::nan("")});
               }).empty());
}

TEST(Generators, RoomsAreAllConnected) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    for (int room : {1, 3, 7}) {
      const auto g = make_rooms_workspace({.width = 29 + static_cast<int>(seed % 5),
                                           .height = 20 + static_cast<int>(seed % 3),
                                           .room_size = room,
                                           .seed = seed});
      const WorkspaceSummary s = summarize(g);
      ASSERT_GT(s.free_cells, 0);
      EXPECT_EQ(s.largest_component, s.free_cells) << "seed " << seed << " room " << room;
    }
  }
  EXPECT_EQ(make_rooms_workspace({.seed = 4}), make_rooms_workspace({.seed = 4}));
  EXPECT_FALSE(make_rooms_workspace({.seed = 4}) == make_rooms_workspace({.seed = 5}));
  EXPECT_FALSE(error_message<Error>([] { (void)make_rooms_workspace({.room_size = 0}); }).empty());
}

TEST(Generators, MazeIsAPerfectMaze) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto g = make_maze_workspace({.width = 31, .height = 21, .seed = seed});
    const WorkspaceSummary s = summarize(g);
    EXPECT_EQ(s.largest_component, s.free_cells);
    // 16 x 11 corridor cells joined by a spanning tree: 175 passages.
    EXPECT_EQ(s.free_cells, 16 * 11 + 175);
    // A tree of free cells: one fewer adjacency than cells.
    EXPECT_EQ(adjacent_free_pairs(g), s.free_cells - 1);
  }
}

TEST(Generators, WideCorridorMazeIsConnected) {
  const auto g = make_maze_workspace({.width = 40, .height = 40, .corridor_width = 3, .seed = 5});
  const WorkspaceSummary s = summarize(g);
  EXPECT_GT(s.free_cells, 0);
  EXPECT_EQ(s.largest_component, s.free_cells);
  EXPECT_FALSE(error_message<Error>([] {
                 (void)make_maze_workspace({.width = 2, .height = 2, .corridor_width = 4});
               }).empty());
}

}  // namespace
}  // namespace rhocop
