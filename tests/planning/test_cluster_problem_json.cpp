#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "rhocop/core/error.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"
#include "test_helpers/cluster_problems.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

constexpr std::string_view kGood = R"({
  "format": "rhocop-cluster-problem/1",
  "motion_model": "turtlebot",
  "horizon": 3,
  "width": 4, "height": 3,
  "box": [1, 0, 3, 2],
  "utility": [[9, 0.5, 1, null], [9, 1.5, null, 2], [9, 1, 1, 1]],
  "robots": [[1, 0, "E"], [3, 2, "N"]],
  "costs": {"move": 0.2, "rotate": 0.1, "wait": 0.0}
})";

TEST(ClusterProblemJson, ParsesTheSpecsFields) {
  const ClusterProblem p = parse_cluster_problem(kGood, "p.json");
  EXPECT_EQ(p.motion_model, MotionModelKind::turtlebot);
  EXPECT_EQ(p.horizon, 3);
  EXPECT_EQ(p.map_width, 4);
  EXPECT_EQ(p.box, (GridRect{1, 0, 3, 2}));
  EXPECT_EQ(p.utility_of({1, 1}), 1.5);
  EXPECT_FALSE(p.utility_of({2, 1}).has_value());  // null
  EXPECT_FALSE(p.utility_of({0, 0}).has_value());  // outside the box
  ASSERT_EQ(p.starts.size(), 2U);
  EXPECT_EQ(p.starts[1], (RobotState{{3, 2}, Heading::north}));
  EXPECT_DOUBLE_EQ(p.costs.rotate, 0.1);
}

void expect_same_costs(const PrimitiveCosts& a, const PrimitiveCosts& b) {
  EXPECT_DOUBLE_EQ(a.move, b.move);
  EXPECT_DOUBLE_EQ(a.rotate, b.rotate);
  EXPECT_DOUBLE_EQ(a.wait, b.wait);
}

TEST(ClusterProblemJson, RoundTripsThroughItsOwnWriter) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const ClusterProblem p = test::random_problem(
        {.model = seed % 2 == 0 ? MotionModelKind::grid : MotionModelKind::turtlebot,
         .terminal = seed % 3 == 0,
         .mixed = seed % 4 == 1,
         .slow = seed % 5 == 2,
         .reserved = seed % 3 == 1},
        seed);
    const ClusterProblem q = parse_cluster_problem(cluster_problem_to_json(p), "p");
    EXPECT_EQ(q.reserved, p.reserved);
    EXPECT_EQ(q.motion_model, p.motion_model);
    EXPECT_EQ(q.robot_models, p.robot_models);
    ASSERT_EQ(q.robot_costs.size(), p.robot_costs.size());
    for (std::size_t r = 0; r < p.robot_costs.size(); ++r) {
      expect_same_costs(q.robot_costs[r], p.robot_costs[r]);
    }
    ASSERT_EQ(q.robot_durations.size(), p.robot_durations.size());
    for (std::size_t r = 0; r < p.robot_durations.size(); ++r) {
      EXPECT_EQ(q.robot_durations[r].forward, p.robot_durations[r].forward);
      if (p.model_kind(r) == MotionModelKind::turtlebot) {
        EXPECT_EQ(q.robot_durations[r].rotate, p.robot_durations[r].rotate);
      }
    }
    EXPECT_EQ(q.horizon, p.horizon);
    EXPECT_EQ(q.map_width, p.map_width);
    EXPECT_EQ(q.map_height, p.map_height);
    expect_same_costs(q.costs, p.costs);
    EXPECT_EQ(q.box, p.box);
    ASSERT_EQ(q.starts.size(), p.starts.size());
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      EXPECT_EQ(q.starts[r].cell, p.starts[r].cell);
      if (p.model_kind(r) == MotionModelKind::turtlebot) {
        EXPECT_EQ(q.starts[r].heading, p.starts[r].heading);
      }
    }
    EXPECT_TRUE((q.allowed == p.allowed).all());
    EXPECT_TRUE(((q.utility - p.utility).abs() < 1e-12 || q.allowed == 0).all());
    ASSERT_EQ(q.terminal.size(), p.terminal.size());
    for (std::size_t r = 0; r < p.terminal.size(); ++r) {
      EXPECT_TRUE(((q.terminal[r] - p.terminal[r]).abs() < 1e-12).all());
    }
  }
}

TEST(ClusterPlanJson, CarriesStatusObjectiveAndStates) {
  const ClusterProblem p = parse_cluster_problem(kGood, "p.json");
  const PlanResult r = BranchAndBoundPlanner().solve(p, {});
  const std::string doc = cluster_plan_to_json(p, r, "bnb");
  EXPECT_NE(doc.find("\"format\":\"rhocop-cluster-plan/1\""), std::string::npos) << doc;
  EXPECT_NE(doc.find("\"status\":\"optimal\""), std::string::npos) << doc;
  EXPECT_NE(doc.find("[[1,0,\"E\"]"), std::string::npos) << doc;
  EXPECT_NE(doc.find("\"solve_time_s\""), std::string::npos) << doc;
}

std::string with(const std::string& from, const std::string& to) {
  std::string s{kGood};
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

struct BadProblem {
  std::string name;
  std::string text;
  std::string says;
  friend void PrintTo(const BadProblem& b, std::ostream* os) { *os << b.name; }
};

class ClusterProblemJsonMalformed : public testing::TestWithParam<BadProblem> {};

TEST_P(ClusterProblemJsonMalformed, IsRejectedWithAClearMessage) {
  const std::string msg = test::error_message<ParseError>(
      [&] { (void)parse_cluster_problem(GetParam().text, "p.json"); });
  EXPECT_NE(msg.find("p.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().says), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ClusterProblemJsonMalformed,
    testing::Values(
        BadProblem{"syntax", "{\"format\": ", "p.json:1:12: malformed JSON"},
        BadProblem{"not_object", "[1, 2]", "expected a JSON object"},
        BadProblem{"repeated_key", with("\"horizon\": 3", "\"horizon\": 3, \"horizon\": 4"),
                   "the key \"horizon\" appears twice"},
        BadProblem{"deep", std::string(100000, '[') + std::string(100000, ']'),
                   "nested deeper than 32 levels"},
        BadProblem{
            "deep_field",
            with("\"horizon\": 3", "\"horizon\": " + std::string(30, '[') + std::string(30, ']')),
            "field 'horizon': expected an integer, got [[[[["},
        BadProblem{"nul", with("\"horizon\": 3", std::string("\"horizon\": 3\0", 13)),
                   "a NUL byte"},
        BadProblem{"format", with("cluster-problem/1", "cluster-problem/2"), "field 'format'"},
        BadProblem{"model", with("\"turtlebot\"", "\"drone\""), "field 'motion_model'"},
        BadProblem{"horizon_zero", with("\"horizon\": 3", "\"horizon\": 0"),
                   "field 'horizon': 0 is outside 1..64"},
        BadProblem{"horizon_type", with("\"horizon\": 3", "\"horizon\": \"3\""),
                   "field 'horizon': expected an integer"},
        BadProblem{"missing_horizon", with("\"horizon\": 3,", ""), "field 'horizon': is missing"},
        BadProblem{"missing_costs",
                   with(",\n  \"costs\": {\"move\": 0.2, \"rotate\": 0.1, \"wait\": 0.0}", ""),
                   "field 'costs': is missing"},
        BadProblem{"missing_rotate", with("\"rotate\": 0.1, ", ""),
                   "field 'costs.rotate': is missing"},
        BadProblem{"negative_cost", with("\"move\": 0.2", "\"move\": -0.2"), "move cost"},
        BadProblem{"huge", with("\"width\": 4, \"height\": 3", "\"width\": 100000, \"height\": 3"),
                   "field 'width'"},
        BadProblem{"wide_area",
                   with("\"width\": 4, \"height\": 3", "\"width\": 30000, \"height\": 30000"),
                   "exceed the limit"},
        BadProblem{"box_outside", with("[1, 0, 3, 2]", "[1, 0, 4, 2]"), "field 'box[2]'"},
        BadProblem{"box_inverted", with("[1, 0, 3, 2]", "[3, 0, 1, 2]"), "field 'box'"},
        BadProblem{"rows", with(", [9, 1, 1, 1]]", "]"), "field 'utility': expected an array of 3"},
        BadProblem{"row_length", with("[9, 1, 1, 1]", "[9, 1, 1]"),
                   "field 'utility[2]': expected an array of 4"},
        BadProblem{"utility_text", with("0.5", "\"high\""), "field 'utility[0][1]'"},
        BadProblem{"no_robots", with("[[1, 0, \"E\"], [3, 2, \"N\"]]", "[]"), "no robot"},
        BadProblem{"no_heading", with("[1, 0, \"E\"]", "[1, 0]"), "field 'robots[0]'"},
        BadProblem{"bad_heading", with("\"E\"]", "\"NE\"]"), "field 'robots[0][2]'"},
        BadProblem{"robot_outside_map", with("[3, 2, \"N\"]", "[4, 2, \"N\"]"),
                   "field 'robots[1][0]'"},
        BadProblem{"start_outside_box", with("[3, 2, \"N\"]", "[0, 2, \"N\"]"), "outside the box"},
        BadProblem{"start_forbidden", with("[3, 2, \"N\"]", "[2, 1, \"N\"]"), "forbidden"},
        BadProblem{"two_on_one", with("[3, 2, \"N\"]", "[1, 0, \"S\"]"), "both start"},
        BadProblem{"robot_models_count",
                   with("\"costs\"", "\"robot_models\": [\"grid\"], \"costs\""),
                   "field 'robot_models': expected an array of 2"},
        BadProblem{"robot_model_name",
                   with("\"costs\"", "\"robot_models\": [\"turtlebot\", \"drone\"], \"costs\""),
                   "field 'robot_models[1]': expected \"turtlebot\" or \"grid\""},
        BadProblem{"grid_robot_with_heading",
                   with("\"costs\"", "\"robot_models\": [\"turtlebot\", \"grid\"], \"costs\""),
                   "field 'robots[1]': expected [x, y] for a grid robot"},
        BadProblem{"robot_costs_field",
                   with("\"costs\"",
                        "\"robot_costs\": [{\"move\": 1, \"rotate\": 1}, "
                        "{\"move\": 1, \"rotate\": 1, \"wait\": 0}], \"costs\""),
                   "field 'robot_costs[0].wait': is missing"},
        BadProblem{"robot_costs_negative",
                   with("\"costs\"",
                        "\"robot_costs\": [{\"move\": 1, \"rotate\": -1, \"wait\": 0}, "
                        "{\"move\": 1, \"rotate\": 1, \"wait\": 0}], \"costs\""),
                   "robot 0: "},
        BadProblem{"durations_count", with("\"costs\"", "\"robot_durations\": [{}], \"costs\""),
                   "field 'robot_durations': expected an array of 2"},
        BadProblem{"durations_zero",
                   with("\"costs\"", "\"robot_durations\": [{\"forward\": 0}, {}], \"costs\""),
                   "field 'robot_durations[0].forward': 0 is outside 1..64"},
        BadProblem{"durations_key",
                   with("\"costs\"", "\"robot_durations\": [{}, {\"move\": 2}], \"costs\""),
                   "field 'robot_durations[1].move': a turtlebot's durations are"},
        BadProblem{"reserved_steps", with("\"costs\"", "\"reserved\": [[], []], \"costs\""),
                   "field 'reserved': expected an array of 3"},
        BadProblem{"reserved_cell",
                   with("\"costs\"", "\"reserved\": [[], [[1, 7]], []], \"costs\""),
                   "field 'reserved[1][0][1]': 7 is outside 0..2"},
        BadProblem{"reserved_start",
                   with("\"costs\"", "\"reserved\": [[[3, 2]], [], []], \"costs\""),
                   "step 1: robot 1's start (3, 2) is reserved"},
        BadProblem{"terminal_robots", with("\"costs\"", "\"terminal\": [[]], \"costs\""),
                   "field 'terminal': expected an array of 2"},
        BadProblem{"terminal_rows", with("\"costs\"", "\"terminal\": [[], []], \"costs\""),
                   "field 'terminal[0]': expected an array of 3"},
        BadProblem{"terminal_headings",
                   with("\"costs\"",
                        "\"terminal\": [[[0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]], [[0, "
                        "0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]], \"costs\""),
                   "field 'terminal[0][0][1]': expected null or [N, E, S, W]"}),
    [](const testing::TestParamInfo<BadProblem>& param) { return param.param.name; });

TEST(ClusterProblemJson, TerminalValuesPerRobotAndHeading) {
  const std::string rows =
      "[[null, [0, -1, -2, -3], null, null], [null, null, null, null], "
      "[null, null, null, null]]";
  const ClusterProblem p = parse_cluster_problem(
      with("\"costs\"", "\"terminal\": [" + rows + ", " + rows + "], \"costs\""), "p.json");
  ASSERT_EQ(p.terminal.size(), 2U);
  EXPECT_DOUBLE_EQ(p.terminal_value(1, {{1, 0}, Heading::south}), -2.0);
  EXPECT_DOUBLE_EQ(p.terminal_value(0, {{1, 0}, Heading::west}), -3.0);
  EXPECT_DOUBLE_EQ(p.terminal_value(0, {{2, 1}, Heading::west}), 0.0);
}

TEST(ClusterProblemJson, AClusterMayMixMotionModels) {
  std::string mixed = with("[3, 2, \"N\"]", "[3, 2]");
  mixed.insert(mixed.find("\"costs\""), "\"robot_models\": [\"turtlebot\", \"grid\"], ");
  const ClusterProblem p = parse_cluster_problem(mixed, "p");
  EXPECT_EQ(p.model_kind(0), MotionModelKind::turtlebot);
  EXPECT_EQ(p.model_kind(1), MotionModelKind::grid);
  const PlanResult r = BranchAndBoundPlanner().solve(p, {});
  const std::string doc = cluster_plan_to_json(p, r, "bnb");
  EXPECT_NE(doc.find("[[1,0,\"E\"]"), std::string::npos) << doc;
  EXPECT_NE(doc.find("[[3,2],"), std::string::npos) << doc;
}

TEST(ClusterProblemJson, GridRobotsAreXY) {
  std::string grid = with("\"turtlebot\"", "\"grid\"");
  EXPECT_THROW((void)parse_cluster_problem(grid, "p"), ParseError);
  grid = grid.replace(grid.find("[1, 0, \"E\"], [3, 2, \"N\"]"), 24, "[1, 0], [3, 2]");
  EXPECT_EQ(parse_cluster_problem(grid, "p").starts.size(), 2U);
}

}  // namespace
}  // namespace rhocop
