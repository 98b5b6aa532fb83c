// Missions of teams on the asynchronous schedule (docs/teams.md): robots
// ask for plans as theirs run out and are planned around the others'
// committed plans. The record, its clock, determinism, and what rhocop
// validate makes of a record that was tampered with.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/map_loaders.hpp"

#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"
#include "test_helpers/maps.hpp"

namespace rhocop {
namespace {

using testing::HasSubstr;

const WorkspaceGrid& room() {
  return test::room_map();
}

RobotType turtlebot(const std::string& name, int forward) {
  RobotType type;
  type.name = name;
  type.durations.forward = forward;
  return type;
}

/// Six turtlebots on the room map, every other one taking two ticks a
/// forward move (or all of them one).
RobotTeam team_of(bool half_slow) {
  RobotTeam team;
  team.types = {turtlebot("fast", 1), turtlebot("slow", half_slow ? 2 : 1)};
  const auto starts = place_robots(room(), 6, 11);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    team.robots.push_back({starts[i], static_cast<int>(i % 2)});
  }
  return team;
}

MissionRecord run_on(const RobotTeam& team, TeamSchedule schedule, int latency = 0,
                     int threads = 1) {
  MissionParams params;
  params.team.emplace(team);
  params.schedule = schedule;
  params.plan_latency_ticks = latency;
  params.seed = 3;
  params.threads = threads;
  return run_mission(room(), "room-32-32-4.map", team.starts(), params);
}

TEST(AsyncMission, CompletesAndItsRecordValidates) {
  const RobotTeam team = team_of(true);
  const MissionRecord r = run_on(team, TeamSchedule::async);
  ASSERT_TRUE(r.metrics.complete) << r.stop_reason;
  EXPECT_THAT(check_timed_trajectories(team, r.clock.trajectories), testing::IsEmpty());
  const std::string json = run_record_to_json(r);
  EXPECT_THAT(validate_run_record(json, room()), testing::IsEmpty());
  const auto doc = nlohmann::json::parse(json);
  EXPECT_EQ(doc["team"]["schedule"], "async");
  // A step is a tick, and plans end robot by robot: most horizons plan
  // some robots while the others carry on.
  EXPECT_EQ(r.metrics.makespan_ticks, r.metrics.total_horizon_length);
  int partial = 0;
  for (const HorizonRecord& h : r.horizons) {
    partial += h.continuing.empty() ? 0 : 1;
  }
  EXPECT_GT(partial, static_cast<int>(r.horizons.size()) / 2);
}

TEST(AsyncMission, OutrunsTheSynchronousScheduleWithSlowRobots) {
  const RobotTeam team = team_of(true);
  for (const int latency : {0, 2}) {
    SCOPED_TRACE(testing::Message() << "latency " << latency);
    const MissionRecord sync = run_on(team, TeamSchedule::sync, latency);
    const MissionRecord async = run_on(team, TeamSchedule::async, latency);
    ASSERT_TRUE(sync.metrics.complete && async.metrics.complete);
    // Fast robots no longer wait for slow ones, nor for the planner.
    EXPECT_LT(static_cast<double>(async.metrics.makespan_ticks),
              0.9 * static_cast<double>(sync.metrics.makespan_ticks));
    EXPECT_LT(async.metrics.robot_idle_share, sync.metrics.robot_idle_share);
    EXPECT_THAT(validate_run_record(run_record_to_json(async), room()), testing::IsEmpty());
  }
}

// The planner takes d ticks to answer and is asked d ticks before plans
// end, so plans last at least d steps: robots keep moving while it
// works, rather than moving a step and waiting d - 1 for the next plan.
TEST(AsyncMission, KeepsRobotsMovingWhileThePlannerWorks) {
  const RobotTeam team = team_of(true);
  const MissionRecord prompt = run_on(team, TeamSchedule::async, 0);
  const MissionRecord slow = run_on(team, TeamSchedule::async, 4);
  ASSERT_TRUE(prompt.metrics.complete && slow.metrics.complete);
  // Moving a step in every five ticks would idle the robots 0.7 of the
  // time and take about three times as long.
  EXPECT_LT(slow.metrics.robot_idle_share, 0.4);
  EXPECT_LT(static_cast<double>(slow.metrics.makespan_ticks),
            1.6 * static_cast<double>(prompt.metrics.makespan_ticks));
  EXPECT_THAT(validate_run_record(run_record_to_json(slow), room()), testing::IsEmpty());
}

TEST(AsyncMission, TheSameInputsGiveTheSameMissionOnAnyThreads) {
  const RobotTeam team = team_of(true);
  const MissionRecord one = run_on(team, TeamSchedule::async, 1, 1);
  const MissionRecord two = run_on(team, TeamSchedule::async, 1, 2);
  EXPECT_EQ(one.trajectories, two.trajectories);
  ASSERT_EQ(one.horizons.size(), two.horizons.size());
  for (std::size_t k = 0; k < one.horizons.size(); ++k) {
    EXPECT_EQ(one.horizons[k].continuing, two.horizons[k].continuing);
    EXPECT_EQ(one.horizons[k].plan_start_tick, two.horizons[k].plan_start_tick);
  }
}

TEST(AsyncMission, TheFirstPlanComesAfterTheLatency) {
  const MissionRecord r = run_on(team_of(false), TeamSchedule::async, 3);
  ASSERT_TRUE(r.metrics.complete);
  for (const Trajectory& tr : r.trajectories) {
    for (std::size_t t = 1; t <= 3; ++t) {
      EXPECT_EQ(tr[t], tr[0]);
    }
  }
  EXPECT_EQ(r.horizons.front().plan_start_tick, 3);
  EXPECT_NEAR(r.metrics.planner_busy_share,
              3.0 * static_cast<double>(r.metrics.iterations) /
                  static_cast<double>(r.metrics.makespan_ticks),
              1e-12);
}

TEST(AsyncMission, ValidateFindsATamperedRecord) {
  MissionParams params;
  params.team = team_of(true);
  params.schedule = TeamSchedule::async;
  params.plan_latency_ticks = 1;
  params.max_horizons = 60;
  const auto doc = nlohmann::json::parse(
      run_record_to_json(run_mission(room(), "room-32-32-4.map", params.team->starts(), params)));
  const auto problems_of = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json d = doc;
    edit(d);
    return validate_run_record(d.dump(), room());
  };
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["horizons"][3]["plan_start_tick"] = 0; }),
              testing::Contains(HasSubstr("horizon 3: plan_start_tick is 0")));
  std::size_t partial = 0;
  while (partial < doc["horizons"].size() && doc["horizons"][partial]["continuing"].empty()) {
    ++partial;
  }
  ASSERT_LT(partial, doc["horizons"].size()) << "no horizon planned only some of the robots";
  EXPECT_THAT(problems_of([&](nlohmann::json& d) {
                d["horizons"][partial]["continuing"] = nlohmann::json::array();
              }),
              testing::Contains(HasSubstr(
                  fmt::format("horizon {}: clusters, dropped, failed and continuing do not hold "
                              "every robot",
                              partial))));
  EXPECT_THAT(
      problems_of([](nlohmann::json& d) { d["team"]["types"][1]["durations"]["forward"] = 3; }),
      testing::Contains(HasSubstr("takes 3 ticks, but it was not in its pre-state")));
  EXPECT_THAT(
      problems_of([](nlohmann::json& d) { d["team"]["plan_latency_ticks"] = 4; }),
      testing::Contains(HasSubstr("horizon 0: plan_start_tick is 1, the schedule implies 4")));
  // A slow robot's first move (two ticks, from the first plans' start at
  // tick 1) shown a tick sooner: every state it shows is after tick 1, but
  // the move began at tick 0, before the first plans came.
  const auto first_change = [&](std::size_t robot) {
    const nlohmann::json& path = doc["trajectories"][robot];
    std::size_t t = 1;
    while (t < path.size() && path[t] == path[t - 1]) {
      ++t;
    }
    return t;
  };
  std::size_t slow = 1;
  const auto moves_first_at_the_start = [&](std::size_t r) {
    const std::size_t t = first_change(r);
    const nlohmann::json& path = doc["trajectories"][r];
    return t == 3 && (path[t][0] != path[t - 1][0] || path[t][1] != path[t - 1][1]);
  };
  while (slow < doc["robots"].size() && !moves_first_at_the_start(slow)) {
    slow += 2;  // the odd robots are the slow ones
  }
  ASSERT_LT(slow, doc["robots"].size()) << "no slow robot's first primitive is a move at tick 1";
  // (The cell it enters is then covered a tick sooner, by the end of a
  // horizon that ends at tick 2: that count is made to agree.)
  EXPECT_THAT(problems_of([&](nlohmann::json& d) {
                d["trajectories"][slow][2] = d["trajectories"][slow][3];
                d["timeline"][slow][1][0] = 2;
                std::int64_t end = 0;
                for (nlohmann::json& h : d["horizons"]) {
                  end += h["length"].get<std::int64_t>();
                  if (end == 2) {
                    h["covered_cells"] = h["covered_cells"].get<int>() + 1;
                  }
                }
              }),
              testing::ElementsAre(HasSubstr(
                  fmt::format("robot {} moves at tick 0, before the first plan came", slow))));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["metrics"]["robot_idle_share"] = 0.0; }),
              testing::ElementsAre(HasSubstr("metrics.robot_idle_share is 0")));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["team"]["step_end_ticks"][0] = 2; }),
              testing::ElementsAre(HasSubstr("team.step_end_ticks is not 1, 2, ...")));
}

// A collision that only the rule in time sees. A crawler's forward move
// takes 5 ticks and shows in the trajectories at its last tick, so step by
// step it holds its target cell only then; in time it holds it from the
// move's first tick. A fast robot that passes through that cell in the
// move's first two ticks breaks the rule in time alone. The record is
// tampered with just there (and its coverage counts made to agree), so the
// timed check is the only rule left to break.
TEST(AsyncMission, ValidateSeesACellHeldByASlowMoveBeforeItShows) {
  const WorkspaceGrid open =
      parse_movingai_map("type octile\nheight 3\nwidth 4\nmap\n....\n....\n....\n", "open-4-3");
  RobotTeam team;
  team.types = {turtlebot("crawler", 5), turtlebot("fast", 1)};
  team.robots = {{{{0, 1}, Heading::east}, 0}, {{{1, 0}, Heading::south}, 1}};
  MissionParams params;
  params.team.emplace(team);
  params.schedule = TeamSchedule::async;
  params.seed = 1;
  auto doc = nlohmann::json::parse(
      run_record_to_json(run_mission(open, "open-4-3", team.starts(), params)));
  ASSERT_THAT(validate_run_record(doc.dump(), open), testing::IsEmpty());
  auto& crawler = doc["trajectories"][0];
  auto& fast = doc["trajectories"][1];
  const auto state = [](int x, int y, const char* h) { return nlohmann::json::array({x, y, h}); };
  // What the tamper below relies on: the crawler moves (0, 1) -> (1, 1)
  // over ticks 0-5; the fast robot is at (2, 2) facing south at tick 5
  // and comes back to (2, 0), which the new route skips, later on.
  ASSERT_EQ(crawler[4], state(0, 1, "E"));
  ASSERT_EQ(crawler[5], state(1, 1, "E"));
  ASSERT_EQ(fast[5], state(2, 2, "S"));
  ASSERT_TRUE(std::any_of(fast.begin() + 6, fast.end(),
                          [](const nlohmann::json& s) { return s[0] == 2 && s[1] == 0; }));
  fast[1] = state(1, 1, "S");  // into (1, 1) while the crawler holds it
  fast[2] = state(1, 1, "E");
  fast[3] = state(2, 1, "E");  // and out, two ticks before the move shows
  fast[4] = state(2, 1, "S");
  nlohmann::json timeline = nlohmann::json::array({nlohmann::json::array({0, 1, 0, "S"})});
  for (std::size_t t = 1; t < fast.size(); ++t) {
    if (fast[t] != fast[t - 1]) {
      timeline.push_back(nlohmann::json::array({t, fast[t][0], fast[t][1], fast[t][2]}));
    }
  }
  doc["timeline"][1] = timeline;
  std::vector<std::vector<int>> seen(4, std::vector<int>(3, 0));
  // The record's coverage counts, horizon by horizon, for the new route.
  std::size_t end = 0;
  int covered = 0;
  int without_gain = 0;
  for (auto& h : doc["horizons"]) {
    const int before = covered;
    const std::size_t from = h["index"] == 0 ? 0 : end + 1;
    end += h["length"].get<std::size_t>();
    for (std::size_t t = from; t <= end; ++t) {
      for (const auto& path : doc["trajectories"]) {
        int& cell = seen[path[t][0].get<std::size_t>()][path[t][1].get<std::size_t>()];
        covered += cell == 0 ? 1 : 0;
        cell = 1;
      }
    }
    h["covered_cells"] = covered;
    without_gain += covered == before ? 1 : 0;
  }
  doc["metrics"]["behaviour"]["horizons_without_gain"] = without_gain;
  EXPECT_THAT(validate_run_record(doc.dump(), open),
              testing::ElementsAre("tick 0->1: robots 0 and 1 both hold (1, 1)",
                                   "tick 1->2: robots 0 and 1 both hold (1, 1)",
                                   "tick 2->3: robots 0 and 1 both hold (1, 1)"));
}

// Grid robots that see one cell round and turtlebots with a 60-degree,
// two-cell sensor, on the paper's fields: plan requests circled and paced
// on them (at 514 of 682 cells). A livelock's terminal values toward the
// nearest visible cell hold for plan requests as for horizons.
TEST(AsyncMission, RequestsOnThePapersFieldsDoNotLivelock) {
  RobotType grid = turtlebot("grid", 1);
  grid.motion = MotionModelKind::grid;
  grid.sensor = RangeFinderParams{.range = 1, .fov_deg = 360.0};
  RobotType narrow = turtlebot("narrow", 1);
  narrow.sensor = RangeFinderParams{.range = 2, .fov_deg = 60.0};
  RobotTeam team;
  team.types = {grid, narrow};
  const std::vector<std::pair<RobotState, int>> robots{
      {{{3, 2}, Heading::north}, 1},  {{{15, 13}, Heading::south}, 0},
      {{{26, 13}, Heading::east}, 0}, {{{2, 20}, Heading::west}, 1},
      {{{1, 30}, Heading::south}, 1}, {{{31, 19}, Heading::east}, 0},
      {{{8, 9}, Heading::south}, 1},  {{{5, 31}, Heading::north}, 0},
      {{{27, 9}, Heading::east}, 0},  {{{19, 17}, Heading::west}, 1}};
  for (const auto& [start, type] : robots) {
    team.robots.push_back({start, type});
  }
  MissionParams params;
  params.team.emplace(team);
  params.schedule = TeamSchedule::async;
  params.planner.guidance = "paper";
  params.seed = 62;
  params.threads = 2;
  const MissionRecord r = run_mission(room(), "room-32-32-4.map", team.starts(), params);
  ASSERT_TRUE(r.metrics.complete) << r.stop_reason;
  EXPECT_THAT(validate_run_record(run_record_to_json(r), room()), testing::IsEmpty());
}

// Plan requests with the paper's preset, as a sweep of team missions found
// them stalled. Three slow turtlebots with 45-degree sensors of range 2 on
// the paper's fields stood for good before the preset's repair went on
// from its longest stretch to terminal values; two slow grid robots under
// shares guidance stalled when that second stage dropped the policy's
// guidance, whose own terminal values are its repair.
TEST(AsyncMission, RequestsOnThePapersPresetDoNotLivelock) {
  struct Case {
    const char* map;
    RobotType type;
    std::vector<RobotState> starts;
    const char* guidance;
    int lmin;
    std::uint64_t seed;
  };
  RobotType narrow = turtlebot("narrow", 2);
  narrow.sensor = RangeFinderParams{.range = 2, .fov_deg = 45.0};
  RobotType grid = turtlebot("grid", 2);
  grid.motion = MotionModelKind::grid;
  grid.sensor = RangeFinderParams{.range = 1, .fov_deg = 360.0};
  const std::vector<Case> cases{
      {"random-32-32-10.map",
       narrow,
       {{{10, 0}, Heading::south}, {{19, 6}, Heading::north}, {{13, 24}, Heading::east}},
       "paper",
       4,
       171},
      {"room-32-32-4.map",
       grid,
       {{{27, 2}, Heading::east}, {{0, 17}, Heading::west}},
       "shares",
       3,
       55}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.map);
    const WorkspaceGrid truth =
        load_workspace(test::data_file(std::string("maps/movingai/") + c.map)).grid;
    RobotTeam team;
    team.types = {c.type};
    for (const RobotState& start : c.starts) {
      team.robots.push_back({start, 0});
    }
    MissionParams params;
    params.planner = preset_paper();
    params.planner.guidance = c.guidance;
    params.planner.lmin = c.lmin;
    params.motion = c.type.motion;
    params.team.emplace(team);
    params.schedule = TeamSchedule::async;
    params.seed = c.seed;
    params.threads = 2;
    const MissionRecord r = run_mission(truth, c.map, team.starts(), params);
    ASSERT_TRUE(r.metrics.complete) << r.stop_reason;
    EXPECT_THAT(validate_run_record(run_record_to_json(r), truth), testing::IsEmpty());
  }
}

MissionRecord run_failing(const RobotTeam& team, std::vector<RobotFailure> failures,
                          int threads = 1) {
  MissionParams params;
  params.team.emplace(team);
  params.schedule = TeamSchedule::async;
  params.plan_latency_ticks = 2;
  params.seed = 3;
  params.threads = threads;
  params.failures = std::move(failures);
  return run_mission(room(), "room-32-32-4.map", team.starts(), params);
}

// A robot that breaks down on the asynchronous schedule finishes the plan
// it is on and asks for no other: from the first horizon that lists it as
// failed it stands still for good, and the rest of the team covers what
// it can reach, the same mission on one thread or two.
TEST(AsyncMission, BrokenRobotsStandStillAndTheRestCoverTheMap) {
  const RobotTeam team = team_of(true);
  const MissionRecord r = run_failing(team, {{1, 4}, {4, 0}});
  ASSERT_TRUE(r.metrics.complete) << r.stop_reason;
  EXPECT_THAT(validate_run_record(run_record_to_json(r), room()), testing::IsEmpty());
  for (const RobotState& s : r.trajectories[4]) {
    EXPECT_EQ(s, r.trajectories[4].front());  // broken from the start
  }
  std::size_t step = 0;
  std::size_t k = 0;
  for (; k < r.horizons.size(); ++k) {
    const std::vector<int>& failed = r.horizons[k].failed;
    if (std::find(failed.begin(), failed.end(), 1) != failed.end()) {
      break;
    }
    step += static_cast<std::size_t>(r.horizons[k].length);
  }
  ASSERT_LT(k, r.horizons.size()) << "robot 1 is never listed as failed";
  EXPECT_GE(k, 4U);
  const Trajectory& one = r.trajectories[1];
  EXPECT_TRUE(std::any_of(one.begin(), one.begin() + static_cast<std::ptrdiff_t>(step) + 1,
                          [&](const RobotState& s) { return s != one.front(); }));
  for (std::size_t t = step; t < one.size(); ++t) {
    EXPECT_EQ(one[t], one[step]) << "robot 1 moves at step " << t << " after breaking down";
  }
  const MissionRecord two = run_failing(team, {{1, 4}, {4, 0}}, 2);
  EXPECT_EQ(two.trajectories, r.trajectories);
}

TEST(AsyncMission, ATeamThatBreaksDownWholeStopsIncomplete) {
  const RobotTeam team = team_of(false);
  const MissionRecord r = run_failing(team, {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}});
  EXPECT_FALSE(r.metrics.complete);
  EXPECT_THAT(r.stop_reason, HasSubstr("every robot has broken down"));
  EXPECT_THAT(validate_run_record(run_record_to_json(r), room()), testing::IsEmpty());
  // The last to break down asks for no plan; a last horizon of one tick
  // lists it with the others, and what the team could reach is counted as
  // if none had failed (the spec's rule), so the record is not complete.
  const HorizonRecord& last = r.horizons.back();
  EXPECT_EQ(last.failed.size(), team.starts().size());
  EXPECT_EQ(last.length, 1);
  EXPECT_TRUE(last.clusters.empty());
  EXPECT_EQ(r.metrics.reachable_free_cells, run_failing(team, {}).metrics.reachable_free_cells);
}

// A stop request on the asynchronous schedule, as on the synchronous one,
// ends the mission at once: the robots' plans are cut where the clock
// stands, and the record is valid and incomplete.
TEST(AsyncMission, AStopRequestEndsItWithAValidIncompleteRecord) {
  std::stop_source source;
  MissionParams params;
  params.team.emplace(team_of(true));
  params.schedule = TeamSchedule::async;
  params.plan_latency_ticks = 2;
  params.stop = source.get_token();
  params.on_horizon = [&](const MissionProgress& p) {
    if (p.horizon == 8) {
      source.request_stop();
    }
  };
  const MissionRecord r = run_mission(room(), "room-32-32-4.map", params.team->starts(), params);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_FALSE(r.metrics.complete);
  EXPECT_EQ(r.horizons.size(), 8U);
  EXPECT_THAT(validate_run_record(run_record_to_json(r), room()), testing::IsEmpty());
}

TEST(AsyncMission, WhatItCannotRunIsRefused) {
  MissionParams no_team;
  no_team.schedule = TeamSchedule::async;
  EXPECT_THAT(test::error_message<Error>(
                  [&] { (void)run_mission(room(), "room", place_robots(room(), 2, 1), no_team); }),
              HasSubstr("the asynchronous schedule needs a team"));
  EXPECT_EQ(parse_team_schedule("async"), TeamSchedule::async);
  EXPECT_EQ(parse_team_schedule("later"), std::nullopt);
}

// What `rhocop run --robots N --schedule async` and the Python run_mission
// do with robots placed without a team file: only a schedule or a latency
// makes them a team of one type, which takes the mission's sensor over.
TEST(AsyncMission, PlacedRobotsAreTeamedUpOnlyForAScheduleOrALatency) {
  const std::vector<RobotState> starts = place_robots(room(), 3, 1);
  MissionParams sync;
  team_up_for_schedule(sync, starts);
  EXPECT_FALSE(sync.team.has_value());

  MissionParams latency;
  latency.plan_latency_ticks = 2;
  team_up_for_schedule(latency, starts);
  ASSERT_TRUE(latency.team.has_value());
  EXPECT_EQ(latency.team->starts(), starts);

  MissionParams async;
  async.schedule = TeamSchedule::async;
  async.sensor = RangeFinderParams{.range = 2, .fov_deg = 60.0};
  team_up_for_schedule(async, starts);
  ASSERT_TRUE(async.team.has_value());
  EXPECT_FALSE(async.sensor.has_value());
  EXPECT_EQ(async.team->type_of(2).range_finder().range, 2);
  const RobotTeam teamed = *async.team;
  team_up_for_schedule(async, place_robots(room(), 5, 2));
  EXPECT_EQ(async.team->starts(), teamed.starts()) << "a team is kept";
  const MissionRecord r = run_mission(room(), "room-32-32-4.map", starts, async);
  EXPECT_TRUE(r.metrics.complete) << r.stop_reason;
  EXPECT_THAT(validate_run_record(run_record_to_json(r), room()), testing::IsEmpty());
}

}  // namespace
}  // namespace rhocop
