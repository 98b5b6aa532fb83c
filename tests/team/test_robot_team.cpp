#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "rhocop/core/error.hpp"
#include "rhocop/team/robot_team.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

using testing::HasSubstr;

// The form other tools write (issue 14), exactly.
constexpr const char* kIssueExample = R"(types:
  fast: {motion: turtlebot, durations: {forward: 1, rotate: 1, wait: 1},
         sensor: {range: 4, fov_deg: 90}}
  slow: {motion: turtlebot, durations: {forward: 2, rotate: 1, wait: 1}}
  rover: {motion: grid, durations: {move: 1, wait: 1}}
robots:
  - {x: 3, y: 4, heading: S, type: fast}
  - {x: 9, y: 4, type: rover}
)";

TEST(RobotTeam, ReadsTheFormOtherToolsWrite) {
  const RobotTeam team = parse_team(kIssueExample, "team.yaml");
  ASSERT_EQ(team.types.size(), 3U);
  EXPECT_EQ(team.types[0].name, "fast");
  EXPECT_EQ(team.types[1].name, "slow");
  EXPECT_EQ(team.types[1].durations, (PrimitiveDurations{2, 1, 1}));
  EXPECT_FALSE(team.types[1].sensor);  // the motion model's range finder
  EXPECT_EQ(team.types[1].range_finder().range,
            default_range_finder(MotionModelKind::turtlebot).range);
  EXPECT_EQ(team.types[2].motion, MotionModelKind::grid);
  EXPECT_EQ(team.types[2].range_finder().fov_deg, 360.0);
  ASSERT_EQ(team.robots.size(), 2U);
  EXPECT_EQ(team.robots[0].start, (RobotState{{3, 4}, Heading::south}));
  EXPECT_EQ(team.type_of(0).name, "fast");
  EXPECT_EQ(team.type_of(1).name, "rover");
  EXPECT_FALSE(team.one_motion_model());
  EXPECT_TRUE(team.ignored_keys.empty());
}

TEST(RobotTeam, ATypesSensorMaySightObstaclesByTheirFaces) {
  const RobotTeam team = parse_team(
      "types:\n  cam: {motion: turtlebot, sensor: {fov_deg: 60, obstacles: face}}\n"
      "robots:\n  - {x: 1, y: 1, type: cam}\n",
      "team.yaml");
  ASSERT_TRUE(team.types[0].sensor);
  EXPECT_EQ(team.types[0].range_finder().obstacles, ObstacleSighting::face);
  EXPECT_EQ(team.types[0].range_finder().range, 4);
  EXPECT_EQ(parse_team(kIssueExample, "team.yaml").types[0].range_finder().obstacles,
            ObstacleSighting::centre);
}

TEST(RobotTeam, MissingKeysTakeDefaultsAndUnknownKeysAreNotedNotRefused) {
  const RobotTeam team = parse_team(R"(version: 3
types:
  slow:
    motion: turtlebot
    colour: red
    durations: {forward: 3}
robots:
  - {x: 1, y: 2, type: slow, name: scout}
)",
                                    "t.yaml");
  EXPECT_EQ(team.types[0].durations, (PrimitiveDurations{3, 1, 1}));
  EXPECT_EQ(team.robots[0].start.heading, Heading::south);
  EXPECT_THAT(team.ignored_keys,
              testing::ElementsAre("line 1: version", "line 5: types.slow.colour",
                                   "line 8: robots[0].name"));
}

// Robots placed without a team file, as a team of one type: the given
// model and sensor (unset, the model's), one tick a primitive.
TEST(RobotTeam, ATeamOfOneTypeKeepsTheStartsInOrder) {
  const std::vector<RobotState> starts{{{3, 4}, Heading::east}, {{9, 4}, Heading::south}};
  const RobotTeam team = team_of_one_type(starts, MotionModelKind::turtlebot,
                                          RangeFinderParams{.range = 2, .fov_deg = 60.0});
  EXPECT_NO_THROW(check_team(team));
  ASSERT_EQ(team.types.size(), 1U);
  EXPECT_EQ(team.starts(), starts);
  EXPECT_EQ(team.type_of(1).range_finder().range, 2);
  EXPECT_EQ(team.type_of(0).durations.forward, 1);
  const RobotTeam grid = team_of_one_type(starts, MotionModelKind::grid, std::nullopt);
  EXPECT_EQ(grid.type_of(0).range_finder().fov_deg,
            default_range_finder(MotionModelKind::grid).fov_deg);
}

TEST(RobotTeam, DurationsCountTicksPerPrimitive) {
  RobotType t;
  t.durations = {.forward = 2, .rotate = 3, .wait = 1};
  EXPECT_EQ(t.ticks({Action::move, Heading::east}), 2);
  EXPECT_EQ(t.ticks({Action::rotate_left, Heading::east}), 3);
  EXPECT_EQ(t.ticks({Action::wait, Heading::north}), 1);
}

TEST(RobotTeam, BadFilesAreRefusedAtTheirLineNamingTheKey) {
  const std::string robot = "robots:\n  - {x: 1, y: 1, type: a}\n";
  const std::string types = "types:\n  a: {motion: ";
  const struct {
    std::string text;
    std::string says;
  } cases[] = {
      {"types:\n  a: {durations: {forward: 1}}\n" + robot, "needs a motion"},
      {types + "wheel}\n" + robot, "'wheel' is not turtlebot or grid"},
      {types + "turtlebot, durations: {forward: 0}}\n" + robot, "bad.yaml:2:"},
      {types + "turtlebot, durations: {forward: 0}}\n" + robot,
       "'forward': expected a whole number of ticks, 1..64"},
      {types + "grid, durations: {forward: 2}}\n" + robot,
       "a grid robot's durations are move and wait"},
      {types + "turtlebot, durations: {move: 2}}\n" + robot,
       "a turtlebot's durations are forward, rotate and wait"},
      {types + "turtlebot, sensor: {range: 0}}\n" + robot, "sensor range 0"},
      {types + "turtlebot, sensor: {fov_deg: 400}}\n" + robot, "field of view 400"},
      {types + "grid, sensor: {fov_deg: 120}}\n" + robot, "sensor must see all round"},
      {types + "turtlebot, sensor: {obstacles: 2}}\n" + robot, "'2' is not centre or face"},
      {types + "turtlebot, costs: {move: -1}}\n" + robot, "move cost -1"},
      {types + "grid}\nrobots:\n  - {x: 1, y: 1, type: b}\n", "'b' is not a type of this file"},
      {types + "grid}\nrobots:\n  - {x: 1, y: 1, type: \"\\e[2Jb\"}\n",
       "'\\x1b[2Jb' is not a type of this file"},
      {types + "grid}\nrobots:\n  - {x: 1, type: a}\n", "needs 'y'"},
      {types + "grid}\nrobots:\n  - {x: 1, y: z, type: a}\n", "'y': expected an integer"},
      {types + "grid}\nrobots:\n  - {x: 99999999999, y: 1, type: a}\n",
       "'x': 99999999999 is out of range"},
      {types + "turtlebot}\nrobots:\n  - {x: 1, y: 1, heading: Q, type: a}\n",
       "'Q' is not N, E, S or W"},
      {types + "grid}\nrobots: []\n", "expected a list of robots"},
      {robot, "'types'"},
      {"- 1\n- 2\n", "expected a mapping"},
      {"types: {a: {motion: grid}\n", "bad.yaml:"},
  };
  for (const auto& c : cases) {
    EXPECT_THAT(test::error_message<ParseError>([&] { (void)parse_team(c.text, "bad.yaml"); }),
                HasSubstr(c.says))
        << c.text;
  }
}

TEST(RobotTeam, StartsMustBeFreeDistinctCellsOfTheMap) {
  const WorkspaceGrid grid = WorkspaceGrid::from_rows({"..@", "...", "..."});
  RobotTeam team = parse_team(
      "types:\n  a: {motion: grid}\nrobots:\n  - {x: 0, y: 0, type: a}\n  - {x: 1, y: 1, type: "
      "a}\n",
      "t");
  check_team_on(team, grid);
  team.robots[1].start.cell = {2, 0};
  EXPECT_THAT(test::error_message<Error>([&] { check_team_on(team, grid); }),
              HasSubstr("robot 1 starts at (2, 0), which is not a free cell"));
  team.robots[1].start.cell = {3, 0};
  EXPECT_THAT(test::error_message<Error>([&] { check_team_on(team, grid); }),
              HasSubstr("outside the 3 x 3 map"));
  team.robots[1].start.cell = {0, 0};
  EXPECT_THAT(test::error_message<Error>([&] { check_team_on(team, grid); }),
              HasSubstr("robots 0 and 1 both start at (0, 0)"));
  team.robots[1].type = 4;
  EXPECT_THAT(test::error_message<Error>([&] { check_team(team); }),
              HasSubstr("robot 1: type 4 does not exist"));
  team.types.push_back(team.types[0]);
  team.robots[1].type = 0;
  EXPECT_THAT(test::error_message<Error>([&] { check_team(team); }),
              HasSubstr("two robot types are called 'a'"));
}

}  // namespace
}  // namespace rhocop
