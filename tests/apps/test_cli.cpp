#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rhocop/core/version.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"
#include "rhocop/render/render.hpp"
#include "test_helpers/cli.hpp"
#include "test_helpers/files.hpp"
#include "test_helpers/png.hpp"

namespace rhocop {
namespace {

using test::data_file;
using test::run_cli;

std::size_t line_count(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Cli, VersionIsTheLibraryVersion) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string(version()) + "\n");
}

TEST(Cli, InfoOnTheDefaultWorkspace) {
  const auto r = run_cli("info");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"width\": 24"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"free_cells\": 262"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"largest_component\": 262"), std::string::npos) << r.out;
}

TEST(Cli, InfoOnDen312d) {
  const auto r = run_cli("info " + data_file("maps/movingai/den312d.map").string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* field :
       {"\"width\": 65", "\"height\": 81", "\"free_cells\": 2445", "\"obstacle_cells\": 2820",
        "\"unknown_cells\": 0", "\"largest_component\": 2445"}) {
    EXPECT_NE(r.out.find(field), std::string::npos) << field << " in " << r.out;
  }
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
}

TEST(Cli, InfoOnWillowWithAndWithoutCoarsening) {
  const std::string yaml = data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml").string();
  const auto fine = run_cli("info " + yaml);
  ASSERT_EQ(fine.status, 0) << fine.err;
  EXPECT_THAT(fine.out, testing::HasSubstr("\"free_cells\": 109207"));
  EXPECT_THAT(fine.out, testing::HasSubstr("\"obstacle_cells\": 544"));
  EXPECT_THAT(fine.out, testing::HasSubstr("\"unknown_cells\": 234377"));
  const auto coarse = run_cli("info " + yaml + " --cell-size 1.0");
  ASSERT_EQ(coarse.status, 0) << coarse.err;
  EXPECT_NE(coarse.out.find("\"width\": 56"), std::string::npos) << coarse.out;
  EXPECT_NE(coarse.out.find("\"height\": 60"), std::string::npos) << coarse.out;
}

TEST(Cli, InfoChecksATeamFileOnTheMapAndDescribesItsTypes) {
  const test::TempDir dir;
  const auto team = dir.write("team.yaml", R"(types:
  fast: {motion: turtlebot, sensor: {range: 3, fov_deg: 120}}
  slow: {motion: turtlebot, durations: {forward: 2}, colour: red}
robots:
  - {x: 1, y: 1, heading: E, type: fast}
  - {x: 2, y: 1, type: slow}
  - {x: 3, y: 1, type: slow}
)");
  const std::string map = data_file("maps/movingai/empty-16-16.map").string();
  const auto r = run_cli("info " + map + " --team " + team.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["team"]["robots"], 3);
  ASSERT_EQ(j["team"]["types"].size(), 2U);
  EXPECT_EQ(j["team"]["types"][0]["sensor"]["range"], 3);
  EXPECT_EQ(j["team"]["types"][1]["robots"], 2);
  EXPECT_EQ(j["team"]["types"][1]["durations"]["forward"], 2);
  EXPECT_THAT(r.err, testing::HasSubstr("line 3: types.slow.colour is not read"));
  // A start on no free cell of the map, and a file that is not a team.
  const auto outside =
      dir.write("outside.yaml", "types: {a: {motion: grid}}\nrobots: [{x: 99, y: 1, type: a}]\n");
  const auto off = run_cli("info " + map + " --team " + outside.string());
  EXPECT_NE(off.status, 0);
  EXPECT_THAT(off.err, testing::HasSubstr("robot 0 starts at (99, 1), outside the 16 x 16 map"));
  const auto bad =
      dir.write("bad.yaml", "types: {a: {motion: grid}}\nrobots: [{x: 1, y: 1, type: b}]\n");
  const auto refused = run_cli("info " + map + " --team " + bad.string());
  EXPECT_NE(refused.status, 0);
  EXPECT_THAT(refused.err, testing::HasSubstr("'b' is not a type of this file"));
  EXPECT_EQ(line_count(refused.err), 1U);
}

TEST(Cli, BadMapsExitOneUnreadableFilesFiveWithOneLineNamingTheProblem) {
  const test::TempDir dir;
  const auto bad_char = dir.write("bad.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n");
  const auto huge = dir.write("huge.map", "type octile\nheight 100000000\nwidth 100000000\nmap\n");
  const auto bad_yaml = dir.write("bad.yaml", "image: [\n");
  const struct {
    std::string args;
    std::string says;
    int status;
  } cases[] = {
      {"info " + bad_char.string(), "bad.map:5:2:", 1},
      {"info " + huge.string(), "limit", 1},
      {"info " + bad_yaml.string(), "bad.yaml:", 1},
      {"info " + (dir.path() / "missing.map").string(), "no such file", 5},
      {"info " + dir.path().string() + "/", "unknown map format", 1},
      {"info " + data_file("maps/movingai/den312d.map").string() + " --cell-size 1",
       "only to a ROS map", 1},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
    EXPECT_EQ(line_count(r.err), 1U) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(Cli, BadUsageExitsTwo) {
  for (const char* args : {"", "info --bogus", "info --cell-size -2 x.yaml",
                           "info --cell-size abc x.yaml", "nosuchcommand", "info a.map b.map"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1U) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

/// The plans of a `rhocop-cluster-plan/1` document for `problem`.
std::vector<Trajectory> plans_of(const std::string& doc, const ClusterProblem& problem) {
  const auto j = nlohmann::json::parse(doc);
  std::vector<Trajectory> plans;
  for (const auto& states : j.at("plans")) {
    Trajectory t;
    for (const auto& s : states) {
      RobotState state{{s.at(0).get<int>(), s.at(1).get<int>()}, Heading::north};
      if (problem.model_kind(plans.size()) == MotionModelKind::turtlebot) {
        state.heading = *parse_heading(s.at(2).get<std::string>());
      }
      t.push_back(state);
    }
    plans.push_back(std::move(t));
  }
  return plans;
}

TEST(CliSolve, BothPlannersSolveTheShippedProblemsAlike) {
  for (const char* name :
       {"two-turtlebots.json", "three-grid-robots.json", "mixed-team-in-ticks.json"}) {
    const auto path = data_file(std::string("problems/") + name);
    const ClusterProblem problem = load_cluster_problem(path);
    double objective = 0.0;
    for (const char* planner : {"bnb", "z3"}) {
      const auto r = run_cli("solve " + path.string() + " --planner " + planner);
      ASSERT_EQ(r.status, 0) << r.err;
      const auto doc = nlohmann::json::parse(r.out);
      EXPECT_EQ(doc.at("format"), "rhocop-cluster-plan/1");
      EXPECT_EQ(doc.at("status"), "optimal");
      EXPECT_EQ(doc.at("planner"), planner);
      EXPECT_GE(doc.at("solve_time_s").get<double>(), 0.0);
      const auto plans = plans_of(r.out, problem);
      const auto problems = check_cluster_plan(problem, plans);
      EXPECT_TRUE(problems.empty()) << problems.front();
      EXPECT_NEAR(doc.at("objective").get<double>(), plan_objective(problem, plans), 1e-9);
      if (std::string(planner) == "bnb") {
        objective = doc.at("objective").get<double>();
      } else {
        EXPECT_NEAR(doc.at("objective").get<double>(), objective, 1e-9) << name;
      }
    }
  }
}

// Six turtlebots at L = 8 in a 10 x 10 box: branch and bound would search
// for minutes unbounded; by default a solve stops at its budget with the
// best plan found, and a budget given is kept to the node.
TEST(CliSolve, EverySolveHasADefaultBudget) {
  const auto path = data_file("problems/six-turtlebots-dense.json");
  const ClusterProblem problem = load_cluster_problem(path);
  for (const auto& [limit, nodes] :
       {std::pair{std::string(), kDefaultSolveBudget},
        std::pair{std::string(" --resource-limit 5000"), std::uint64_t{5000}}}) {
    const auto r = run_cli("solve " + path.string() + limit);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc.at("status"), "feasible") << limit;
    EXPECT_LE(doc.at("statistics").at("nodes").get<std::uint64_t>(), nodes + 1) << limit;
    EXPECT_GT(doc.at("statistics").at("nodes").get<std::uint64_t>(), nodes / 2) << limit;
    EXPECT_TRUE(check_cluster_plan(problem, plans_of(r.out, problem)).empty());
  }
}

TEST(CliSolve, WritesThePlanToAFileWithLimits) {
  const test::TempDir dir;
  const auto out = dir.path() / "plan.json";
  const auto r = run_cli("solve " + data_file("problems/two-turtlebots.json").string() + " --out " +
                         out.string() + " --time-limit 5 --resource-limit 100000");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(nlohmann::json::parse(test::slurp(out)).at("format"), "rhocop-cluster-plan/1");
}

TEST(CliSolve, BadProblemsExitOneUnreadableFilesFiveAndBadUsageTwo) {
  const test::TempDir dir;
  const auto bad = dir.write("bad.json", R"({"format": "rhocop-cluster-problem/1"})");
  const auto syntax = dir.write("syntax.json", "{\n  \"format\": ,\n}");
  for (const auto& [args, says, status] : std::vector<std::tuple<std::string, std::string, int>>{
           {"solve " + bad.string(), "field 'motion_model': is missing", 1},
           {"solve " + syntax.string(), "syntax.json:2:", 1},
           {"solve " + (dir.path() / "none.json").string(), "no such file", 5},
           {"solve " + data_file("problems/two-turtlebots.json").string() + " --out " +
                (dir.path() / "no" / "such" / "dir.json").string(),
            "cannot write", 5}}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, status) << args;
    EXPECT_EQ(line_count(r.err), 1U) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  }
  const std::string problem = data_file("problems/two-turtlebots.json").string();
  for (const std::string& args :
       {std::string("solve"), "solve " + problem + " --planner cplex",
        "solve " + problem + " --time-limit -1", "solve " + problem + " --resource-limit many"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  }
}

TEST(CliRun, DefaultMissionCompletesAndItsRecordValidates) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  const auto r = run_cli("run --quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"iterations", "planning time", "total horizon length",
                           "average path length", "coverage              262 / 262"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << r.out;
  }
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto check = run_cli("validate " + out.string());
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  EXPECT_THAT(check.out, testing::HasSubstr("a correct rhocop-run/1 record"));
}

// A schedule or a planner latency without a team file makes the robots of
// --robots a team of one type, with the mission's sensor; the synchronous
// schedule without a latency keeps the rhocop-run/1 record.
TEST(CliRun, AScheduleWithoutATeamFileRunsTheRobotsAsATeamOfOneType) {
  const test::TempDir dir;
  const std::string map = data_file("maps/movingai/empty-16-16.map").string();
  for (const std::string options : {"--schedule async --sensor-range 2 --fov 60",
                                    "--plan-latency 2 --sensor-range 2 --fov 60"}) {
    SCOPED_TRACE(options);
    const auto out = dir.path() / "one-type.json";
    const auto r = run_cli(
        fmt::format("run --quiet --map {} --robots 3 {} --out {}", map, options, out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, testing::HasSubstr("makespan"));
    const auto check = run_cli("validate " + out.string());
    EXPECT_THAT(check.out, testing::HasSubstr("a correct rhocop-run/2 record")) << check.err;
    const auto record = nlohmann::json::parse(test::slurp(out));
    ASSERT_EQ(record["team"]["types"].size(), 1U);
    EXPECT_EQ(record["team"]["types"][0]["sensor"]["range"], 2);
    EXPECT_EQ(record["robots"].size(), 3U);
  }
  const auto sync_out = dir.path() / "sync.json";
  ASSERT_EQ(
      run_cli("run --quiet --map " + map + " --robots 3 --schedule sync --out " + sync_out.string())
          .status,
      0);
  EXPECT_THAT(run_cli("validate " + sync_out.string()).out,
              testing::HasSubstr("a correct rhocop-run/1 record"));
}

TEST(CliRun, ATeamFileRunsInTicksAndItsRecordValidates) {
  const test::TempDir dir;
  const auto team = dir.write("team.yaml", R"(types:
  fast: {motion: grid}
  slow: {motion: grid, durations: {move: 3}, sensor: {range: 2, fov_deg: 360}}
robots:
  - {x: 1, y: 1, type: fast}
  - {x: 14, y: 1, type: slow}
  - {x: 1, y: 14, type: slow}
)");
  const std::string map = data_file("maps/movingai/empty-16-16.map").string();
  const auto out = dir.path() / "team-run.json";
  const auto r = run_cli("run --quiet --map " + map + " --team " + team.string() +
                         " --plan-latency 1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, testing::HasSubstr("3 robots (grid)"));
  EXPECT_THAT(r.out, testing::HasSubstr("makespan"));
  const auto check = run_cli("validate " + out.string());
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  EXPECT_THAT(check.out, testing::HasSubstr("a correct rhocop-run/2 record"));
  // A team excludes other ways of placing robots, and the team's motion
  // model is the mission's.
  EXPECT_NE(run_cli("run --quiet --team " + team.string() + " --robots 3").status, 0);
  EXPECT_NE(
      run_cli("run --quiet --map " + map + " --team " + team.string() + " --schedule later").status,
      0);
  // On the asynchronous schedule, too.
  const auto async_out = dir.path() / "team-async.json";
  const auto async = run_cli("run --quiet --map " + map + " --team " + team.string() +
                             " --schedule async --plan-latency 1 --out " + async_out.string());
  ASSERT_EQ(async.status, 0) << async.err;
  EXPECT_THAT(run_cli("validate " + async_out.string()).out,
              testing::HasSubstr("a correct rhocop-run/2 record"));
  const auto motion =
      run_cli("run --quiet --map " + map + " --team " + team.string() + " --motion turtlebot");
  EXPECT_NE(motion.status, 0);
  EXPECT_THAT(motion.err, testing::HasSubstr("the team file's robots move by the grid model"));
  // Keys that rhocop does not read (other tools write these files) are
  // named on standard error, and the mission runs.
  const auto extra = dir.write("extra.yaml", test::slurp(team) + "colour: red\n");
  const auto warned = run_cli("run --quiet --map " + map + " --team " + extra.string());
  EXPECT_EQ(warned.status, 0) << warned.err;
  EXPECT_THAT(warned.err, testing::HasSubstr("colour is not read"));
}

TEST(CliRun, ATeamMayMixTurtlebotsAndGridRobots) {
  const test::TempDir dir;
  const auto team = dir.write("mixed.yaml", R"(types:
  tb: {motion: turtlebot}
  rover: {motion: grid}
robots:
  - {x: 1, y: 1, heading: E, type: tb}
  - {x: 14, y: 1, type: rover}
  - {x: 1, y: 14, type: rover}
)");
  const std::string map = data_file("maps/movingai/empty-16-16.map").string();
  const auto out = dir.path() / "mixed-run.json";
  const auto r =
      run_cli("run --quiet --map " + map + " --team " + team.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, testing::HasSubstr("3 robots (mixed)"));
  EXPECT_THAT(r.out, testing::HasSubstr("complete"));
  const auto check = run_cli("validate " + out.string());
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  const auto motion =
      run_cli("run --quiet --map " + map + " --team " + team.string() + " --motion grid");
  EXPECT_NE(motion.status, 0);
  EXPECT_THAT(motion.err, testing::HasSubstr("mixes turtlebots and grid robots"));
}

TEST(CliRun, EveryModeAndModelOnAShippedMap) {
  const test::TempDir dir;
  const std::string map = data_file("maps/movingai/empty-16-16.map").string();
  for (const std::string& args :
       {std::string("--mode rhocop --robots 4"),
        std::string("--mode ideal --robots 4 --motion grid"), std::string("--mode solo"),
        std::string("--mode total --robots 2 --horizon 2"),
        std::string("--preset paper --robots 3 --planner z3"),
        std::string("--robots 5 --lmin 3 --rho-cluster 5 --rho-active 2 --w-unexplored 1 "
                    "--w-visible 0.1 --w-covered 0.1 --kappa 0.3 --M 5 --no-drop "
                    "--guidance paper --sensor-range 3 --fov 120 --threads 1"),
        std::string("--robots 3 --fov 60 --sight-obstacles face")}) {
    const auto out = dir.path() / "run.json";
    const auto r =
        run_cli(fmt::format("run --map {} --quiet --seed 4 --out {} {}", map, out.string(), args));
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    const auto check = run_cli("validate " + out.string() + " --map " + map);
    EXPECT_EQ(check.status, 0) << args << ": " << check.out;
  }
}

TEST(CliRun, CoarsenedRosMapAndItsValidation) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  const std::string yaml = data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml").string();
  const auto r =
      run_cli("run --quiet --map " + yaml + " --cell-size 0.5 --robots 6 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("(113 x 121)"), std::string::npos) << r.out;
  // The record says how the map was coarsened, so validate needs no flag.
  EXPECT_EQ(run_cli("validate " + out.string()).status, 0);
  const auto fine = run_cli("validate " + out.string() + " --map " + yaml);
  EXPECT_EQ(fine.status, 4);
  EXPECT_EQ(line_count(fine.out), 1U) << fine.out;
  EXPECT_NE(fine.out.find("not the map of this record"), std::string::npos) << fine.out;
}

TEST(CliRun, ACoarseningPolicyIsRecordedAndValidationUsesIt) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  const std::string yaml = data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml").string();
  const auto r = run_cli("run --quiet --map " + yaml +
                         " --cell-size 1 --occupied-fraction 0.3 --unknown-pixels free --robots 4 "
                         "--out " +
                         out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(test::slurp(out));
  EXPECT_EQ(doc.at("map").at("unknown_pixels"), "free");
  EXPECT_DOUBLE_EQ(doc.at("map").at("occupied_fraction").get<double>(), 0.3);
  EXPECT_EQ(run_cli("validate " + out.string()).status, 0);
  // The paper's rule gives another map: not the map of this record.
  EXPECT_EQ(run_cli("validate " + out.string() + " --unknown-pixels unknown").status, 4);
  EXPECT_EQ(run_cli("info --occupied-fraction 0.3 " + yaml).status, 1);
  EXPECT_EQ(run_cli("info --occupied-fraction 1 --cell-size 1 " + yaml).status, 2);
}

TEST(CliRun, StartsFileAndConfigFile) {
  const test::TempDir dir;
  const auto starts = dir.write("starts.txt", "# two robots\n1 1 E\n3 1\n");
  const auto config = dir.write("c.yaml", "lmin: 3\nweights: {U: 1.0, V: 0.1, C: 0.1}\n");
  const auto out = dir.path() / "run.json";
  const auto r = run_cli("run --quiet --starts " + starts.string() + " --config " +
                         config.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(test::slurp(out));
  EXPECT_EQ(doc.at("robots").size(), 2U);
  EXPECT_EQ(doc.at("robots")[0].at("start"), nlohmann::json::parse(R"([1, 1, "E"])"));
  EXPECT_EQ(doc.at("robots")[1].at("start"), nlohmann::json::parse(R"([3, 1, "S"])"));
  EXPECT_EQ(doc.at("config").at("lmin"), 3);
}

TEST(CliRun, IncompleteMissionsExitThreeWithTheirRecord) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  const auto r = run_cli("run --quiet --max-horizons 2 --out " + out.string());
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("mission incomplete"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(test::slurp(out)).at("metrics").at("complete"), false);
}

TEST(CliRun, BadInputIsNamedAndBadUsageExitsTwo) {
  const test::TempDir dir;
  const auto on_wall = dir.write("wall.txt", "0 0 N\n");
  const auto shared = dir.write("shared.txt", "1 1\n1 1\n");
  const auto bad_config = dir.write("c.yaml", "lmni: 3\n");
  for (const auto& [args, says, status] : std::vector<std::tuple<std::string, std::string, int>>{
           {"run --starts " + on_wall.string(), "wall.txt:1: start (0, 0) is on an obstacle", 1},
           {"run --starts " + shared.string(), "also the start on line 1", 1},
           {"run --config " + bad_config.string(), "'lmni': unknown key", 1},
           {"run --robots 400", "do not fit", 1},
           {"run --mode solo --robots 2", "solo mode has one robot", 1},
           {"run --map " + (dir.path() / "none.map").string(), "no such file", 5}}) {
    const auto r = run_cli(args + " --quiet");
    EXPECT_EQ(r.status, status) << args << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1U) << args << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
  }
  for (const char* args :
       {"run --mode fast", "run --robots 0", "run --motion car", "run --robots 2 --starts x.txt",
        "run --lmin 0", "run --preset best", "run --kappa -1", "validate"}) {
    EXPECT_EQ(run_cli(args).status, 2) << args;
  }
}

TEST(CliRun, EmptyValuesNumbersOutOfRangeAndUnknownOptionsAreUsageErrors) {
  for (const std::string args :
       {"run --out ''", "run --map ''", "run --starts ''", "run --config ''", "validate ''",
        "bench --suite paper --out ''", "run --seed -1", "run --seed 18446744073709551616",
        "run --seed 1e23", "run --kappa nan", "run --kappa inf", "run --move-cost 1e308",
        "run --rho-active 0", "run --sensor-range 0", "run --sight-obstacles faces",
        "solve x.json --time-limit nan"}) {
    const auto r = run_cli(args + " --quiet");
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1U) << args << ": " << r.err;
    EXPECT_LT(r.err.size(), 200U) << args << ": " << r.err;
  }
  const auto bogus = run_cli("--bogus");
  EXPECT_EQ(bogus.status, 2);
  EXPECT_NE(bogus.err.find("unknown option --bogus"), std::string::npos) << bogus.err;
  EXPECT_EQ(run_cli("run --seed 18446744073709551615 --quiet --max-horizons 1").status, 3);
}

TEST(CliRun, ParametersThatCannotWorkAreRefusedAndNamed) {
  const test::TempDir dir;
  for (const auto& [yaml, says] : std::vector<std::pair<std::string, std::string>>{
           {"field_strength: 0", "field strength 0"},
           {"max_cluster_robots: 1", "largest cluster 1"},
           {"sensor: {range: 0}", "sensor range 0"},
           {"costs: {move: 1.0e308}", "move cost"},
           {"weights: {U: 1.0e300}", "weight w_U"}}) {
    const auto config = dir.write("c.yaml", yaml + "\n");
    const auto r = run_cli("run --quiet --config " + config.string());
    EXPECT_EQ(r.status, 1) << yaml << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << yaml << ": " << r.err;
  }
  const auto narrow = run_cli("run --quiet --motion grid --fov 90");
  EXPECT_EQ(narrow.status, 1) << narrow.err;
  EXPECT_NE(narrow.err.find("on a grid robot"), std::string::npos) << narrow.err;
}

TEST(CliRun, LogsEachHorizonAtInfoToTheLogFileAndIsQuietByDefault) {
  const test::TempDir dir;
  const auto log = dir.path() / "rhocop.log";
  const auto out = dir.path() / "run.json";
  const auto r =
      run_cli("run --quiet --log-level info --log-file " + log.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::string text = test::slurp(log);
  const auto horizons = nlohmann::json::parse(test::slurp(out)).at("horizons").size();
  std::size_t lines = 0;
  for (auto at = text.find("[info] horizon "); at != std::string::npos;
       at = text.find("[info] horizon ", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, horizons) << text;
  const auto quiet = run_cli("run --quiet");
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  EXPECT_EQ(run_cli("run --quiet --log-level loud").status, 2);
  EXPECT_EQ(run_cli("--log-level debug run --quiet --max-horizons 1").status, 3);
  EXPECT_EQ(run_cli("run --quiet --log-file " + (dir.path() / "no" / "x.log").string()).status, 5);
}

TEST(CliValidate, ListsTheProblemsOfABrokenRecord) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  ASSERT_EQ(run_cli("run --quiet --out " + out.string()).status, 0);
  auto doc = nlohmann::json::parse(test::slurp(out));
  doc["metrics"]["iterations"] = 0;
  doc["trajectories"][0][2] = nlohmann::json::parse("[0, 0, \"N\"]");
  const auto broken = dir.write("broken.json", doc.dump());
  const auto r = run_cli("validate " + broken.string());
  EXPECT_EQ(r.status, 4);
  EXPECT_NE(r.out.find("metrics.iterations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not a free cell"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("problem(s) found"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("validate " + (dir.path() / "none.json").string()).status, 5);
  // A record that does not say where its map is needs --map.
  auto nameless = nlohmann::json::parse(test::slurp(out));
  nameless["map"].erase("source");
  const auto unnamed = run_cli("validate " + dir.write("nameless.json", nameless.dump()).string());
  EXPECT_EQ(unnamed.status, 1);
  EXPECT_THAT(unnamed.err, testing::HasSubstr("the record names no map.source; give --map"));
}

}  // namespace
}  // namespace rhocop

namespace rhocop {
namespace {

// Every suite's quick variant, as a smoke test: it completes, writes a
// record per mission that `rhocop validate` accepts, a CSV row per mission
// and a summary; the paper suite prints Table VIII beside its rows.
void check_quick_suite(const std::string& suite) {
  {
    const test::TempDir dir;
    const auto r = run_cli("bench --suite " + suite + " --quick --out " + dir.path().string());
    ASSERT_EQ(r.status, 0) << suite << ": " << r.err << r.out;
    EXPECT_NE(r.err.find("[1/"), std::string::npos) << r.err;
    const std::string summary = test::slurp(dir.path() / "summary.md");
    EXPECT_NE(summary.find("Every mission completed."), std::string::npos) << summary;
    EXPECT_THAT(summary,
                testing::ContainsRegex("s in all, the process at most [1-9][0-9]* MiB resident"));
    const std::string csv = test::slurp(dir.path() / "missions.csv");
    int records = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "records")) {
      ++records;
      const auto check = run_cli("validate " + entry.path().string());
      EXPECT_EQ(check.status, 0) << entry.path() << ": " << check.out << check.err;
    }
    EXPECT_GT(records, 0);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), records + 1) << csv;
    EXPECT_EQ(csv.find("incomplete"), std::string::npos) << csv;
    if (suite == "paper") {
      EXPECT_NE(summary.find("| 98.0 ± 0.5 |"), std::string::npos) << summary;  // SOLO, 16 x 16
    }
    EXPECT_NE(summary.find("## Where the steps went"), std::string::npos) << summary;
    if (suite == "peer") {
      EXPECT_NE(summary.find("peer THL"), std::string::npos) << summary;
      EXPECT_NE(summary.find("THL over the peer's: geometric mean"), std::string::npos) << summary;
      EXPECT_TRUE(std::filesystem::exists(dir.path() / "starts" / "room-32-32-4-rhocop-8.txt"));
    }
  }
}

TEST(CliBench, QuickPaperSuite) {
  check_quick_suite("paper");
}
TEST(CliBench, QuickMapsSuite) {
  check_quick_suite("maps");
}
TEST(CliBench, QuickPeerSuite) {
  check_quick_suite("peer");
}
// 64 robots on 256 x 256: the longest test; the sanitizer presets skip it.
TEST(CliBench, QuickScaleSuite) {
  check_quick_suite("scale");
}

TEST(CliRun, FailuresAndSolveLimitsStillCompleteWithValidRecords) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  const std::string map = data_file("maps/movingai/room-32-32-4.map").string();
  auto r = run_cli("run --quiet --map " + map + " --robots 8 --fail 0@0 --fail 3@5 --fail 6@20 " +
                   "--solve-time-limit 0.000001 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(test::slurp(out));
  EXPECT_EQ(doc.at("horizons").back().at("failed"), nlohmann::json::parse("[0, 3, 6]"));
  EXPECT_EQ(doc.at("config").at("failures").size(), 3U);
  const auto check = run_cli("validate " + out.string());
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  for (const std::string bad :
       {"--fail 3", "--fail x@2", "--fail 1@-2", "--fail 1@2@3", "--fail @"}) {
    r = run_cli(fmt::format("run --quiet --map {} {}", map, bad));
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("ROBOT@HORIZON"), std::string::npos) << r.err;
  }
  r = run_cli("run --quiet --robots 2 --fail 5@1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("robot 5"), std::string::npos) << r.err;
  r = run_cli("run --quiet --solve-time-limit 0");
  EXPECT_EQ(r.status, 2) << r.err;
}

// A record or picture that could not be written is refused before the
// mission runs, not after (issue 16).
TEST(CliRun, OutputsThatCannotBeWrittenAreRefusedBeforeTheMission) {
  const test::TempDir dir;
  const std::string file = dir.write("a-file", "x").string();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--out /nonexistent/dir/x.json", "the folder /nonexistent/dir does not exist"},
      {"--out " + dir.path().string(), "is a folder, not a file"},
      {"--html " + dir.path().string(), "is a folder, not a file"},
      {"--png " + file, "is a file, not a folder"},
      {"--plots " + file, "is a file, not a folder"}};
  for (const auto& [args, says] : cases) {
    const auto r = run_cli("run --quiet --robots 2 " + args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out.find("iterations"), std::string::npos) << "the mission ran: " << r.out;
  }
}

// SIGINT, SIGTERM (timeout, systemd, batch schedulers) and SIGHUP stop the
// mission between horizons; the record so far is written, marked
// interrupted and incomplete, and still valid; the exit status is 128 + the
// signal, as a shell reports it.
TEST(CliRun, AnInterruptedRunWritesTheRecordSoFar) {
  const test::TempDir dir;
  // A mission of several seconds: 16 robots on 384 x 384 free cells.
  std::string text = "type octile\nheight 384\nwidth 384\nmap\n";
  for (int y = 0; y < 384; ++y) {
    text += std::string(384, '.') + "\n";
  }
  const auto map = dir.write("big.map", text);
  for (const auto& [signal, number, status] :
       {std::tuple{"INT", 2, 130}, {"TERM", 15, 143}, {"HUP", 1, 129}}) {
    SCOPED_TRACE(signal);
    const auto out = dir.path() / (std::string(signal) + ".json");
    // The signal goes once rhocop catches it (its SigCgt mask in /proc),
    // as the mission begins, not after a guess at how long the start
    // takes. The name matters: `sh -c` catches SIGINT itself, and so does
    // its forked child until that becomes rhocop; a SIGINT sent then is
    // lost and the mission runs to the end. The wait gives up after 60 s.
    const std::string caught = fmt::format(
        "i=0; until {{ grep -q \"^Name:.rhocop$\" /proc/$pid/status && "
        "[ $(( 0x$(grep SigCgt /proc/$pid/status | cut -f2) & {} )) -ne 0 ]; }} || "
        "[ $i -ge 3000 ]; do i=$((i + 1)); sleep 0.02; done; ",
        1 << (number - 1));
    const std::string command = std::string("'") + RHOCOP_CLI_PATH + "' run --quiet --map " +
                                map.string() + " --robots 16 --out " + out.string() +
                                " >/dev/null 2>&1 & pid=$!; " + caught + "kill -" + signal +
                                " $pid; wait $pid";
    const int raw = std::system(("sh -c '" + command + "'").c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), status);
    const auto doc = nlohmann::json::parse(test::slurp(out));
    EXPECT_EQ(doc.at("interrupted"), true);
    EXPECT_EQ(doc.at("metrics").at("complete"), false);
    // (a sanitizer build may not have finished a horizon by then: the
    // record may hold none, and is still a valid record)
    const auto check = run_cli("validate " + out.string() + " --map " + map.string());
    EXPECT_EQ(check.status, 0) << check.out << check.err;
  }
}

// An interrupted bench still writes its CSV and summary: the missions
// done, the one running (incomplete), and those not run, each a line.
TEST(CliBench, AnInterruptedBenchWritesWhatItHas) {
  const test::TempDir dir;
  // The signal goes once the first mission's progress line is out.
  const auto progress = dir.path() / "progress.err";
  const std::string command = std::string("'") + RHOCOP_CLI_PATH +
                              "' bench --suite paper --seeds 3 --out " + dir.path().string() +
                              " >/dev/null 2>" + progress.string() +
                              " & pid=$!; until grep -q elapsed " + progress.string() +
                              "; do sleep 0.05; done; kill -TERM $pid; wait $pid";
  const int raw = std::system(("sh -c '" + command + "'").c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 143);
  const std::string csv = test::slurp(dir.path() / "missions.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 34 * 3 + 1) << csv;
  EXPECT_THAT(csv, testing::HasSubstr("not run: the bench was interrupted"));
  EXPECT_NE(csv.find(",complete,"), std::string::npos) << "nothing finished";
  const std::string summary = test::slurp(dir.path() / "summary.md");
  EXPECT_THAT(summary, testing::HasSubstr("not run: the bench was interrupted"));
}

TEST(CliBench, ARerunClearsWhatTheLastOneWroteAndABusyFolderIsRefused) {
  const test::TempDir dir;
  const std::string out = " --quiet --out " + dir.path().string();
  const auto mine = dir.write("notes.txt", "the user's own file\n");
  ASSERT_EQ(run_cli("bench --suite paper --quick --filter solo" + out).status, 0);
  ASSERT_EQ(run_cli("bench --suite paper --quick --filter ideal-4" + out).status, 0);
  std::vector<std::string> records;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "records")) {
    records.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(records, std::vector<std::string>{"empty-16-16-ideal-4-s1.json"});
  EXPECT_TRUE(std::filesystem::exists(mine));

  const int fd = ::open((dir.path() / ".rhocop-bench.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto busy = run_cli("bench --suite paper --quick --filter solo" + out);
  ::close(fd);
  EXPECT_EQ(busy.status, 1);
  EXPECT_NE(busy.err.find("another rhocop bench"), std::string::npos) << busy.err;
  EXPECT_THAT(test::slurp(dir.path() / "missions.csv"), testing::Not(testing::HasSubstr("solo")));
}

// A bench's summary without what depends on the machine's speed: the
// line saying how it ran, and every cell of a column of times.
std::string without_timings(const std::string& markdown) {
  std::istringstream in(markdown);
  std::string line;
  std::string out;
  std::vector<bool> timed;
  while (std::getline(in, line)) {
    if (line.find("seed(s) per row") != std::string::npos) {
      continue;
    }
    if (line.rfind("| row |", 0) == 0) {
      timed.clear();
      std::istringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, '|')) {
        timed.push_back(cell.find(" s") != std::string::npos ||
                        cell.find("ms") != std::string::npos ||
                        cell.find("planning") != std::string::npos);
      }
    } else if (line.rfind("| ", 0) == 0) {
      std::istringstream cells(line);
      std::string cell;
      std::string kept;
      for (std::size_t i = 0; std::getline(cells, cell, '|'); ++i) {
        kept += (i < timed.size() && timed[i] ? std::string(" t ") : cell) + "|";
      }
      line = kept;
    }
    out += line + "\n";
  }
  return out;
}

// missions.csv without its columns of times and with each record named by
// its file alone.
std::string csv_without_timings(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::string out;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      fields.push_back(cell);
    }
    if (header.empty()) {
      header = fields;
    }
    for (std::size_t i = 0; i < fields.size() && i < header.size(); ++i) {
      if (header[i].find("time") != std::string::npos ||
          header[i].find("planning") != std::string::npos) {
        out += 't';
      } else if (header[i] == "record") {
        out += std::filesystem::path(fields[i]).filename().string();
      } else {
        out += fields[i];
      }
      out += ',';
    }
    out += "\n";
  }
  return out;
}

TEST(CliBench, AListRunByGnuParallelCollectsToWhatOneProcessWrites) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps.sh installs it)";
  }
  const test::TempDir dir;
  const auto jobs = dir.path() / "jobs";
  const auto whole = dir.path() / "whole";
  const std::string bench = "bench --suite maps --seeds 2 --filter empty-16";
  const auto list = run_cli(bench + " --list --out " + jobs.string());
  ASSERT_EQ(list.status, 0) << list.err;
  const auto lines = std::count(list.out.begin(), list.out.end(), '\n');
  EXPECT_EQ(lines, 4);  // two rows, two seeds
  const auto commands = dir.write("commands.txt", list.out);
  const int ran = std::system(
      ("parallel --jobs 2 --halt now,fail=1 < '" + commands.string() + "' >/dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(ran) && WEXITSTATUS(ran) == 0) << list.out;
  EXPECT_FALSE(std::filesystem::exists(jobs / "summary.md"));

  const auto collected = run_cli("bench --collect " + jobs.string());
  ASSERT_EQ(collected.status, 0) << collected.err;
  ASSERT_EQ(run_cli(bench + " --quiet --out " + whole.string()).status, 0);
  const std::string apart = test::slurp(jobs / "summary.md");
  const std::string one = test::slurp(whole / "summary.md");
  EXPECT_THAT(apart, testing::HasSubstr("each mission a job of its own"));
  EXPECT_THAT(apart, testing::HasSubstr(
                         "Run again with `rhocop bench --suite maps --seeds 2 --filter empty-16`"));
  EXPECT_EQ(without_timings(apart), without_timings(one));
  EXPECT_NE(without_timings(apart).find("| t |"), std::string::npos) << "no time masked";
  EXPECT_EQ(csv_without_timings(test::slurp(jobs / "missions.csv")),
            csv_without_timings(test::slurp(whole / "missions.csv")));
  for (const auto& entry : std::filesystem::directory_iterator(jobs / "records")) {
    const auto check = run_cli("validate " + entry.path().string());
    EXPECT_EQ(check.status, 0) << entry.path() << ": " << check.out << check.err;
  }
  // The one-process folder collects too, into a folder of its own.
  const auto again =
      run_cli("bench --collect " + whole.string() + " --out " + (dir.path() / "again").string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(test::slurp(dir.path() / "again" / "missions.csv"),
            test::slurp(whole / "missions.csv"));
}

TEST(CliBench, JobsAndCollectingRefuseWhatDoesNotFit) {
  const test::TempDir dir;
  const auto jobs = dir.path() / "jobs";
  const std::string bench = "bench --suite paper --quick --filter solo --out " + jobs.string();
  auto r = run_cli(bench + " --job 2");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, testing::HasSubstr("--job 2: this bench has jobs 1 to 1"));
  r = run_cli(bench + " --job 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, testing::HasSubstr("job 1 of 1: "));
  r = run_cli("bench --suite maps --quick --out " + jobs.string() + " --job 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, testing::HasSubstr("holds the jobs of another bench"));

  const auto other = dir.path() / "other";
  ASSERT_EQ(run_cli("bench --suite maps --quick --out " + other.string() + " --list").status, 0);
  r = run_cli("bench --collect " + other.string());
  EXPECT_EQ(r.status, 3);  // listed, never run
  EXPECT_THAT(test::slurp(other / "summary.md"), testing::HasSubstr("has not run"));
  r = run_cli("bench --collect " + jobs.string() + " " + other.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, testing::HasSubstr("hold the missions of different benches"));
  r = run_cli("bench --collect " + dir.path().string());
  EXPECT_EQ(r.status, 5);
  EXPECT_THAT(r.err, testing::HasSubstr("no bench.json"));
  for (const std::string& args :
       {"bench --out " + jobs.string(), bench + " --list --job 1",
        "bench --collect " + jobs.string() + " --job 1", bench + " --job 0"}) {
    r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  }
}

TEST(CliBench, FreshSeedsAreNamedInTheRecordsTheSummaryAndTheManifest) {
  const test::TempDir dir;
  const auto fresh = dir.path() / "fresh";
  const std::string bench = "bench --suite paper --quick --filter solo";
  auto r = run_cli(bench + " --first-seed 7 --quiet --out " + fresh.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, testing::HasSubstr("1 seed(s) per row (7..7)"));
  EXPECT_THAT(
      r.out, testing::HasSubstr("Run again with `rhocop bench --suite paper --quick --first-seed 7 "
                                "--filter solo`"));
  ASSERT_EQ(std::distance(std::filesystem::directory_iterator(fresh / "records"),
                          std::filesystem::directory_iterator()),
            1);
  const auto record = std::filesystem::directory_iterator(fresh / "records")->path();
  EXPECT_THAT(record.filename().string(), testing::EndsWith("-s7.json"));
  EXPECT_EQ(nlohmann::json::parse(test::slurp(record)).at("seed"), 7);
  EXPECT_EQ(nlohmann::json::parse(test::slurp(fresh / "bench.json")).at("first_seed"), 7);

  // Seeds from 1 are another bench; a manifest from before --first-seed
  // (no "first_seed") is one of seeds from 1.
  const auto usual = dir.path() / "usual";
  ASSERT_EQ(run_cli(bench + " --job 1 --out " + usual.string()).status, 0);
  r = run_cli("bench --collect " + fresh.string() + " " + usual.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, testing::HasSubstr("hold the missions of different benches"));
  auto manifest = nlohmann::json::parse(test::slurp(usual / "bench.json"));
  manifest.erase("first_seed");
  dir.write("usual/bench.json", manifest.dump());
  r = run_cli("bench --collect " + usual.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, testing::HasSubstr("1 seed(s) per row (1..1)"));
  manifest["first_seed"] = 0;
  dir.write("usual/bench.json", manifest.dump());
  r = run_cli("bench --collect " + usual.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, testing::HasSubstr("seeds 1 from 0: a bench has 1 to 1000 seeds"));
  r = run_cli(bench + " --first-seed 0 --out " + fresh.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, testing::HasSubstr("--first-seed"));
}

TEST(CliRun, ARecordNamesItsMapFromItsOwnFolder) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps");
  std::filesystem::create_directories(dir.path() / "runs");
  std::filesystem::copy_file(data_file("maps/movingai/empty-8-8.map"),
                             dir.path() / "maps" / "m.map");
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const auto r = run_cli("run --quiet --robots 2 --map maps/m.map --out runs/run.json");
  std::filesystem::current_path(here);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(test::slurp(dir.path() / "runs" / "run.json"));
  EXPECT_EQ(doc.at("map").at("source"), "../maps/m.map");
  const auto check = run_cli("validate " + (dir.path() / "runs" / "run.json").string());
  EXPECT_EQ(check.status, 0) << check.out << check.err;
}

TEST(CliBench, BadOptionsAreNamed) {
  const test::TempDir dir;
  const std::string out = " --out " + dir.path().string();
  auto r = run_cli("bench --suite paper --filter nothing-matches" + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nothing-matches"), std::string::npos) << r.err;
  for (const std::string args : {"bench", "bench --suite table8", "bench --suite paper --seeds 0",
                                 "bench --suite paper --jobs 0"}) {
    r = run_cli(args + out);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  }
  r = run_cli("bench --suite maps --quick --out /proc/no-such-folder");
  EXPECT_EQ(r.status, 5);
  EXPECT_NE(r.err.find("/proc/no-such-folder"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rhocop

namespace rhocop {
namespace {

TEST(CliRender, FramesPlotsAndAReplayFromARecord) {
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  ASSERT_EQ(run_cli("run --quiet --robots 4 --out " + out.string()).status, 0);
  const auto d = dir.path().string();
  const auto r = run_cli("render " + out.string() + " --png " + d + "/png --svg " + d +
                         "/svg --every 10 --plots " + d + "/plots --html " + d + "/replay.html");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto horizons = nlohmann::json::parse(test::slurp(out)).at("horizons").size();
  int frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "png")) {
    ++frames;
    EXPECT_EQ(e.path().extension(), ".png");
  }
  EXPECT_EQ(frames, static_cast<int>(horizons / 10 + (horizons % 10 == 0 ? 1 : 2)));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "plots" / "robots.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "replay.html"));
  // run draws too, and bad requests are named.
  EXPECT_EQ(run_cli("run --quiet --robots 2 --png " + d + "/run-png --every 1000").status, 0);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "run-png" / "frame-00000.png"));
  auto bad = run_cli("render " + out.string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("nothing to render"), std::string::npos) << bad.err;
  const auto broken = dir.write("broken.json", "{\"format\": \"rhocop-run/1\"}");
  bad = run_cli("render " + broken.string() + " --map " +
                data_file("maps/movingai/empty-8-8.map").string() + " --html " + d + "/x.html");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("not a correct record"), std::string::npos) << bad.err;
}

// The replay page in headless Chromium, stepped to its last frame: the
// screenshot shows every covered cell covered, the robots where the record
// ends them.
TEST(CliRender, TheReplayPageShowsTheFinalCoverageInChromium) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  }
  const test::TempDir dir;
  const auto out = dir.path() / "run.json";
  const auto html = dir.path() / "replay.html";
  ASSERT_EQ(
      run_cli("run --quiet --robots 4 --seed 5 --out " + out.string() + " --html " + html.string())
          .status,
      0);
  const auto shot = dir.path() / "shot.png";
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--hide-scrollbars --force-device-scale-factor=1 --window-size=1000,800 --user-data-dir='" +
      (dir.path() / "profile").string() + "' --screenshot='" + shot.string() + "' 'file://" +
      html.string() + "#frame=last' >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0)
      << "chromium failed (scripts/install-deps.sh installs it)";
  const test::Png png(shot);
  const auto doc = nlohmann::json::parse(test::slurp(out));
  const int width = doc.at("map").at("width").get<int>();
  const int height = doc.at("map").at("height").get<int>();
  const int px = std::max(2, std::min(24, 900 / std::max(width, height)));  // as the page does
  std::set<std::pair<int, int>> robots;
  for (const auto& tr : doc.at("trajectories")) {
    const int x = tr.back().at(0).get<int>();
    const int y = tr.back().at(1).get<int>();
    robots.insert({x, y});
    // Behind the heading arrow, inside the robot's disc.
    const std::string h = tr.back().at(2).get<std::string>();
    const int dx = h == "E" ? -1 : h == "W" ? 1 : 0;
    const int dy = h == "S" ? -1 : h == "N" ? 1 : 0;
    EXPECT_EQ(png.rgb(x * px + px / 2 + dx * px * 3 / 10, y * px + px / 2 + dy * px * 3 / 10),
              palette::kActive)
        << "robot at " << x << "," << y;
  }
  std::set<std::pair<int, int>> covered;
  for (const auto& tr : doc.at("trajectories")) {
    for (const auto& s : tr) {
      covered.insert({s.at(0).get<int>(), s.at(1).get<int>()});
    }
  }
  ASSERT_EQ(static_cast<std::int64_t>(covered.size()),
            doc.at("metrics").at("covered_cells").get<std::int64_t>());
  int shown = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint32_t pixel = png.rgb(x * px + px / 2, y * px + px / 2);
      if (robots.contains({x, y})) {
        continue;
      }
      if (covered.contains({x, y})) {
        shown += pixel == palette::kCovered ? 1 : 0;
      } else {
        EXPECT_NE(pixel, palette::kCovered) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(shown + static_cast<int>(robots.size()), static_cast<int>(covered.size()));
}

}  // namespace
}  // namespace rhocop
