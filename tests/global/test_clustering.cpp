#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/global/clustering.hpp"

#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

/// `count` distinct cells of a `side` x `side` map, drawn from `seed`.
std::vector<Cell> distinct_cells(std::uint64_t seed, std::size_t count, int side) {
  Rng rng(seed);
  std::vector<Cell> cells;
  std::set<std::pair<int, int>> used;
  while (cells.size() < count) {
    const Cell c{static_cast<int>(rng.below(static_cast<std::uint64_t>(side))),
                 static_cast<int>(rng.below(static_cast<std::uint64_t>(side)))};
    if (used.insert({c.x, c.y}).second) {
      cells.push_back(c);
    }
  }
  return cells;
}

TEST(Clusterer, JoinsRobotsWithinTwoLminPlusOne) {
  // L_min = 2: edges of length <= 5 stay. (0,0)-(3,4) is exactly 5;
  // (3,4)-(9,4) is 6 and is cut; (9,4)-(9,8) is 4.
  const std::vector<Cell> robots{{0, 0}, {3, 4}, {9, 4}, {9, 8}, {30, 30}};
  const Clusterer clusterer(2);
  EXPECT_DOUBLE_EQ(clusterer.max_edge(), 5.0);
  const auto clusters = clusterer.cluster(robots);
  ASSERT_EQ(clusters.size(), 3U);
  EXPECT_EQ(clusters[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(clusters[1], (std::vector<int>{2, 3}));
  EXPECT_EQ(clusters[2], (std::vector<int>{4}));
}

TEST(Clusterer, ChainsMakeOneClusterAndDroppedRobotsAreLeftOut) {
  const std::vector<Cell> robots{{0, 0}, {5, 0}, {10, 0}, {15, 0}};
  EXPECT_EQ(Clusterer(2).cluster(robots).size(), 1U);
  const std::vector<std::uint8_t> operational{1, 1, 0, 1};
  const auto clusters = Clusterer(2).cluster(robots, operational);
  ASSERT_EQ(clusters.size(), 2U);
  EXPECT_EQ(clusters[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(clusters[1], (std::vector<int>{3}));
  EXPECT_THAT(test::error_message<Error>([&] { Clusterer(0); }),
              testing::HasSubstr("L_min 0: must be at least 1"));
}

TEST(Clusterer, MatchesAllPairsOnRandomTeams) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    std::vector<Cell> robots;
    robots.reserve(60);
    for (int i = 0; i < 60; ++i) {
      robots.push_back({static_cast<int>(rng.below(80)), static_cast<int>(rng.below(80))});
    }
    const int lmin = 1 + static_cast<int>(seed % 3);
    const auto clusters = Clusterer(lmin).cluster(robots);
    std::vector<int> label(robots.size(), -1);
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      for (int r : clusters[k]) {
        label[static_cast<std::size_t>(r)] = static_cast<int>(k);
      }
    }
    const double limit = 2.0 * lmin + 1;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      ASSERT_NE(label[i], -1);
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const double d = std::hypot(robots[i].x - robots[j].x, robots[i].y - robots[j].y);
        if (d <= limit) {
          EXPECT_EQ(label[i], label[j]);
        }
      }
    }
    // Different clusters are farther apart than the limit, robot by robot.
    for (std::size_t a = 0; a < clusters.size(); ++a) {
      for (std::size_t b = a + 1; b < clusters.size(); ++b) {
        for (int i : clusters[a]) {
          for (int j : clusters[b]) {
            const Cell p = robots[static_cast<std::size_t>(i)];
            const Cell q = robots[static_cast<std::size_t>(j)];
            EXPECT_GT(std::hypot(p.x - q.x, p.y - q.y), limit);
          }
        }
      }
    }
  }
}

TEST(HorizonEstimator, FollowsTheRuleOfIVA2) {
  const HorizonEstimator e(2, 4);  // Table VII
  EXPECT_EQ(e.horizon(0, 1), 2);   // L(0) = L_min
  EXPECT_EQ(e.horizon(3, 1), 5);   // L_min + rho - 1
  EXPECT_EQ(e.horizon(3, 3), 3);
  EXPECT_EQ(e.horizon(3, 4), 2);  // rho <= |C|max
  EXPECT_EQ(e.horizon(3, 9), 2);
  EXPECT_THAT(test::error_message<Error>([&] { HorizonEstimator(2, 0); }),
              testing::HasSubstr("rho (cluster size threshold) 0: must be at least 1"));
}

TEST(BoundClusters, SquaresClippedToTheMapAndMergedUntilDisjoint) {
  const GridRect map{0, 0, 19, 19};
  // Two single-robot clusters 4 apart in x and y: their 5 x 5 squares
  // share a corner column and row, so they merge.
  const std::vector<Cell> robots{{1, 1}, {5, 5}, {15, 15}};
  const auto boxed = bound_clusters({{0}, {1}, {2}}, robots, 2, map);
  ASSERT_EQ(boxed.size(), 2U);
  EXPECT_EQ(boxed[0].robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(boxed[0].box, (GridRect{0, 0, 7, 7}));  // clipped at the map's corner
  EXPECT_EQ(boxed[1].robots, (std::vector<int>{2}));
  EXPECT_EQ(boxed[1].box, (GridRect{13, 13, 17, 17}));
}

TEST(BoundClusters, BoxesNeverOverlapAndHoldTheirRobotsSquares) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    Rng rng(seed);
    std::vector<Cell> robots;
    robots.reserve(40);
    for (int i = 0; i < 40; ++i) {
      robots.push_back({static_cast<int>(rng.below(64)), static_cast<int>(rng.below(64))});
    }
    const GridRect map{0, 0, 63, 63};
    const auto boxed = bound_clusters(Clusterer(2).cluster(robots), robots, 2, map);
    std::size_t members = 0;
    for (std::size_t a = 0; a < boxed.size(); ++a) {
      members += boxed[a].robots.size();
      for (int r : boxed[a].robots) {
        const GridRect square =
            square_around(robots[static_cast<std::size_t>(r)], 2).intersected(map);
        EXPECT_EQ(boxed[a].box.united(square), boxed[a].box);
      }
      for (std::size_t b = a + 1; b < boxed.size(); ++b) {
        EXPECT_TRUE(boxed[a].box.intersected(boxed[b].box).empty());
      }
    }
    EXPECT_EQ(members, robots.size());
  }
}

TEST(SplitClusters, NoClusterAboveTheLimitBoxesStayDisjointAndHoldTheirRobots) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const std::vector<Cell> robots = distinct_cells(seed, 300, 48);
    const GridRect map{0, 0, 47, 47};
    const auto merged = bound_clusters(Clusterer(3).cluster(robots), robots, 3, map);
    std::size_t largest = 0;
    for (const BoxedCluster& c : merged) {
      largest = std::max(largest, c.robots.size());
    }
    ASSERT_GT(largest, 16U) << "the test needs a cluster to split";
    for (const int limit : {1, 5, 16}) {
      const auto split = split_clusters(merged, robots, limit);
      std::vector<int> members;
      for (std::size_t a = 0; a < split.size(); ++a) {
        EXPECT_LE(split[a].robots.size(), static_cast<std::size_t>(limit));
        EXPECT_FALSE(split[a].robots.empty());
        EXPECT_TRUE(std::is_sorted(split[a].robots.begin(), split[a].robots.end()));
        for (int r : split[a].robots) {
          members.push_back(r);
          EXPECT_TRUE(split[a].box.contains(robots[static_cast<std::size_t>(r)]));
        }
        for (std::size_t b = a + 1; b < split.size(); ++b) {
          EXPECT_TRUE(split[a].box.intersected(split[b].box).empty());
        }
        if (a > 0) {
          EXPECT_LT(split[a - 1].robots[0], split[a].robots[0]);
        }
      }
      std::sort(members.begin(), members.end());
      ASSERT_EQ(members.size(), robots.size());
      for (std::size_t r = 0; r < members.size(); ++r) {
        EXPECT_EQ(members[r], static_cast<int>(r));
      }
    }
  }
}

TEST(SplitClusters, SplitsARowOfRobotsAcrossItsOnlyVaryingSide) {
  // Robots in one column of a wide box: the cut must go across y.
  const std::vector<Cell> robots{{5, 0}, {5, 1}, {5, 2}, {5, 3}};
  const std::vector<BoxedCluster> one{{{0, 1, 2, 3}, GridRect{0, 0, 20, 3}}};
  const auto split = split_clusters(one, robots, 2);
  ASSERT_EQ(split.size(), 2U);
  EXPECT_EQ(split[0].robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(split[0].box, (GridRect{0, 0, 20, 1}));
  EXPECT_EQ(split[1].box, (GridRect{0, 2, 20, 3}));
  EXPECT_THAT(test::error_message<Error>([&] { (void)split_clusters(one, robots, 0); }),
              testing::HasSubstr("at least one robot, got 0"));
}

TEST(SplitClusters, CutsAcrossTheShorterSideWhenAsked) {
  // A wide box of robots spread both ways: across x by default, across y
  // when asked (the planner's cut for a horizon after one in which no robot
  // moved).
  const std::vector<Cell> robots{{1, 0}, {9, 3}, {14, 1}, {18, 2}};
  const std::vector<BoxedCluster> one{{{0, 1, 2, 3}, GridRect{0, 0, 20, 3}}};
  const auto usual = split_clusters(one, robots, 2);
  ASSERT_EQ(usual.size(), 2U);
  EXPECT_EQ(usual[0].box, (GridRect{0, 0, 13, 3}));
  EXPECT_EQ(usual[1].box, (GridRect{14, 0, 20, 3}));
  const auto other = split_clusters(one, robots, 2, true);
  ASSERT_EQ(other.size(), 2U);
  EXPECT_EQ(other[0].robots, (std::vector<int>{0, 2}));
  EXPECT_EQ(other[0].box, (GridRect{0, 0, 20, 1}));
  EXPECT_EQ(other[1].box, (GridRect{0, 2, 20, 3}));
}

TEST(SplitClusters, MovesItsCutsOnWhenShifted) {
  // The places a cut of x can go, nearest the median first: 14, 18, 9.
  const std::vector<Cell> robots{{1, 0}, {9, 3}, {14, 1}, {18, 2}};
  const std::vector<BoxedCluster> one{{{0, 1, 2, 3}, GridRect{0, 0, 20, 3}}};
  const auto shifted = split_clusters(one, robots, 2, false, 1);
  ASSERT_EQ(shifted.size(), 3U);
  EXPECT_EQ(shifted[0].box, (GridRect{0, 0, 13, 3}));
  EXPECT_EQ(shifted[0].robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(shifted[1].box, (GridRect{14, 0, 17, 3}));
  EXPECT_EQ(shifted[2].box, (GridRect{18, 0, 20, 3}));
  EXPECT_EQ(shifted[2].robots, (std::vector<int>{3}));
  // Cyclically: three places on, the cut is back at the median.
  const auto around = split_clusters(one, robots, 2, false, 3);
  const auto usual = split_clusters(one, robots, 2);
  ASSERT_EQ(around.size(), usual.size());
  for (std::size_t i = 0; i < usual.size(); ++i) {
    EXPECT_EQ(around[i].box, usual[i].box);
  }
  EXPECT_THROW(static_cast<void>(split_clusters(one, robots, 2, false, -1)), Error);
}

TEST(GrowBoxes, GrowsTowardTheHorizonAndStaysDisjoint) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const std::vector<Cell> robots = distinct_cells(seed, 25, 48);
    const GridRect map{0, 0, 47, 47};
    const auto before =
        split_clusters(bound_clusters(Clusterer(2).cluster(robots), robots, 2, map), robots, 4);
    auto grown = before;
    grow_boxes(grown, robots, 5, map);
    ASSERT_EQ(grown.size(), before.size());
    for (std::size_t a = 0; a < grown.size(); ++a) {
      EXPECT_EQ(grown[a].robots, before[a].robots);
      EXPECT_EQ(grown[a].box.united(before[a].box), grown[a].box) << "a box only grows";
      EXPECT_EQ(grown[a].box.intersected(map), grown[a].box);
      GridRect goal = before[a].box;
      for (int r : grown[a].robots) {
        goal = goal.united(square_around(robots[static_cast<std::size_t>(r)], 5));
      }
      EXPECT_EQ(goal.intersected(map).united(grown[a].box), goal.intersected(map))
          << "no further than L around its robots";
      for (std::size_t b = a + 1; b < grown.size(); ++b) {
        EXPECT_TRUE(grown[a].box.intersected(grown[b].box).empty());
      }
    }
  }
}

TEST(GrowBoxes, ALoneRobotGetsItsWholeHorizonAndNeighboursShareTheGap) {
  const std::vector<Cell> robots{{10, 10}, {30, 10}, {37, 10}};
  std::vector<BoxedCluster> clusters{{{0}, square_around(robots[0], 3)},
                                     {{1}, square_around(robots[1], 3)},
                                     {{2}, GridRect{34, 7, 40, 13}}};
  grow_boxes(clusters, robots, 6, GridRect{0, 0, 41, 19});
  EXPECT_EQ(clusters[0].box, (GridRect{4, 4, 16, 16}));
  // Robots 1 and 2 are 7 apart: their boxes meet in between and stop.
  EXPECT_EQ(clusters[1].box.x1 + 1, clusters[2].box.x0);
  EXPECT_EQ(clusters[1].box.x0, 24);
  EXPECT_EQ(clusters[2].box.x1, 41);
  EXPECT_EQ(clusters[1].box.y0, 4);
  EXPECT_EQ(clusters[2].box.y1, 16);
}

// With max_robots 1 (the paper preset's boxes in a stall) a crowd keeps
// its box and the lone robot beside it grows up to it.
TEST(GrowBoxes, ACrowdAboveMaxRobotsKeepsItsBox) {
  const std::vector<Cell> robots{{10, 10}, {11, 10}, {30, 10}};
  const GridRect crowd = GridRect{8, 8, 13, 12};
  std::vector<BoxedCluster> clusters{{{0, 1}, crowd}, {{2}, square_around(robots[2], 2)}};
  grow_boxes(clusters, robots, 6, GridRect{0, 0, 41, 19}, 1);
  EXPECT_EQ(clusters[0].box, crowd);
  EXPECT_EQ(clusters[1].box, (GridRect{24, 4, 36, 16}));
  grow_boxes(clusters, robots, 6, GridRect{0, 0, 41, 19});
  EXPECT_NE(clusters[0].box, crowd);
}

}  // namespace
}  // namespace rhocop
