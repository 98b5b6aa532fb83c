// Missions of mixed teams on the synchronous schedule (docs/teams.md): the
// rhocop-run/2 record, its clock and metrics, and what rhocop validate
// makes of a record that was tampered with.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>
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

RobotType turtlebot(const std::string& name, int forward, int range = 4) {
  RobotType type;
  type.name = name;
  type.durations.forward = forward;
  type.sensor = RangeFinderParams{range, 90.0};
  return type;
}

/// Two fast and two slow turtlebots on the room map's largest region.
RobotTeam fast_and_slow() {
  RobotTeam team;
  team.types = {turtlebot("fast", 1), turtlebot("slow", 2, 3)};
  const auto starts = place_robots(room(), 4, 5);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    team.robots.push_back({starts[i], static_cast<int>(i % 2)});
  }
  return team;
}

MissionRecord run_team(const RobotTeam& team, int latency = 0, int max_horizons = 10000,
                       int lmin = GlobalPlannerParams{}.lmin) {
  MissionParams params;
  params.planner.lmin = lmin;
  params.team = team;
  params.plan_latency_ticks = latency;
  params.max_horizons = max_horizons;
  params.seed = 2;
  return run_mission(room(), "room-32-32-4.map", team.starts(), params);
}

TEST(TeamMission, RunsInTicksAndItsRecordValidates) {
  const RobotTeam team = fast_and_slow();
  const MissionRecord r = run_team(team, 2);
  ASSERT_TRUE(r.metrics.complete) << r.stop_reason;
  EXPECT_THAT(check_timed_trajectories(team, r.clock.trajectories), testing::IsEmpty());
  const std::string json = run_record_to_json(r);
  EXPECT_THAT(validate_run_record(json, room()), testing::IsEmpty());
  const auto doc = nlohmann::json::parse(json);
  EXPECT_EQ(doc["format"], "rhocop-run/2");
  EXPECT_EQ(doc["robots"][1]["type"], "slow");
  EXPECT_EQ(doc["team"]["types"][1]["durations"]["forward"], 2);
  EXPECT_EQ(doc["config"]["sensor"]["range"], 4);  // the farthest a type sees
  // Slow robots make steps longer, and the planner's two ticks a horizon
  // come on top: the makespan is more than the steps plus the latency.
  const std::int64_t latency = std::int64_t{2} * r.metrics.iterations;
  EXPECT_GT(r.metrics.makespan_ticks, r.metrics.total_horizon_length + latency);
  EXPECT_NEAR(r.metrics.planner_busy_share,
              static_cast<double>(latency) / static_cast<double>(r.metrics.makespan_ticks), 1e-12);
  EXPECT_GT(r.metrics.robot_idle_share, 0.0);
  EXPECT_LT(r.metrics.robot_idle_share, 1.0);
}

TEST(TeamMission, ATeamOfUnitRobotsTakesOneTickAStep) {
  RobotTeam team = fast_and_slow();
  team.types[1] = turtlebot("slow", 1, 4);
  const MissionRecord r = run_team(team);
  ASSERT_TRUE(r.metrics.complete);
  EXPECT_EQ(r.metrics.makespan_ticks, r.metrics.total_horizon_length);
  EXPECT_EQ(r.metrics.planner_busy_share, 0.0);
  // Idle robot-ticks are then exactly the wait steps.
  const MissionBehaviour& b = r.metrics.behaviour;
  EXPECT_NEAR(r.metrics.robot_idle_share, b.share(b.wait_steps), 1e-12);
}

TEST(TeamMission, EachRobotSensesWithItsTypesRangeFinder) {
  RobotTeam near = fast_and_slow();
  RobotTeam far = near;
  for (RobotType& t : near.types) {
    t.sensor = RangeFinderParams{1, 90.0};
  }
  for (RobotType& t : far.types) {
    t.sensor = RangeFinderParams{6, 90.0};
  }
  const auto known = [](const MissionRecord& r) {
    std::size_t cells = r.initial_known.size();
    for (const HorizonRecord& h : r.horizons) {
      cells += h.discovered.size();
    }
    return cells;
  };
  EXPECT_LT(known(run_team(near, 0, 3)), known(run_team(far, 0, 3)));
}

TEST(TeamMission, ValidateFindsATamperedClock) {
  const RobotTeam team = fast_and_slow();
  const auto doc = nlohmann::json::parse(run_record_to_json(run_team(team, 1, 8)));
  const auto problems_of = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json d = doc;
    edit(d);
    return validate_run_record(d.dump(), room());
  };
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["timeline"][1][1][0] = 1; }),
              testing::ElementsAre(HasSubstr("timeline[1] is not robot 1's states in ticks")));
  EXPECT_THAT(
      problems_of([](nlohmann::json& d) { d["team"]["types"][1]["durations"]["forward"] = 1; }),
      testing::Contains(HasSubstr("team.step_end_ticks is not what the steps' durations")));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["team"]["plan_latency_ticks"] = 0; }),
              testing::Contains(HasSubstr("a latency of 0 ticks")));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["metrics"]["makespan_ticks"] = 3; }),
              testing::ElementsAre(HasSubstr("metrics.makespan_ticks is 3")));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["robots"][0]["type"] = "medium"; }),
              testing::ElementsAre(HasSubstr("robots[0].type is \"medium\"")));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["team"]["types"][0]["motion"] = "grid"; }),
              testing::ElementsAre(HasSubstr("team.types[0] is not a type of this record's")));
  EXPECT_THAT(problems_of([](nlohmann::json& d) { d["format"] = "rhocop-run/1"; }),
              testing::Contains(HasSubstr("a rhocop-run/1 record has no team")));
}

TEST(TeamMission, ATypeNoRobotHasMayBeOfAnotherModel) {
  // A team file of turtlebots that also names a grid type nobody uses: the
  // record is a turtlebot record, and it validates.
  RobotTeam team = fast_and_slow();
  RobotType rover;
  rover.name = "rover";
  rover.motion = MotionModelKind::grid;
  team.types.push_back(rover);
  const MissionRecord r = run_team(team, 0, 6);
  const std::string json = run_record_to_json(r);
  EXPECT_EQ(nlohmann::json::parse(json)["motion_model"], "turtlebot");
  EXPECT_THAT(validate_run_record(json, room()), testing::IsEmpty());
}

TEST(TeamMission, ATeamMayMixTurtlebotsAndGridRobots) {
  RobotTeam team = fast_and_slow();
  team.types[1].motion = MotionModelKind::grid;  // slow rovers: a move takes 2 ticks
  team.types[1].sensor.reset();                  // a grid robot's own, all round
  const MissionRecord r = run_team(team);
  ASSERT_TRUE(r.metrics.complete) << r.stop_reason;
  EXPECT_THAT(check_timed_trajectories(team, r.clock.trajectories), testing::IsEmpty());
  const std::string json = run_record_to_json(r);
  EXPECT_THAT(validate_run_record(json, room()), testing::IsEmpty());
  const auto doc = nlohmann::json::parse(json);
  EXPECT_EQ(doc["motion_model"], "mixed");
  EXPECT_EQ(doc["robots"][0]["start"].size(), 3U);  // a turtlebot: x, y, heading
  EXPECT_EQ(doc["robots"][1]["start"].size(), 2U);  // a grid robot: x, y
  // A grid robot moves to any neighbour without turning; a turtlebot only
  // ever moves ahead (the validator checks that), so the rovers' moves
  // across their heading are theirs.
  int sideways = 0;
  for (std::size_t i = 1; i < r.trajectories.size(); i += 2) {
    const Trajectory& t = r.trajectories[i];
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      EXPECT_EQ(t[k + 1].heading, Heading::north);
      sideways += t[k + 1].cell.x != t[k].cell.x || t[k + 1].cell.y > t[k].cell.y ? 1 : 0;
    }
  }
  EXPECT_GT(sideways, 0);
  nlohmann::json tampered = doc;
  tampered["trajectories"][1][1] = {1, 1, "N"};
  EXPECT_THAT(validate_run_record(tampered.dump(), room()),
              testing::Contains(HasSubstr("robot 1 at t=1: state [1,1,\"N\"] is not [x, y]")));
  tampered = doc;
  tampered["team"]["types"][1]["motion"] = "drone";
  EXPECT_THAT(validate_run_record(tampered.dump(), room()),
              testing::Contains(HasSubstr("robots[1].type is \"slow\", not a type of team.types")));
}

TEST(TeamMission, EachTypePlansWithItsOwnCosts) {
  const RobotTeam plain = fast_and_slow();
  RobotTeam costly = plain;
  costly.types[0].costs = PrimitiveCosts{.move = 0.2, .rotate = 3.0, .wait = 0.0};
  // Horizons of three steps, where a plan can trade turns for moves: in
  // one step the guidance's values outweigh any turn cost (they rise with
  // it, so that following them pays), and every useful turn is taken.
  const MissionRecord a = run_team(plain, 0, 10000, 3);
  const MissionRecord b = run_team(costly, 0, 10000, 3);
  ASSERT_TRUE(a.metrics.complete && b.metrics.complete);
  const std::string json = run_record_to_json(b);
  EXPECT_THAT(validate_run_record(json, room()), testing::IsEmpty());
  const auto doc = nlohmann::json::parse(json);
  EXPECT_EQ(doc["team"]["types"][0]["costs"]["rotate"], 3.0);
  EXPECT_FALSE(doc["team"]["types"][1].contains("costs"));
  // The fast robots (even ids), whose turns now cost 15 moves, turn less.
  const auto turns = [](const MissionRecord& r) {
    int n = 0;
    for (std::size_t i = 0; i < r.trajectories.size(); i += 2) {
      for (std::size_t k = 0; k + 1 < r.trajectories[i].size(); ++k) {
        n += r.trajectories[i][k].heading != r.trajectories[i][k + 1].heading ? 1 : 0;
      }
    }
    return n;
  };
  EXPECT_LT(turns(b), turns(a));
  auto tampered = doc;
  tampered["team"]["types"][0]["costs"]["rotate"] = -1.0;
  EXPECT_THAT(validate_run_record(tampered.dump(), room()),
              testing::Contains(HasSubstr("team.types[0].costs is not")));
}

TEST(TeamMission, WhatDoesNotFitTheTeamIsRefused) {
  const RobotTeam team = fast_and_slow();
  const auto refused = [](const RobotTeam& t, MissionParams params = {}) {
    params.team = t;
    const auto starts = t.starts();
    return test::error_message<Error>([&] { (void)run_mission(room(), "room", starts, params); });
  };
  MissionParams grid;
  grid.motion = MotionModelKind::grid;
  EXPECT_THAT(refused(team, grid), HasSubstr("the team's robots move by the turtlebot model"));
  MissionParams sensor;
  sensor.sensor = RangeFinderParams{};
  EXPECT_THAT(refused(team, sensor), HasSubstr("give no other sensor"));
  MissionParams elsewhere;
  elsewhere.team = team;
  auto starts = team.starts();
  std::swap(starts[0], starts[1]);
  EXPECT_THAT(
      test::error_message<Error>([&] { (void)run_mission(room(), "room", starts, elsewhere); }),
      HasSubstr("starts where the team's robots start"));
  MissionParams latency;
  latency.plan_latency_ticks = 3;
  EXPECT_THAT(test::error_message<Error>(
                  [&] { (void)run_mission(room(), "room", team.starts(), latency); }),
              HasSubstr("a planning latency in ticks needs a team"));
}

}  // namespace
}  // namespace rhocop
