#include <gtest/gtest.h>

#include "rhocop/core/error.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/default_workspace.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

struct MissionCase {
  std::string name;
  std::string map;  ///< a file under data/maps, "<default>", "rooms" or "maze"
  MissionMode mode;
  MotionModelKind motion;
  int robots;
  std::uint64_t seed;
  friend void PrintTo(const MissionCase& c, std::ostream* os) { *os << c.name; }
};

WorkspaceGrid map_of(const std::string& name) {
  if (name == "<default>") {
    return default_workspace();
  }
  if (name == "rooms") {
    return make_rooms_workspace({.width = 25, .height = 19, .room_size = 5, .seed = 3});
  }
  if (name == "maze") {
    return make_maze_workspace({.width = 21, .height = 15, .corridor_width = 2, .seed = 4});
  }
  return load_workspace(test::data_file("maps/" + name)).grid;
}

class Missions : public testing::TestWithParam<MissionCase> {};

TEST_P(Missions, CoverEveryReachableCellWithAValidRecord) {
  const MissionCase& c = GetParam();
  const WorkspaceGrid truth = map_of(c.map);
  MissionParams params;
  params.mode = c.mode;
  params.motion = c.motion;
  params.seed = c.seed;
  params.threads = 2;
  const MissionRecord record =
      run_mission(truth, c.map, place_robots(truth, c.robots, c.seed), params);
  EXPECT_TRUE(record.metrics.complete) << record.stop_reason;
  EXPECT_DOUBLE_EQ(record.metrics.coverage_ratio, 1.0);
  const auto problems = validate_run_record(run_record_to_json(record), truth);
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << problems.front();
  // A loose bound on cost: no robot needs more than four primitives per
  // free cell of the map to finish.
  EXPECT_LE(record.metrics.avg_path_length,
            4.0 * static_cast<double>(truth.count(CellState::free)));
}

INSTANTIATE_TEST_SUITE_P(
    MapsModesModels, Missions,
    testing::Values(MissionCase{"default_rhocop_turtlebot", "<default>", MissionMode::rhocop,
                                MotionModelKind::turtlebot, 4, 1},
                    MissionCase{"default_rhocop_grid", "<default>", MissionMode::rhocop,
                                MotionModelKind::grid, 4, 2},
                    MissionCase{"default_ideal", "<default>", MissionMode::ideal,
                                MotionModelKind::turtlebot, 4, 3},
                    MissionCase{"default_solo", "<default>", MissionMode::solo,
                                MotionModelKind::turtlebot, 1, 4},
                    MissionCase{"default_total", "<default>", MissionMode::total,
                                MotionModelKind::grid, 3, 5},
                    MissionCase{"room_32", "movingai/room-32-32-4.map", MissionMode::rhocop,
                                MotionModelKind::turtlebot, 6, 11},
                    MissionCase{"random_32_grid", "movingai/random-32-32-10.map",
                                MissionMode::rhocop, MotionModelKind::grid, 8, 6},
                    MissionCase{"maze_32", "movingai/maze-32-32-4.map", MissionMode::rhocop,
                                MotionModelKind::turtlebot, 8, 7},
                    MissionCase{"empty_16_ideal", "movingai/empty-16-16.map", MissionMode::ideal,
                                MotionModelKind::turtlebot, 8, 8},
                    MissionCase{"empty_8_total", "movingai/empty-8-8.map", MissionMode::total,
                                MotionModelKind::turtlebot, 2, 9},
                    MissionCase{"generated_rooms", "rooms", MissionMode::rhocop,
                                MotionModelKind::turtlebot, 5, 10},
                    MissionCase{"generated_maze_grid", "maze", MissionMode::rhocop,
                                MotionModelKind::grid, 3, 12},
                    MissionCase{"den312d", "movingai/den312d.map", MissionMode::rhocop,
                                MotionModelKind::turtlebot, 16, 13}),
    [](const testing::TestParamInfo<MissionCase>& param) { return param.param.name; });

TEST(Mission, IsTheSameWhateverTheThreadCount) {
  const WorkspaceGrid truth =
      load_workspace(test::data_file("maps/movingai/room-32-32-4.map")).grid;
  MissionParams params;
  params.seed = 21;
  const auto starts = place_robots(truth, 12, 21);
  params.threads = 1;
  const MissionRecord one = run_mission(truth, "room", starts, params);
  params.threads = 2;
  const MissionRecord two = run_mission(truth, "room", starts, params);
  EXPECT_EQ(one.trajectories, two.trajectories);
  ASSERT_EQ(one.horizons.size(), two.horizons.size());
  for (std::size_t k = 0; k < one.horizons.size(); ++k) {
    EXPECT_EQ(one.horizons[k].length, two.horizons[k].length);
    EXPECT_EQ(one.horizons[k].dropped, two.horizons[k].dropped);
    EXPECT_EQ(one.horizons[k].discovered, two.horizons[k].discovered);
  }
}

// With waiting free, an optimal plan may as well wait first and move later.
// rhocop moves such steps to the end of the horizon and cuts them, so a lone
// robot never waits; the paper's preset keeps every step of L.
TEST(Mission, ALoneRobotNeverWaitsUnlessThePaperPresetIsAskedFor) {
  const WorkspaceGrid truth =
      load_workspace(test::data_file("maps/movingai/room-32-32-4.map")).grid;
  std::int64_t paper_waits = 0;
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    MissionParams params;
    params.mode = MissionMode::solo;
    params.seed = seed;
    const auto starts = place_robots(truth, 1, seed);
    const MissionRecord skip = run_mission(truth, "room", starts, params);
    ASSERT_TRUE(skip.metrics.complete) << skip.stop_reason;
    EXPECT_EQ(skip.metrics.total_horizon_length, skip.metrics.total_path_length) << seed;
    EXPECT_TRUE(validate_run_record(run_record_to_json(skip), truth).empty());
    params.planner.skip_idle_steps = false;
    const MissionRecord keep = run_mission(truth, "room", starts, params);
    paper_waits += keep.metrics.total_horizon_length - keep.metrics.total_path_length;
  }
  EXPECT_GT(paper_waits, 0);
}

TEST(Mission, StopsIncompleteAtTheHorizonLimitWithAValidRecord) {
  const WorkspaceGrid truth = default_workspace();
  MissionParams params;
  params.max_horizons = 3;
  const MissionRecord record = run_mission(truth, "<default>", place_robots(truth, 2, 1), params);
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_EQ(record.metrics.iterations, 3);
  EXPECT_NE(record.stop_reason.find("limit of 3 horizons"), std::string::npos);
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
}

TEST(Mission, KnowsOnlyWhatItSensedUnderPartialObservability) {
  const WorkspaceGrid truth = default_workspace();
  MissionParams params;
  params.max_horizons = 1;
  const MissionRecord partial = run_mission(truth, "x", place_robots(truth, 2, 1), params);
  EXPECT_LT(partial.initial_known.size(), static_cast<std::size_t>(truth.cell_count()));
  params.mode = MissionMode::ideal;
  const MissionRecord full = run_mission(truth, "x", place_robots(truth, 2, 1), params);
  EXPECT_EQ(full.initial_known.size(), static_cast<std::size_t>(truth.cell_count()));
}

TEST(Mission, RefusesBadStartsAndParameters) {
  const WorkspaceGrid truth = WorkspaceGrid::from_rows({"..@", "..."});
  MissionParams params;
  EXPECT_THROW((void)run_mission(truth, "x", {{{2, 0}, Heading::north}}, params), Error);
  EXPECT_THROW((void)run_mission(truth, "x", {{{3, 0}, Heading::north}}, params), Error);
  EXPECT_THROW(
      (void)run_mission(truth, "x", {{{0, 0}, Heading::north}, {{0, 0}, Heading::south}}, params),
      Error);
  EXPECT_THROW((void)run_mission(truth, "x", {}, params), Error);
  params.mode = MissionMode::solo;
  EXPECT_THROW(
      (void)run_mission(truth, "x", {{{0, 0}, Heading::north}, {{1, 0}, Heading::south}}, params),
      Error);
  EXPECT_THROW((void)place_robots(truth, 6, 1), Error);
}

TEST(PlaceRobots, DistinctCellsOfTheLargestRegionFromTheSeed) {
  const WorkspaceGrid truth = WorkspaceGrid::from_rows({"..@....", "..@....", "..@...."});
  const auto a = place_robots(truth, 12, 5);
  EXPECT_EQ(a, place_robots(truth, 12, 5));
  std::set<Cell> cells;
  for (const RobotState& r : a) {
    EXPECT_GE(r.cell.x, 3);  // the 12-cell region, not the 6-cell one
    EXPECT_EQ(r.heading, Heading::south);
    cells.insert(r.cell);
  }
  EXPECT_EQ(cells.size(), 12U);
}

}  // namespace
}  // namespace rhocop
