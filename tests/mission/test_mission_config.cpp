#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/mission_config.hpp"
#include "rhocop/mission/run_record.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

TEST(MissionConfig, AppliesTheKeysGiven) {
  MissionParams p;
  apply_mission_config(
      "lmin: 3\nweights: {U: 1.0, V: 0.1, C: 0.1}\nsensor: {range: 6}\n"
      "planner: z3\nguidance: paper\ncosts: {move: 1.0}\n",
      "c.yaml", p);
  EXPECT_EQ(p.planner.lmin, 3);
  EXPECT_DOUBLE_EQ(p.planner.weights.unexplored, 1.0);
  EXPECT_DOUBLE_EQ(p.planner.weights.covered, 0.1);
  EXPECT_EQ(p.planner.planner, "z3");
  EXPECT_EQ(p.planner.guidance, "paper");
  EXPECT_DOUBLE_EQ(p.planner.costs.move, 1.0);
  EXPECT_DOUBLE_EQ(p.planner.costs.rotate, 0.2);  // untouched
  ASSERT_TRUE(p.sensor.has_value());
  EXPECT_EQ(p.sensor->range, 6);
  EXPECT_DOUBLE_EQ(p.sensor->fov_deg, 90.0);
  EXPECT_EQ(p.planner.rho_cluster, GlobalPlannerParams{}.rho_cluster);
}

// docs/cli.md: a record's `config` can be fed back as --config, and the
// mission comes out the same (issue 16 found solve_time_limit_s and
// failures refused).
TEST(MissionConfig, ARecordsConfigFeedsBackAsAConfigurationFile) {
  const WorkspaceGrid truth(10, 8);
  MissionParams params;
  params.planner.lmin = 4;
  params.planner.guidance = "frontier";
  params.planner.solve_time_limit_s = 7.5;
  params.planner.grow_boxes = false;
  params.planner.rho_cluster = 3;
  params.failures = {{1, 2}};
  params.sensor =
      RangeFinderParams{.range = 3, .fov_deg = 180.0, .obstacles = ObstacleSighting::face};
  const MissionRecord first = run_mission(truth, "open", place_robots(truth, 3, 2), params);
  const auto config = nlohmann::json::parse(run_record_to_json(first)).at("config");
  MissionParams again;
  apply_mission_config(config.dump(), "config.json", again);
  EXPECT_EQ(again.planner.lmin, 4);
  EXPECT_EQ(again.planner.guidance, "frontier");
  EXPECT_DOUBLE_EQ(again.planner.solve_time_limit_s, 7.5);
  EXPECT_FALSE(again.planner.grow_boxes);
  EXPECT_EQ(again.planner.rho_cluster, 3);
  EXPECT_EQ(again.failures, params.failures);
  ASSERT_TRUE(again.sensor.has_value());
  EXPECT_EQ(again.sensor->range, 3);
  EXPECT_EQ(again.sensor->obstacles, ObstacleSighting::face);
  const MissionRecord second = run_mission(truth, "open", first.starts, again);
  EXPECT_EQ(second.trajectories, first.trajectories);
}

// Every key of the configuration file (docs/cli.md) reaches the parameter
// it names, each set alone to a value other than its default.
TEST(MissionConfig, EveryKeyReachesItsParameter) {
  struct Key {
    const char* yaml;
    std::function<bool(const MissionParams&)> applied;
  };
  const std::vector<Key> keys{
      {"lmin: 5", [](const MissionParams& p) { return p.planner.lmin == 5; }},
      {"rho_cluster: 7", [](const MissionParams& p) { return p.planner.rho_cluster == 7; }},
      {"rho_active: 2.5", [](const MissionParams& p) { return p.planner.rho_active == 2.5; }},
      {"M: 9", [](const MissionParams& p) { return p.planner.M == 9.0; }},
      {"weights: {U: 0.25, V: 0.75, C: 2}",
       [](const MissionParams& p) {
         return p.planner.weights.unexplored == 0.25 && p.planner.weights.visible == 0.75 &&
                p.planner.weights.covered == 2.0;
       }},
      {"kappa: 0.125", [](const MissionParams& p) { return p.planner.kappa == 0.125; }},
      {"sensor: {range: 2, fov_deg: 270}",
       [](const MissionParams& p) {
         return p.sensor && p.sensor->range == 2 && p.sensor->fov_deg == 270.0;
       }},
      {"sensor: {obstacles: face}",
       [](const MissionParams& p) {
         return p.sensor && p.sensor->obstacles == ObstacleSighting::face && p.sensor->range == 4;
       }},
      {"planner: z3", [](const MissionParams& p) { return p.planner.planner == "z3"; }},
      {"drop_robots: false", [](const MissionParams& p) { return !p.planner.drop_robots; }},
      {"potential_field: false", [](const MissionParams& p) { return !p.planner.potential_field; }},
      {"guidance: frontier",
       [](const MissionParams& p) { return p.planner.guidance == "frontier"; }},
      {"field_strength: 3.5",
       [](const MissionParams& p) { return p.planner.field_strength == 3.5; }},
      {"costs: {move: 0.5, rotate: 0.25, wait: 0.125}",
       [](const MissionParams& p) {
         return p.planner.costs.move == 0.5 && p.planner.costs.rotate == 0.25 &&
                p.planner.costs.wait == 0.125;
       }},
      {"solve_budget: 1234",
       [](const MissionParams& p) { return p.planner.solve_budget == 1234U; }},
      {"fixed_horizon: 4", [](const MissionParams& p) { return p.planner.fixed_horizon == 4; }},
      {"stretch_when_stalled: false",
       [](const MissionParams& p) { return !p.planner.stretch_when_stalled; }},
      {"skip_idle_steps: false", [](const MissionParams& p) { return !p.planner.skip_idle_steps; }},
      {"grow_boxes: false", [](const MissionParams& p) { return !p.planner.grow_boxes; }},
      {"max_cluster_robots: 8",
       [](const MissionParams& p) { return p.planner.max_cluster_robots == 8; }},
      {"solve_time_limit_s: 12.5",
       [](const MissionParams& p) { return p.planner.solve_time_limit_s == 12.5; }},
      {"failures: [{robot: 2, horizon: 9}]",
       [](const MissionParams& p) {
         return p.failures.size() == 1 && p.failures[0].robot == 2 && p.failures[0].horizon == 9;
       }},
  };
  for (const Key& k : keys) {
    SCOPED_TRACE(k.yaml);
    MissionParams params;
    ASSERT_FALSE(k.applied(params)) << "the test's value is the default";
    apply_mission_config(k.yaml, "config.yaml", params);
    EXPECT_TRUE(k.applied(params));
  }
}

TEST(MissionConfig, RejectsUnknownKeysAndBadValuesWithTheirLine) {
  const auto says = [](const std::string& text, const std::string& what) {
    MissionParams p;
    const std::string msg =
        test::error_message<ParseError>([&] { apply_mission_config(text, "c.yaml", p); });
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  };
  says("lmin: 2\nrho: 4\n", "c.yaml:2:1: 'rho': unknown key");
  says("lmin: two\n", "c.yaml:1:7: 'lmin': expected an integer");
  says("weights: {U: 1, X: 2}\n", "'X': unknown key in weights");
  says("planner: cplex\n", "'cplex' is not bnb, z3");
  says("lmin: 0\n", "L_min 0");
  says("kappa: [1\n", "c.yaml:");
  says("drop_robots: maybe\n", "expected true or false");
  says("failures: 3\n", "'failures': expected a list");
  says("failures: [{robot: 1}]\n", "both integers >= 0");
  says("failures: [{robot: 1, horizon: 2, when: 3}]\n", "unknown key in failures[0]");
  says("solve_time_limit_s: soon\n", "'solve_time_limit_s': expected a number");
  says("sensor: {obstacles: edges}\n", "c.yaml:1:21: 'obstacles': 'edges' is not centre or face");
}

}  // namespace
}  // namespace rhocop
