#include <gtest/gtest.h>

#include <map>
#include <set>

#include "rhocop/core/error.hpp"
#include "rhocop/experiments/bench_report.hpp"
#include "rhocop/experiments/suites.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

/// The folders of the maps this repository ships.
std::vector<std::filesystem::path> shipped_maps() {
  return {test::data_file("maps")};
}

TEST(Suites, NamesRoundTrip) {
  for (const SuiteKind kind :
       {SuiteKind::paper, SuiteKind::maps, SuiteKind::scale, SuiteKind::peer, SuiteKind::teams}) {
    EXPECT_EQ(parse_suite_name(suite_name(kind)), kind);
  }
  EXPECT_FALSE(parse_suite_name("Paper").has_value());
}

TEST(Suites, PaperSuiteIsTableViiiRowByRow) {
  const auto rows = suite_rows(SuiteKind::paper, false);
  ASSERT_EQ(rows.size(), 34U);  // Table VIII's 34 rows
  int solo = 0;
  for (const SuiteRow& r : rows) {
    ASSERT_TRUE(r.paper.has_value()) << r.id;
    EXPECT_GT(r.paper->iterations.mean, 0.0) << r.id;
    EXPECT_GE(r.paper->total_horizon_length.mean, r.paper->path_length.mean) << r.id;
    EXPECT_TRUE(r.map.starts_with("empty-")) << r.id;
    if (r.mode == MissionMode::solo) {
      ++solo;
      EXPECT_EQ(r.robots, 1);
    }
  }
  EXPECT_EQ(solo, 4);
  // Row 34: 128 x 128, RHOCOP, 64 robots.
  EXPECT_EQ(rows.back().map, "empty-128-128");
  EXPECT_EQ(rows.back().robots, 64);
  EXPECT_DOUBLE_EQ(rows.back().paper->total_horizon_length.mean, 678.4);
}

TEST(Suites, RowIdsAreUniqueAndQuickRowsAreASubset) {
  for (const SuiteKind kind :
       {SuiteKind::paper, SuiteKind::maps, SuiteKind::scale, SuiteKind::peer, SuiteKind::teams}) {
    const auto all = suite_rows(kind, false);
    const auto quick = suite_rows(kind, true);
    std::set<std::string> ids;
    for (const SuiteRow& r : all) {
      EXPECT_TRUE(ids.insert(r.id).second) << r.id;
      EXPECT_EQ(r.id.find_first_of("/ \\"), std::string::npos) << r.id;
    }
    ASSERT_FALSE(quick.empty());
    EXPECT_LT(quick.size(), all.size());
    for (const SuiteRow& r : quick) {
      EXPECT_TRUE(ids.contains(r.id)) << r.id;
    }
  }
}

TEST(Suites, EveryMapOfEverySuiteIsShippedOrGeneratedWithRoomForItsRobots) {
  for (const SuiteKind kind :
       {SuiteKind::paper, SuiteKind::maps, SuiteKind::scale, SuiteKind::peer, SuiteKind::teams}) {
    for (const SuiteRow& r : suite_rows(kind, false)) {
      const SuiteMap m = find_suite_map(r.map, shipped_maps());
      EXPECT_GE(m.grid.count(CellState::free), 4 * r.robots) << r.id;
      EXPECT_EQ(m.file.has_value(), !r.map.starts_with("empty-") || r.map == "empty-16-16" ||
                                        r.map == "empty-32-32" || r.map == "empty-48-48")
          << r.id;
    }
  }
}

TEST(Suites, TeamsSuiteRunsHalfSlowEqualAndMixedTeams) {
  const auto rows = suite_rows(SuiteKind::teams, false);
  std::set<std::string> timed_maps;
  std::set<std::string> mixed_maps;
  std::map<std::string, int> schedules;  // per team, the rows running it
  for (const SuiteRow& r : rows) {
    EXPECT_EQ(r.robots, 8) << r.id;
    ASSERT_FALSE(r.types.empty()) << r.id;
    EXPECT_EQ(r.types.front().durations.forward, 1) << r.id;
    if (r.id.ends_with("-mixed")) {
      // 4 turtlebots and 4 grid robots, robot i of type i mod 2.
      mixed_maps.insert(r.map);
      ASSERT_EQ(r.types.size(), 2U);
      EXPECT_EQ(r.types[0].motion, MotionModelKind::turtlebot);
      EXPECT_EQ(r.types[1].motion, MotionModelKind::grid);
      continue;
    }
    timed_maps.insert(r.map);
    // Each team on both schedules, the asynchronous rows' ids ending so.
    const bool async = r.id.ends_with("-async");
    EXPECT_EQ(r.schedule, async ? TeamSchedule::async : TeamSchedule::sync) << r.id;
    const std::string team = async ? r.id.substr(0, r.id.size() - 6) : r.id;
    if (team.ends_with("-half-slow")) {
      ASSERT_EQ(r.types.size(), 2U);
      EXPECT_EQ(r.types[1].durations.forward, 2);
    } else {
      EXPECT_TRUE(team.ends_with("-equal")) << r.id;
      EXPECT_EQ(r.types.size(), 1U);
    }
    ++schedules[team];
  }
  for (const auto& [team, count] : schedules) {
    EXPECT_EQ(count, 2) << team;
  }
  EXPECT_EQ(timed_maps,
            (std::set<std::string>{"room-32-32-4", "maze-32-32-4", "den312d", "random-64-64-10"}));
  std::set<std::string> maps_suite;
  for (const SuiteRow& r : suite_rows(SuiteKind::maps, false)) {
    maps_suite.insert(r.map);
  }
  EXPECT_EQ(mixed_maps, maps_suite);
  EXPECT_EQ(rows.size(), 16 + maps_suite.size());
  for (const SuiteKind kind :
       {SuiteKind::paper, SuiteKind::maps, SuiteKind::scale, SuiteKind::peer}) {
    for (const SuiteRow& r : suite_rows(kind, false)) {
      EXPECT_TRUE(r.types.empty()) << r.id;
    }
  }
}

TEST(Suites, PeerSuiteHoldsThePeersOwnStartsOnItsMaps) {
  const auto rows = suite_rows(SuiteKind::peer, false);
  ASSERT_EQ(rows.size(), 11U);  // the 11 configurations of the peer reference
  for (const SuiteRow& r : rows) {
    ASSERT_TRUE(r.peer.has_value()) << r.id;
    EXPECT_FALSE(r.paper.has_value()) << r.id;
    ASSERT_EQ(std::ssize(r.starts), r.robots) << r.id;
    const PeerRow& p = *r.peer;
    EXPECT_NEAR(p.wait_share + p.rotate_share + p.forward_share, 1.0, 0.002) << r.id;
    const SuiteMap m = find_suite_map(r.map, shipped_maps());
    std::set<std::pair<int, int>> cells;
    for (const RobotState& s : r.starts) {
      EXPECT_TRUE(m.grid.is_free(s.cell)) << r.id << " (" << s.cell.x << ", " << s.cell.y << ")";
      EXPECT_EQ(s.heading, Heading::south) << r.id;
      cells.emplace(s.cell.x, s.cell.y);
    }
    EXPECT_EQ(std::ssize(cells), r.robots) << r.id;
    // each robot covers at most one new cell a step: the peer is above the floor
    const double floor = coverage_floor(m.grid.count(CellState::free), r.robots);
    EXPECT_GE(p.total_horizon_length, floor) << r.id;
  }
  for (const SuiteKind kind : {SuiteKind::paper, SuiteKind::maps, SuiteKind::scale}) {
    for (const SuiteRow& r : suite_rows(kind, false)) {
      EXPECT_FALSE(r.peer.has_value()) << r.id;
      EXPECT_TRUE(r.starts.empty()) << r.id;
    }
  }
}

TEST(FindSuiteMap, GeneratesEmptyMapsAndNamesTheFoldersOfAMissingOne) {
  const SuiteMap empty = find_suite_map("empty-20-10", {});
  EXPECT_FALSE(empty.file.has_value());
  EXPECT_EQ(empty.grid.width(), 20);
  EXPECT_EQ(empty.grid.height(), 10);
  EXPECT_EQ(empty.grid.count(CellState::free), 200);
  const test::TempDir dir;
  const std::vector<std::filesystem::path> dirs{dir.path()};
  for (const char* name : {"no-such-map", "empty-0-4", "empty-4", "empty-4-4-4", "empty-x-y"}) {
    const std::string message =
        test::error_message<Error>([&] { (void)find_suite_map(name, dirs); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find(dir.path().string()), std::string::npos) << message;
  }
}

TEST(FindSuiteMap, AFileWinsOverAGeneratedEmptyMap) {
  const test::TempDir dir;
  dir.write("empty-2-2.map", "type octile\nheight 2\nwidth 2\nmap\n.@\n..\n");
  const std::vector<std::filesystem::path> dirs{dir.path()};
  const SuiteMap m = find_suite_map("empty-2-2", dirs);
  ASSERT_TRUE(m.file.has_value());
  EXPECT_EQ(m.grid.count(CellState::obstacle), 1);
}

TEST(FormatMovingaiMap, RoundTripsFreeAndObstacleCells) {
  const WorkspaceGrid grid = WorkspaceGrid::from_rows({"..@.", "@...", "...?"});
  const std::string text = format_movingai_map(grid);
  EXPECT_EQ(text, "type octile\nheight 3\nwidth 4\nmap\n..@.\n@...\n...T\n");
  const WorkspaceGrid back = parse_movingai_map(text, "round trip");
  EXPECT_EQ(back.count(CellState::free), grid.count(CellState::free));
  EXPECT_EQ(back.state({3, 2}), CellState::obstacle);
  EXPECT_EQ(back.state({2, 0}), CellState::obstacle);
}

}  // namespace
}  // namespace rhocop
