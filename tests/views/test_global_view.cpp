#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/workspace/generators.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

/// Local views of random walks on a random map.
std::vector<LocalView> random_local_views(const WorkspaceGrid& g, std::uint64_t seed, int robots,
                                          int steps) {
  Rng rng(seed);
  const MotionModel model(MotionModelKind::turtlebot);
  const RangeFinder sensor(default_range_finder(MotionModelKind::turtlebot));
  std::vector<LocalView> views;
  for (int r = 0; r < robots; ++r) {
    RobotState s{{static_cast<int>(rng.below(static_cast<std::uint64_t>(g.width()))),
                  static_cast<int>(rng.below(static_cast<std::uint64_t>(g.height())))},
                 kHeadings[rng.below(4)]};
    if (!g.is_free(s.cell)) {
      continue;
    }
    std::vector<RobotState> path{s};
    for (int t = 0; t < steps; ++t) {
      const auto options = model.applicable(s);
      const Primitive p = options[rng.below(options.size())];
      const RobotState next = model.post(s, p);
      if (g.is_free(next.cell)) {
        s = next;
      }
      path.push_back(s);
    }
    views.push_back(sense_along(g, std::span<const RobotState>(path), sensor));
  }
  return views;
}

TEST(GlobalView, Eq7UnitesCoveredAndVisibleLessCovered) {
  GlobalView gv(6, 6);
  LocalView a(6, 6);
  a.mark_covered({1, 1});
  a.record({{2, 1}, 0.0});
  LocalView b(6, 6);
  b.record({{1, 1}, 0.0});  // visible to b, covered by a: covered globally
  b.mark_covered({2, 1});   // visible to a, covered by b: covered globally
  b.record({{3, 1}, 1.0});
  gv.merge(a);
  gv.merge(b);
  EXPECT_EQ(gv.status({1, 1}), CoverageStatus::covered);
  EXPECT_EQ(gv.status({2, 1}), CoverageStatus::covered);
  EXPECT_EQ(gv.status({3, 1}), CoverageStatus::visible);
  EXPECT_EQ(gv.knowledge({3, 1}), Knowledge::obstacle);
  EXPECT_EQ(gv.count(CoverageStatus::covered), 2);
  EXPECT_EQ(gv.count(CoverageStatus::visible), 1);
  EXPECT_EQ(gv.count(CoverageStatus::unexplored), 33);
  EXPECT_TRUE(gv.known_free({2, 1}));
  EXPECT_FALSE(gv.known_free({3, 1}));
  EXPECT_FALSE(gv.known_free({-1, 0}));
}

TEST(GlobalView, CoveredStaysCoveredAcrossHorizons) {
  GlobalView gv(4, 4);
  LocalView first(4, 4);
  first.mark_covered({0, 0});
  gv.merge(first);
  LocalView later(4, 4);
  later.record({{0, 0}, 0.0});
  gv.merge(later);
  EXPECT_EQ(gv.status({0, 0}), CoverageStatus::covered);
}

TEST(GlobalView, AggregationIsOrderIndependentAndIdempotent) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto g =
        make_random_workspace({.width = 40, .height = 30, .obstacle_density = 0.2, .seed = seed});
    const std::vector<LocalView> views = random_local_views(g, seed, 12, 10);
    ASSERT_FALSE(views.empty());
    GlobalView forward(40, 30);
    forward.merge(std::span<const LocalView>(views));
    std::vector<std::size_t> order(views.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    Rng rng(seed + 100);
    rng.shuffle(std::span<std::size_t>(order));
    GlobalView shuffled(40, 30);
    for (std::size_t i : order) {
      shuffled.merge(views[i]);
    }
    EXPECT_EQ(forward, shuffled);
    GlobalView twice = forward;
    twice.merge(std::span<const LocalView>(views));
    EXPECT_EQ(twice, forward);
    // Knowledge never contradicts the truth.
    for (int y = 0; y < 30; ++y) {
      for (int x = 0; x < 40; ++x) {
        const Knowledge k = forward.knowledge({x, y});
        if (k != Knowledge::unknown) {
          ASSERT_EQ(k == Knowledge::free, g.is_free({x, y}));
        }
      }
    }
  }
}

TEST(GlobalView, FullyObservedKnowsEveryCell) {
  const auto g = WorkspaceGrid::from_rows({".@?", "..."});
  const GlobalView gv = GlobalView::fully_observed(g);
  EXPECT_EQ(gv.count(CoverageStatus::unexplored), 0);
  EXPECT_EQ(gv.count(CoverageStatus::visible), 6);
  EXPECT_TRUE(gv.known_free({0, 0}));
  EXPECT_EQ(gv.knowledge({1, 0}), Knowledge::obstacle);
  EXPECT_EQ(gv.knowledge({2, 0}), Knowledge::obstacle);
}

TEST(GlobalView, RefusesAViewOfAnotherMap) {
  GlobalView gv(4, 4);
  LocalView other(5, 4);
  EXPECT_FALSE(test::error_message<Error>([&] { gv.merge(other); }).empty());
}

// Two robots disagree about a cell: the obstacle report wins over the free
// one (cell_flags::knowledge: disagreement is resolved safely), whatever
// the order the views merge in; flags() and raw() agree on every cell, and
// flags() is 0 off the map.
TEST(GlobalView, AnObstacleReadingBeatsAFreeOneInEitherOrder) {
  LocalView free_there(5, 4);
  free_there.record({{2, 2}, 0.0});
  LocalView wall_there(5, 4);
  wall_there.record({{2, 2}, 1.0});
  for (const bool wall_first : {false, true}) {
    SCOPED_TRACE(wall_first);
    GlobalView gv(5, 4);
    gv.merge(wall_first ? wall_there : free_there);
    gv.merge(wall_first ? free_there : wall_there);
    EXPECT_EQ(gv.knowledge({2, 2}), Knowledge::obstacle);
    EXPECT_FALSE(gv.known_free({2, 2}));
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 5; ++x) {
        EXPECT_EQ(gv.flags({x, y}), gv.raw()(y, x));
      }
    }
    EXPECT_EQ(gv.flags({5, 0}), 0);
    EXPECT_EQ(gv.flags({0, -1}), 0);
    EXPECT_EQ(gv.raw().rows(), 4);
    EXPECT_EQ(gv.raw().cols(), 5);
  }
}

}  // namespace
}  // namespace rhocop
