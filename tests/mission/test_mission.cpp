#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stop_token>
#include <string_view>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/default_workspace.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/map_loaders.hpp"

#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"
#include "test_helpers/maps.hpp"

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

/// The mission covered every reachable free cell, and its record passes
/// the validator against `truth`.
void expect_complete_and_valid(const MissionRecord& record, const WorkspaceGrid& truth) {
  EXPECT_TRUE(record.metrics.complete) << record.stop_reason;
  const auto problems = validate_run_record(run_record_to_json(record), truth);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// A 30-cell-wide floor of four aisles with three double rows of
// `shelves` (30 cells, '@' a shelf) between them: a warehouse in small.
WorkspaceGrid shelved_floor(const std::string& shelves) {
  const std::string aisle(30, '.');
  return WorkspaceGrid::from_rows(
      {aisle, shelves, shelves, aisle, shelves, shelves, aisle, shelves, shelves, aisle});
}

// `robots` placed on movingai map `map` with params.seed: the mission
// completes with a valid record.
void expect_completes_on(const std::string& map, int robots, const MissionParams& params) {
  const WorkspaceGrid truth = map_of("movingai/" + map + ".map");
  expect_complete_and_valid(
      run_mission(truth, map, place_robots(truth, robots, params.seed), params), truth);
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
  // Within the default budget every cluster's plan is the planner's own
  // and valid: none was an error or left the cluster waiting for want of
  // a plan.
  for (const HorizonRecord& h : record.horizons) {
    for (const ClusterAssignment& a : h.clusters) {
      EXPECT_FALSE(a.fell_back) << "horizon " << h.index << ": " << plan_status_name(a.status);
    }
  }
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
  const WorkspaceGrid& truth = test::room_map();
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

// The far-sighted policy: complete, valid, the same on 1 and 2 threads,
// no robot dropped, and within a stated multiple of the physical floor
// (free cells - robots) / robots: a quality regression fails here.
TEST(Mission, SharesGuidanceCoversWithinAMultipleOfTheFloor) {
  struct Case {
    std::string map;
    int robots;
    double floor_multiple;
  };
  for (const Case& c :
       {Case{"movingai/empty-16-16.map", 4, 2.2}, Case{"movingai/room-32-32-4.map", 8, 4.0}}) {
    SCOPED_TRACE(c.map);
    const WorkspaceGrid truth = load_workspace(test::data_file("maps/" + c.map)).grid;
    MissionParams params;
    params.seed = 5;
    params.planner.guidance = "shares";
    const auto starts = place_robots(truth, c.robots, 5);
    params.threads = 1;
    const MissionRecord one = run_mission(truth, c.map, starts, params);
    params.threads = 2;
    const MissionRecord two = run_mission(truth, c.map, starts, params);
    EXPECT_EQ(one.trajectories, two.trajectories);
    EXPECT_TRUE(one.metrics.complete) << one.stop_reason;
    const auto problems = validate_run_record(run_record_to_json(one), truth);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_TRUE(one.horizons.back().dropped.empty());
    const double floor =
        static_cast<double>(one.metrics.reachable_free_cells - c.robots) / c.robots;
    EXPECT_LE(static_cast<double>(one.metrics.total_horizon_length), c.floor_multiple * floor);
  }
}

// Every guidance policy, the default and the ones it replaced, covers a
// map with rooms completely and validly, within a stated multiple of the
// floor.
TEST(Mission, EveryGuidancePolicyCoversValidlyWithinAMultipleOfTheFloor) {
  const WorkspaceGrid& truth = test::room_map();
  const auto starts = place_robots(truth, 8, 3);
  for (const char* guidance : {"paper", "frontier", "shares"}) {
    SCOPED_TRACE(guidance);
    MissionParams params;
    params.seed = 3;
    params.threads = 2;
    // The paper's fields with the paper's horizons: rhocop's shorter ones
    // (rho 2) were measured with shares guidance.
    if (std::string_view(guidance) == "paper") {
      params.planner = preset_paper();
    }
    params.planner.guidance = guidance;
    const MissionRecord record = run_mission(truth, "room", starts, params);
    expect_complete_and_valid(record, truth);
    const double floor = static_cast<double>(record.metrics.reachable_free_cells - 8) / 8;
    EXPECT_LE(static_cast<double>(record.metrics.total_horizon_length), 4.5 * floor);
  }
}

// One robot with the paper's preset on maps with walls stalled in about
// half its missions: with nothing else to do it planned the same few
// steps for ever through the covered cells of an isolated cell's field
// (IV-C2), since those paid again every horizon while the cell itself, a
// dead end worth little, paid once; or it stood at the edge of its L_min
// box with the work one cell beyond it. The field now peaks on the cell,
// and after a few horizons that cover nothing the boxes grow to the
// horizon. These are two of the missions that stalled (at 37 and 54 %).
TEST(Mission, ALoneRobotWithThePapersPresetCoversAMaze) {
  struct Lone {
    const char* map;
    MotionModelKind motion;
    std::uint64_t seed;
  };
  for (const Lone& lone : {Lone{"movingai/maze-32-32-4.map", MotionModelKind::grid, 3},
                           Lone{"movingai/maze-32-32-4.map", MotionModelKind::turtlebot, 2}}) {
    SCOPED_TRACE(lone.seed);
    const WorkspaceGrid truth = map_of(lone.map);
    MissionParams params;
    params.planner = preset_paper();
    params.motion = lone.motion;
    params.seed = lone.seed;
    const MissionRecord record =
        run_mission(truth, lone.map, place_robots(truth, 1, lone.seed), params);
    expect_complete_and_valid(record, truth);
  }
}

// A crowd of 16 grid robots with the paper's preset (one cluster: it
// splits only above 256) came to the last cells of a room map as
// surrounded robots, each with a path field to the nearest visible cell.
// With horizons of L_min = 2 steps, any two cells of the overlapping
// fields paid as much as the two cells a robot's own path led to, and the
// cluster stepped back and forth on them until the stall stop (at 674 of
// 682 cells). After a few horizons that cover nothing the horizons now
// stretch, and a longer plan that oscillates collects fewer cells than one
// that goes on.
TEST(Mission, ACrowdWithThePapersPresetDoesNotStepToAndFroInItsFields) {
  MissionParams params;
  params.planner = preset_paper();
  params.motion = MotionModelKind::grid;
  params.seed = 98;
  params.threads = 2;
  expect_completes_on("room-32-32-4", 16, params);
}

// A dense team (150 robots on a maze's 790 cells, 120 on a room map's
// 682): the boxes of split clusters cut through the corridors, and the
// last cells lay on one side of a cut, in dead ends whose only way in
// held a robot of the other side, so nobody moved again and the mission
// stalled. While nothing moves the boxes are now cut the other way every
// other horizon (which freed the maze), and the cuts move on every second
// (which freed the room: its last three cells, a dead end one row above
// the robot at its door, lay across a cut both ways).
TEST(Mission, ADenseTeamIsNotHeldStillByTheCutsBetweenItsBoxes) {
  struct Team {
    const char* map;
    int robots;
    std::uint64_t seed;
  };
  for (const Team& team :
       {Team{"movingai/maze-32-32-4.map", 150, 2}, Team{"movingai/room-32-32-4.map", 120, 4}}) {
    SCOPED_TRACE(team.map);
    const WorkspaceGrid truth = map_of(team.map);
    MissionParams params;
    params.seed = team.seed;
    params.threads = 2;
    const MissionRecord record =
        run_mission(truth, team.map, place_robots(truth, team.robots, team.seed), params);
    expect_complete_and_valid(record, truth);
  }
}

// With the field turned off (IV-C2's ablation, `--no-potential-field`)
// no policy guides the horizons, whichever is named: the missions ran
// into the terminal values of a policy that had decided nothing and
// crashed. Now each is the same unguided mission, with a valid record.
// Unguided one-step horizons see no further than the next cell, so the
// mission stalls once the work is out of reach (the ablation's point) and
// says so.
TEST(Mission, WithTheFieldTurnedOffNoPolicyGuides) {
  const WorkspaceGrid& truth = test::room_map();
  const auto starts = place_robots(truth, 4, 3);
  std::vector<Trajectory> first;
  for (const char* guidance : {"paper", "frontier", "shares"}) {
    SCOPED_TRACE(guidance);
    MissionParams params;
    params.seed = 3;
    params.threads = 2;
    params.stall_horizons = 20;
    params.planner.guidance = guidance;
    params.planner.potential_field = false;
    const MissionRecord record = run_mission(truth, "room", starts, params);
    const auto problems = validate_run_record(run_record_to_json(record), truth);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_GT(record.metrics.covered_cells, 4 * 10);
    if (!record.metrics.complete) {
      EXPECT_NE(record.stop_reason.find("no new cell covered"), std::string::npos)
          << record.stop_reason;
    }
    if (first.empty()) {
      first = record.trajectories;
    }
    EXPECT_EQ(record.trajectories, first);
  }
}

// The end game of a dense team: robots whose shares run dry once crowded
// into the last few cells, in clusters too large to solve, and stalled
// (32 robots, ideal mode, seed 1, issue 11). Idle robots now share the
// work out among themselves instead.
//
// And with partial observability (seed 2): the last cell lay in one
// cluster's box while every robot holding it in a share stood in the
// other, so nobody moved; and branch and bound, its first dive cut by the
// bound, ran without its budget for minutes a solve. The robots of a box
// with nothing to head for now take on such stranded work, and the budget
// applies from the first dive's length.
TEST(Mission, ADenseTeamFinishesWithoutCrowdingOrStrandingTheLastCells) {
  const WorkspaceGrid truth = make_empty_workspace(32, 32);
  for (const auto& [mode, seed] : {std::pair{MissionMode::ideal, 1U}, {MissionMode::rhocop, 2U}}) {
    SCOPED_TRACE(mission_mode_name(mode));
    MissionParams params;
    params.mode = mode;
    params.seed = seed;
    params.threads = 2;
    params.max_horizons = 100;
    const MissionRecord record = run_mission(truth, "empty", place_robots(truth, 32, seed), params);
    EXPECT_TRUE(record.metrics.complete) << record.stop_reason;
    const double floor = (1024.0 - 32.0) / 32.0;
    EXPECT_LE(static_cast<double>(record.metrics.total_horizon_length), 3.5 * floor);
  }
}

// With waiting free, an optimal plan may as well wait first and move later.
// rhocop moves such steps to the end of the horizon and cuts them, so a lone
// robot never waits; the paper's preset keeps every step of L.
TEST(Mission, ALoneRobotNeverWaitsUnlessIdleStepsAreKept) {
  const WorkspaceGrid& truth = test::room_map();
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

struct FailureCase {
  std::string name;
  std::string map;
  int robots;
  std::vector<RobotFailure> failures;
  std::vector<std::uint64_t> seeds{1, 2};
  MissionMode mode = MissionMode::rhocop;
  friend void PrintTo(const FailureCase& c, std::ostream* os) { *os << c.name; }
};

// Robots break down at the start, early, late and in bunches; the others
// cover every cell still reachable, and the record (with `failed`) is valid.
class MissionFailures : public testing::TestWithParam<FailureCase> {};

TEST_P(MissionFailures, TheWorkingRobotsFinishWhatIsStillReachable) {
  const FailureCase& c = GetParam();
  for (const std::uint64_t seed : c.seeds) {
    SCOPED_TRACE(c.map + " seed " + std::to_string(seed));
    const WorkspaceGrid truth = map_of(c.map);
    MissionParams params;
    params.seed = seed;
    params.threads = 2;
    params.mode = c.mode;
    params.failures = c.failures;
    const MissionRecord record =
        run_mission(truth, c.map, place_robots(truth, c.robots, seed), params);
    // A team that broke down entirely has not completed its mission.
    const bool everyone_fails = std::ssize(c.failures) == c.robots;
    EXPECT_EQ(record.metrics.complete, !everyone_fails) << record.stop_reason;
    const auto problems = validate_run_record(run_record_to_json(record), truth);
    EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << problems.front();
    // A failed robot never moves again, and `failed` only grows.
    std::vector<int> before;
    for (const HorizonRecord& h : record.horizons) {
      EXPECT_TRUE(std::includes(h.failed.begin(), h.failed.end(), before.begin(), before.end()));
      before = h.failed;
      for (const RobotFailure& f : c.failures) {
        const bool listed = std::binary_search(h.failed.begin(), h.failed.end(), f.robot) ||
                            std::binary_search(h.dropped.begin(), h.dropped.end(), f.robot);
        EXPECT_EQ(listed || h.index < f.horizon, true) << "robot " << f.robot;
      }
    }
    for (const RobotFailure& f : c.failures) {
      if (f.horizon < record.metrics.iterations) {
        const Trajectory& tr = record.trajectories[static_cast<std::size_t>(f.robot)];
        std::size_t from = 0;
        for (int k = 0; k < f.horizon; ++k) {
          from += static_cast<std::size_t>(record.horizons[static_cast<std::size_t>(k)].length);
        }
        for (std::size_t t = from; t < tr.size(); ++t) {
          EXPECT_EQ(tr[t], tr[from]) << "robot " << f.robot << " moved at step " << t;
        }
      }
    }
    EXPECT_LE(record.metrics.reachable_free_cells, truth.count(CellState::free));
  }
}

INSTANTIATE_TEST_SUITE_P(
    AtTheStartEarlyLateAndInBunches, MissionFailures,
    testing::Values(
        FailureCase{"room", "movingai/room-32-32-4.map", 8, {{0, 0}, {3, 5}, {6, 20}}},
        FailureCase{"maze", "movingai/maze-32-32-4.map", 6, {{1, 2}, {2, 2}, {4, 2}}},
        FailureCase{"random", "movingai/random-32-32-10.map", 10, {{9, 1}, {0, 40}}},
        // The largest map, once: most of this suite's time under TSan.
        FailureCase{
            "den312d", "movingai/den312d.map", 12, {{5, 0}, {6, 10}, {7, 30}, {8, 60}}, {1}},
        FailureCase{"empty", "movingai/empty-16-16.map", 3, {{0, 3}, {1, 4}}},
        FailureCase{"everyone", "movingai/empty-16-16.map", 2, {{0, 2}, {1, 2}}},
        // TOTAL's one cluster over the map once held no robot at all when
        // the whole team had broken down, and its record was refused.
        FailureCase{"everyone_total",
                    "movingai/empty-8-8.map",
                    2,
                    {{0, 2}, {1, 3}},
                    {1, 2},
                    MissionMode::total},
        FailureCase{"everyone_ideal",
                    "movingai/empty-8-8.map",
                    2,
                    {{0, 2}, {1, 3}},
                    {1, 2},
                    MissionMode::ideal}),
    [](const testing::TestParamInfo<FailureCase>& param) { return param.param.name; });

TEST(Mission, RefusesFailuresOfRobotsThatDoNotExist) {
  const WorkspaceGrid truth = default_workspace();
  const auto starts = place_robots(truth, 3, 1);
  const std::vector<std::pair<std::vector<RobotFailure>, std::string>> refused{
      {{{3, 1}}, "failure of robot 3: no such robot in a team of 3"},
      {{{-1, 1}}, "failure of robot -1: no such robot in a team of 3"},
      {{{0, -2}}, "failure of robot 0 at horizon -2"},
      {{{1, 2}, {1, 5}}, "robot 1 is given more than one failure"}};
  for (const auto& [bad, says] : refused) {
    MissionParams params;
    params.failures = bad;
    EXPECT_THAT(
        test::error_message<Error>([&] { (void)run_mission(truth, "default", starts, params); }),
        testing::HasSubstr(says));
  }
}

// A solve limit too small to prove anything: clusters fall back to the best
// plan in hand, the record counts it, and the mission still completes. For
// Z3 a budget of 1 rlimit unit stops every solve before it has a model,
// and the greedy plan then in hand keeps the robots going.
TEST(Mission, SolveLimitsForceFallbacksAndTheMissionStillCompletes) {
  const std::vector<std::tuple<const char*, const char*, std::uint64_t>> runs = {
      {"movingai/room-32-32-4.map", "bnb", 3},  // three nodes of branch and bound per cluster
      {"movingai/empty-32-32.map", "bnb", 3},
      {"movingai/empty-16-16.map", "z3", 1}};  // a small map: Z3 encodes every solve
  for (const auto& [map, planner, budget] : runs) {
    SCOPED_TRACE(testing::Message() << map << " " << planner);
    const WorkspaceGrid truth = map_of(map);
    MissionParams params;
    params.seed = 4;
    params.planner.planner = planner;
    params.planner.solve_budget = budget;
    params.failures = {{1, 7}};
    const MissionRecord record = run_mission(truth, map, place_robots(truth, 8, 4), params);
    EXPECT_TRUE(record.metrics.complete) << record.stop_reason;
    int fallbacks = 0;
    for (const HorizonRecord& h : record.horizons) {
      fallbacks += h.fallbacks;
    }
    EXPECT_GT(fallbacks, 0);
    const auto problems = validate_run_record(run_record_to_json(record), truth);
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(Mission, AStopRequestEndsItWithAValidIncompleteRecord) {
  const WorkspaceGrid truth = map_of("movingai/empty-32-32.map");
  std::stop_source source;
  MissionParams params;
  params.stop = source.get_token();
  params.on_horizon = [&](const MissionProgress& p) {
    if (p.horizon == 5) {
      source.request_stop();
    }
  };
  const MissionRecord record = run_mission(truth, "empty", place_robots(truth, 4, 2), params);
  EXPECT_TRUE(record.interrupted);
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_EQ(record.horizons.size(), 5U);
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
}

TEST(Mission, StopsIncompleteAtTheHorizonLimitWithAValidRecord) {
  const WorkspaceGrid truth = default_workspace();
  MissionParams params;
  params.max_horizons = 3;
  const MissionRecord record = run_mission(truth, "<default>", place_robots(truth, 2, 1), params);
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_EQ(record.metrics.iterations, 3);
  EXPECT_THAT(record.stop_reason, testing::HasSubstr("limit of 3 horizons"));
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
}

// A robot that covers one half of a corridor first drives back over it
// for many horizons that cover nothing: nearing the work is progress, and
// the stall rule must not end the mission there.
TEST(Mission, ALongDriveBackToTheWorkIsNotAStall) {
  const WorkspaceGrid truth = WorkspaceGrid::from_rows({std::string(200, '.')});
  MissionParams params;
  params.stall_horizons = 10;
  const MissionRecord record = run_mission(truth, "corridor", {{{100, 0}, Heading::east}}, params);
  EXPECT_TRUE(record.metrics.complete) << record.stop_reason;
  EXPECT_GE(record.metrics.behaviour.horizons_without_gain, params.stall_horizons)
      << "the drive back no longer tests the rule";
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
}

/// The stall rule's earlier forms: progress was a new cell covered or the
/// team nearer the work since then (`covering_or_nearing`), and then also
/// a cell of the map learnt (`learning_too`, which did not count the team's
/// distance afresh after it, nor robots in new poses).
enum class EarlierStallRule : std::uint8_t { covering_or_nearing, learning_too };

/// The longest run of horizons of `record` that `rule` would have counted
/// without progress; the team's distance to the work is the robots' summed
/// steps, through free cells of `truth`, to the nearest uncovered free cell.
int longest_stall_under(const MissionRecord& record, const WorkspaceGrid& truth,
                        EarlierStallRule rule) {
  const auto width = static_cast<std::size_t>(truth.width());
  std::vector<std::uint8_t> covered(width * static_cast<std::size_t>(truth.height()), 0);
  const auto index = [&](Cell c) {
    return (static_cast<std::size_t>(c.y) * width) + static_cast<std::size_t>(c.x);
  };
  for (const Trajectory& t : record.trajectories) {
    covered[index(t.front().cell)] = 1;
  }
  const auto distance_to_work = [&](std::size_t step) {
    std::vector<int> d(covered.size(), -1);
    std::vector<Cell> queue;
    for (int y = 0; y < truth.height(); ++y) {
      for (int x = 0; x < truth.width(); ++x) {
        if (truth.is_free({x, y}) && covered[index({x, y})] == 0) {
          d[index({x, y})] = 0;
          queue.push_back({x, y});
        }
      }
    }
    for (std::size_t next = 0; next < queue.size(); ++next) {
      for (const Heading h : kHeadings) {
        const Cell n = rhocop::step(queue[next], h);
        if (truth.is_free(n) && d[index(n)] < 0) {
          d[index(n)] = d[index(queue[next])] + 1;
          queue.push_back(n);
        }
      }
    }
    int total = 0;
    for (const Trajectory& t : record.trajectories) {
      total += std::max(0, d[index(t[step].cell)]);
    }
    return total;
  };
  std::size_t step = 0;
  std::int64_t covered_before = static_cast<std::int64_t>(record.trajectories.size());
  int nearest = std::numeric_limits<int>::max();
  int run = 0;
  int longest = 0;
  for (const HorizonRecord& h : record.horizons) {
    for (std::size_t k = 1; k <= static_cast<std::size_t>(h.length); ++k) {
      for (const Trajectory& t : record.trajectories) {
        covered[index(t[step + k].cell)] = 1;
      }
    }
    step += static_cast<std::size_t>(h.length);
    if (h.covered_cells > covered_before) {
      run = 0;
      nearest = std::numeric_limits<int>::max();
    } else if (rule == EarlierStallRule::learning_too && !h.discovered.empty()) {
      run = 0;
    } else if (const int d = distance_to_work(step); d < nearest) {
      run = 0;
      nearest = d;
    } else {
      longest = std::max(longest, ++run);
    }
    covered_before = h.covered_cells;
  }
  return longest;
}

// A lone robot with `sensor` placed on `truth` from `seed`, stopped after
// 10 horizons without progress: the mission completes with a valid record,
// and the `earlier` rule would have stopped it.
void expect_completes_where_the_earlier_rule_stalled(const WorkspaceGrid& truth,
                                                     RangeFinderParams sensor, std::uint64_t seed,
                                                     EarlierStallRule earlier) {
  MissionParams params;
  params.sensor = sensor;
  params.stall_horizons = 10;
  params.seed = seed;
  const MissionRecord record = run_mission(truth, "map", place_robots(truth, 1, seed), params);
  expect_complete_and_valid(record, truth);
  EXPECT_GE(longest_stall_under(record, truth, earlier), params.stall_horizons)
      << "the mission no longer tests the rule";
}

// A narrow sensor sees the shelves of a warehouse edge-on, so the unknown
// cells beside the aisles are work until a robot turns to look at each.
// Those horizons cover nothing and may lead away from the last free
// cells, and the stall rule stopped such missions (a 321 x 123 warehouse
// with a 45-degree sensor at 22597 of 22599 cells). Learning a cell is
// progress too.
TEST(Mission, LookingAtUnknownCellsIsNotAStall) {
  expect_completes_where_the_earlier_rule_stalled(shelved_floor("..@@@@@@@@..@@@@@@@@..@@@@@@.."),
                                                  {.range = 8, .fov_deg = 45.0}, 3,
                                                  EarlierStallRule::covering_or_nearing);
}

// After looking at unknown cells a robot drives on to the work it is
// heading for, which may lie farther than the nearest uncovered cell it
// does not know of yet (behind a wall, or across shelves in an aisle that
// a narrow forward sensor never looks into). The team's distance to the
// work did not fall below what it had been before those cells were learnt,
// and the stall rule stopped such missions: a lone robot on a 321 x 123
// warehouse, with a range-2, 45-degree sensor, at 11976 of 22599 cells,
// driving along an aisle; five robots on it at 22557. Learning counts the
// distance afresh, and a robot in a pose it has not held since the last
// progress is progress too.
TEST(Mission, TheJourneyOnAfterLearningCellsIsNotAStall) {
  expect_completes_where_the_earlier_rule_stalled(map_of("movingai/maze-32-32-4.map"),
                                                  {.range = 3, .fov_deg = 60.0}, 180,
                                                  EarlierStallRule::learning_too);
}

// Frontier guidance with L_min 3 and a 45-degree sensor: four turtlebots
// in one aisle of a warehouse's shelves, one cell wide, one of them active
// (IV-A4) and the others dormant, static obstacles between it and the
// work at the aisle's far end. It stepped to and fro for good (at 5155 of
// 5699 cells on this seed; seeds 1 and 3 stopped too). After a few
// horizons that cover nothing and bring the team no nearer the work,
// every robot of a cluster is planned.
TEST(Mission, NoDormantRobotHoldsAnotherInAnAisleForGood) {
  MissionParams params;
  params.planner.guidance = "frontier";
  params.planner.lmin = 3;
  params.planner.drop_robots = false;
  params.sensor = RangeFinderParams{.range = 4, .fov_deg = 45.0};
  params.seed = 2;
  params.threads = 2;
  expect_completes_on("warehouse-10-20-10-2-1", 4, params);
}

// The paper's fields with a sensor that sees one cell ahead: one robot,
// the last of 13 not dropped, circled a 3 x 3 block of covered cells round
// a cell it never faced, on the block's path field, at 1000 of 1024 cells.
// Where the guidance sets no terminal values, a livelocked horizon values
// each robot's last state by its turn-aware steps to the work.
TEST(Mission, ARobotDoesNotCircleACellItNeverFaces) {
  MissionParams params;
  params.planner.guidance = "paper";
  params.planner.lmin = 3;
  params.sensor = RangeFinderParams{.range = 1, .fov_deg = 90.0};
  params.seed = 773;
  params.threads = 2;
  expect_completes_on("empty-32-32", 13, params);
}

// A lone robot placed on `truth` from `seed` under the paper's fields
// (IV-C2) without dropping, at `lmin`, with `sensor`: the mission
// completes with a valid record.
void expect_lone_robot_completes_on_the_fields(const WorkspaceGrid& truth, int lmin,
                                               RangeFinderParams sensor, std::uint64_t seed) {
  MissionParams params;
  params.planner.guidance = "paper";
  params.planner.lmin = lmin;
  params.planner.drop_robots = false;
  params.sensor = sensor;
  params.seed = seed;
  expect_complete_and_valid(run_mission(truth, "map", place_robots(truth, 1, seed), params), truth);
}

// Shelves with one-cell gaps and a sensor that sees one cell ahead: a
// robot in an aisle never sees the shelves beside it, so every aisle cell
// lies next to unexplored ones, and the gap it paced past (an isolated
// cell's field, L_min 4) lay one step beyond each horizon. A livelock's
// terminal values lead to the visible cells first: the cells next to
// unexplored ones would rank every state of the aisle alike.
TEST(Mission, ALivelockedRobotHeadsForVisibleCellsBeforeTheFrontier) {
  const WorkspaceGrid truth = shelved_floor("@@@@@@.@@@@@@.@@@@@@.@@@@@@.@@");
  for (const std::uint64_t seed : {1U, 2U}) {
    expect_lone_robot_completes_on_the_fields(truth, 4, {.range = 1, .fov_deg = 90.0}, seed);
  }
}

// The paper's fields with a 45-degree sensor and one-step horizons: a lone
// robot paced through a door between two covered rooms for good, at 2290
// of 3232 cells, its livelock's terminal values toward the visible cells
// (far off) against the fields' path toward unexplored ones. A livelocked
// horizon now plans by the terminal values alone, as the preset's second
// stage does.
TEST(Mission, ALivelockIsPlannedWithoutTheFieldsThatHeldIt) {
  expect_lone_robot_completes_on_the_fields(map_of("movingai/room-64-64-8.map"), 1,
                                            {.range = 4, .fov_deg = 45.0}, 471);
}

// The paper's preset with a sensor that sees one cell ahead and L_min 4:
// two robots facing each other in a covered room, the work beyond its
// door, neither nearer it for 200 horizons (at 2332 of 2445 cells). The
// preset's repair had stretched their horizon to 14 steps, where every
// solve ran out of budget and its plan in hand stepped both to and fro.
// Once the stretch has been at its cap for a few horizons, the horizon
// returns to its length and the last states are valued by their steps to
// the work.
TEST(Mission, AStretchedLivelockOnThePapersPresetValuesTheLastStates) {
  MissionParams params;
  params.planner = preset_paper();
  params.planner.guidance = "frontier";
  params.planner.lmin = 4;
  params.sensor = RangeFinderParams{.range = 1, .fov_deg = 45.0};
  params.seed = 871;
  params.threads = 2;
  expect_completes_on("den312d", 4, params);
}

// The paper's preset on the willow map at 0.4 m cells, one robot left of
// three: the last unexplored cells lay beside cells already covered, and
// the one free cell it could see had no known-free way in. With no visible
// cell in reach, its livelock's terminal values lead to the unexplored
// cells themselves, so it ends a horizon facing one, where its sensor sees
// it; led to the covered cells beside them it stood on one, facing away,
// for the last 200 horizons (at 4306 of 4307 cells).
TEST(Mission, ALivelockedRobotWithNoVisibleCellInReachFacesTheUnexplored) {
  const WorkspaceGrid truth =
      load_workspace(test::data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml"), 0.4).grid;
  MissionParams params;
  params.planner = preset_paper();
  params.sensor = RangeFinderParams{.range = 5, .fov_deg = 60.0};
  params.seed = 460;
  params.threads = 2;
  expect_complete_and_valid(run_mission(truth, "willow", place_robots(truth, 3, 460), params),
                            truth);
}

// A narrow camera in a warehouse: with obstacles sighted by their centres
// the shelves beside the aisles stay unknown until a robot turns to face
// each one; sighted by their faces (Section II-B's partial detection) they
// are seen looking down the aisle, and the turns to look at them go.
TEST(Mission, ANarrowSensorSightingFacesNeedNotTurnToSeeTheShelves) {
  const WorkspaceGrid truth = shelved_floor("..@@@@@@@@..@@@@@@@@..@@@@@@..");
  const std::vector<RobotState> starts = place_robots(truth, 2, 5);
  const auto mission = [&](ObstacleSighting sighting) {
    MissionParams params;
    params.sensor = RangeFinderParams{.range = 8, .fov_deg = 45.0, .obstacles = sighting};
    params.seed = 5;
    const MissionRecord record = run_mission(truth, "warehouse", starts, params);
    EXPECT_TRUE(record.metrics.complete) << record.stop_reason;
    EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
    return record.metrics;
  };
  const MissionMetrics by_centre = mission(ObstacleSighting::centre);
  const MissionMetrics by_face = mission(ObstacleSighting::face);
  const auto rotate_share = [](const MissionMetrics& m) {
    return m.behaviour.share(m.behaviour.rotate_steps);
  };
  EXPECT_GT(rotate_share(by_centre), 0.25) << "the mission no longer shows the centre rule's cost";
  EXPECT_LT(rotate_share(by_face), 0.2);
  EXPECT_LT(by_face.total_horizon_length, by_centre.total_horizon_length);
}

// A library user's mission on a coarsened ROS map records how the map was
// made, so that the record alone rebuilds it.
TEST(Mission, OnALoadedWorkspaceRecordsHowItsMapWasCoarsened) {
  const CoarseningPolicy policy{.occupied_fraction = 0.2, .unknown_as = CellState::free};
  const LoadedWorkspace willow =
      load_workspace(test::data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml"), 1.0, policy);
  MissionParams params;
  params.max_horizons = 2;
  const MissionRecord record = run_mission(willow, place_robots(willow.grid, 3, 1), params);
  EXPECT_EQ(record.map_source, willow.source);
  EXPECT_EQ(record.map_cell_size_m, 1.0);
  const auto map = nlohmann::json::parse(run_record_to_json(record)).at("map");
  EXPECT_EQ(map.at("cell_size_m"), 1.0);
  EXPECT_EQ(map.at("occupied_fraction"), 0.2);
  EXPECT_EQ(map.at("unknown_pixels"), "free");
  const WorkspaceGrid rebuilt = load_workspace(map.at("source").get<std::string>(),
                                               map.at("cell_size_m").get<double>(), policy)
                                    .grid;
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), rebuilt).empty());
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
  EXPECT_THAT(test::error_message<Error>([&] {
                (void)run_mission(truth, "x", {{{2, 0}, Heading::north}}, params);
              }),
              testing::HasSubstr("robot 0 starts at (2, 0), an obstacle cell"));
  EXPECT_THAT(test::error_message<Error>([&] {
                (void)run_mission(truth, "x", {{{3, 0}, Heading::north}}, params);
              }),
              testing::HasSubstr("robot 0 starts at (3, 0), outside the 3 x 2 map"));
  EXPECT_THROW(
      (void)run_mission(truth, "x", {{{0, 0}, Heading::north}, {{0, 0}, Heading::south}}, params),
      Error);
  EXPECT_THAT(test::error_message<Error>([&] { (void)run_mission(truth, "x", {}, params); }),
              testing::HasSubstr("a mission needs at least one robot"));
  params.mode = MissionMode::solo;
  EXPECT_THROW(
      (void)run_mission(truth, "x", {{{0, 0}, Heading::north}, {{1, 0}, Heading::south}}, params),
      Error);
  EXPECT_THAT(test::error_message<Error>([&] { (void)place_robots(truth, 6, 1); }),
              testing::HasSubstr("6 robots do not fit on the 5 cells"));
  const WorkspaceGrid walled = WorkspaceGrid::from_rows({"@@", "@@"});
  EXPECT_THAT(test::error_message<Error>([&] { (void)place_robots(walled, 1, 1); }),
              testing::HasSubstr("1 robot does not fit on the 0 cells"));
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

// A range-0 sensor sees only the robot's own cell: under partial
// observability no free cell is ever learnt of, and the run format has no
// record with such a sensor, so every mode refuses it.
TEST(Mission, ARangeZeroSensorIsRefused) {
  const WorkspaceGrid truth = make_empty_workspace(8, 6);
  const auto starts = place_robots(truth, 2, 1);
  for (const MissionMode mode : {MissionMode::rhocop, MissionMode::ideal}) {
    SCOPED_TRACE(mission_mode_name(mode));
    MissionParams params;
    params.mode = mode;
    params.sensor = RangeFinderParams{.range = 0, .fov_deg = 360.0};
    EXPECT_THAT(
        test::error_message<Error>([&] { (void)run_mission(truth, "empty", starts, params); }),
        testing::HasSubstr("sensor range 0: must be at least 1"));
  }
}

// A grid robot has no heading (the mission sets its start to north), so
// a field of view below 360 degrees would look north for the whole
// mission: such missions stalled with the cells south of every robot
// unseen. Both a homogeneous mission and a team's type refuse it.
TEST(Mission, AGridRobotWithANarrowSensorIsRefused) {
  const WorkspaceGrid truth = make_empty_workspace(8, 6);
  MissionParams params;
  params.motion = MotionModelKind::grid;
  params.sensor = RangeFinderParams{.range = 4, .fov_deg = 120.0};
  EXPECT_THAT(test::error_message<Error>(
                  [&] { (void)run_mission(truth, "empty", place_robots(truth, 2, 1), params); }),
              testing::HasSubstr("a field of view of 120 degrees on a grid robot"));
  params.sensor = RangeFinderParams{.range = 4, .fov_deg = 360.0};
  EXPECT_TRUE(run_mission(truth, "empty", place_robots(truth, 2, 1), params).metrics.complete);
}

// Eq. 5's thresholds: a mission refuses eta_min >= eta_max or values
// outside [0, 1], naming both; other valid thresholds run (the exact range
// finder reports 0 or 1, which every valid pair classifies alike).
TEST(Mission, RefusesImpossibleEtaThresholdsAndRunsWithValidOnes) {
  const WorkspaceGrid truth = make_empty_workspace(8, 6);
  const auto starts = place_robots(truth, 2, 1);
  for (const ObservationThresholds bad :
       {ObservationThresholds{0.8, 0.2}, ObservationThresholds{0.5, 0.5},
        ObservationThresholds{-0.1, 0.8}, ObservationThresholds{0.2, 1.5}}) {
    MissionParams params;
    params.eta = bad;
    EXPECT_THAT(
        test::error_message<Error>([&] { (void)run_mission(truth, "empty", starts, params); }),
        testing::HasSubstr(fmt::format("eta_min {} and eta_max {}", bad.eta_min, bad.eta_max)));
  }
  MissionParams params;
  const MissionRecord usual = run_mission(truth, "empty", starts, params);
  params.eta = {0.05, 0.95};
  const MissionRecord wide = run_mission(truth, "empty", starts, params);
  EXPECT_TRUE(wide.metrics.complete);
  EXPECT_EQ(wide.trajectories, usual.trajectories);
}

}  // namespace
}  // namespace rhocop
