#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/global/guidance.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/mission_config.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/planning/coverage_planner.hpp"
#include "rhocop/sensing/sensor_model.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

// A host program's planner: bnb underneath, counting the solves it is given.
class CountingPlanner final : public CoveragePlanner {
 public:
  explicit CountingPlanner(std::shared_ptr<std::atomic<int>> solves)
      : solves_(std::move(solves)), inner_(make_planner("bnb")) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "test-counting"; }
  [[nodiscard]] PlanResult solve(const ClusterProblem& problem,
                                 const SolveLimits& limits) const override {
    ++*solves_;
    return inner_->solve(problem, limits);
  }

 private:
  std::shared_ptr<std::atomic<int>> solves_;
  std::unique_ptr<CoveragePlanner> inner_;
};

// A host program's guidance: shares underneath, counting its horizons and
// the cluster problems it values.
class CountingGuidance final : public GuidancePolicy {
 public:
  CountingGuidance(std::shared_ptr<std::atomic<int>> horizons,
                   std::shared_ptr<std::atomic<int>> problems)
      : horizons_(std::move(horizons)),
        problems_(std::move(problems)),
        inner_(make_guidance("shares")) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "test-counting"; }
  GuidanceDecision guide(const GuidanceContext& context, GridArray<double>& utility) override {
    ++*horizons_;
    return inner_->guide(context, utility);
  }
  [[nodiscard]] bool sets_terminal_values() const noexcept override {
    return inner_->sets_terminal_values();
  }
  void value_last_states(const GuidanceContext& context, std::span<const int> robots,
                         ClusterProblem& problem) const override {
    ++*problems_;
    inner_->value_last_states(context, robots, problem);
  }

 private:
  std::shared_ptr<std::atomic<int>> horizons_;
  std::shared_ptr<std::atomic<int>> problems_;
  std::unique_ptr<GuidancePolicy> inner_;
};

// A host program's planner with a bug: robot 0 jumps two cells at once
// whenever it can, and the plan claims to be optimal.
class TeleportingPlanner final : public CoveragePlanner {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "test-teleporting"; }
  [[nodiscard]] PlanResult solve(const ClusterProblem& problem,
                                 const SolveLimits& limits) const override {
    PlanResult r = make_planner("bnb")->solve(problem, limits);
    r.plan[0][1].cell.x += 2;
    r.status = PlanStatus::optimal;
    return r;
  }
};

// A host program's planner that finds no plan at all (PlanStatus::infeasible,
// which a problem's all-wait plan makes impossible for a correct planner).
class HopelessPlanner final : public CoveragePlanner {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "test-hopeless"; }
  [[nodiscard]] PlanResult solve(const ClusterProblem& problem,
                                 const SolveLimits& limits) const override {
    static_cast<void>(problem);
    static_cast<void>(limits);
    PlanResult r;
    r.status = PlanStatus::infeasible;
    r.message = "no plan found";
    return r;
  }
};

/// What the counting planner and guidance count, read by the tests.
struct Counts {
  std::shared_ptr<std::atomic<int>> solves = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> horizons = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> problems = std::make_shared<std::atomic<int>>(0);
};

/// Registers the test extensions once for the whole test program (names
/// are never removed); the counting ones' counts.
const Counts& registered() {
  static const Counts counts = [] {
    Counts c;
    register_planner("test-counting",
                     [solves = c.solves] { return std::make_unique<CountingPlanner>(solves); });
    register_guidance("test-counting", [horizons = c.horizons, problems = c.problems] {
      return std::make_unique<CountingGuidance>(horizons, problems);
    });
    register_planner("test-null", [] { return std::unique_ptr<CoveragePlanner>(); });
    register_planner("test-teleporting", [] { return std::make_unique<TeleportingPlanner>(); });
    register_planner("test-hopeless", [] { return std::make_unique<HopelessPlanner>(); });
    return c;
  }();
  return counts;
}

TEST(UserExtensions, ARegisteredPlannerAndGuidanceRunAWholeMissionByName) {
  const Counts& counts = registered();
  const WorkspaceGrid truth = load_movingai_map(test::data_file("maps/movingai/room-32-32-4.map"));
  MissionParams params;
  params.planner.planner = "test-counting";
  params.planner.guidance = "test-counting";
  params.threads = 2;
  *counts.solves = 0;
  *counts.horizons = 0;
  *counts.problems = 0;
  const MissionRecord record = run_mission(truth, "room", place_robots(truth, 6, 2), params);
  EXPECT_TRUE(record.metrics.complete);
  EXPECT_EQ(*counts.horizons, record.metrics.iterations);  // one guide() per horizon
  int clusters = 0;
  for (const HorizonRecord& h : record.horizons) {
    clusters += static_cast<int>(h.clusters.size());
  }
  EXPECT_EQ(*counts.problems, clusters);  // every cluster problem valued
  EXPECT_GE(*counts.solves, clusters);    // and solved by the user's planner
  const std::string json = run_record_to_json(record);
  const auto problems = validate_run_record(json, truth);
  EXPECT_TRUE(problems.empty()) << problems.front();
  const auto config = nlohmann::json::parse(json).at("config");
  EXPECT_EQ(config.at("planner"), "test-counting");
  EXPECT_EQ(config.at("guidance"), "test-counting");
}

TEST(UserExtensions, APlanThatBreaksTheRulesIsNeverExecutedAndSaysError) {
  static_cast<void>(registered());
  const WorkspaceGrid truth = load_movingai_map(test::data_file("maps/movingai/empty-8-8.map"));
  MissionParams params;
  params.planner.planner = "test-teleporting";
  params.max_horizons = 3;
  const MissionRecord record = run_mission(truth, "empty", place_robots(truth, 2, 1), params);
  int errors = 0;
  for (const HorizonRecord& h : record.horizons) {
    for (const ClusterAssignment& c : h.clusters) {
      errors += c.status == PlanStatus::error && c.fell_back ? 1 : 0;
    }
  }
  EXPECT_GT(errors, 0);
  const auto problems = validate_run_record(run_record_to_json(record), truth);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// A cluster whose planner finds no plan waits where it is: the horizon is
// whole and safe, the cluster says infeasible and counts as a fallback, and
// the mission stops for want of progress instead of looping.
TEST(UserExtensions, AClusterWithNoPlanWaitsAndSaysInfeasible) {
  static_cast<void>(registered());
  const WorkspaceGrid truth = load_movingai_map(test::data_file("maps/movingai/empty-8-8.map"));
  MissionParams params;
  params.planner.planner = "test-hopeless";
  params.stall_horizons = 3;
  const std::vector<RobotState> starts = place_robots(truth, 2, 1);
  const MissionRecord record = run_mission(truth, "empty", starts, params);
  ASSERT_FALSE(record.horizons.empty());
  for (const HorizonRecord& h : record.horizons) {
    for (const ClusterAssignment& c : h.clusters) {
      EXPECT_EQ(c.status, PlanStatus::infeasible);
      EXPECT_TRUE(c.fell_back);
    }
    EXPECT_EQ(h.fallbacks, static_cast<int>(h.clusters.size()));
  }
  for (std::size_t r = 0; r < starts.size(); ++r) {
    for (const RobotState& s : record.trajectories[r]) {
      EXPECT_EQ(s.cell, starts[r].cell);
    }
  }
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_THAT(record.stop_reason, testing::HasSubstr("no new cell covered"));
  const auto problems = validate_run_record(run_record_to_json(record), truth);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// The same on the asynchronous schedule, where robots ask for plans one
// by one: every request is answered with waiting, and the stall rule ends
// the mission after `stall_horizons` of them rather than at the horizon
// limit.
TEST(UserExtensions, OnTheAsynchronousScheduleAClusterWithNoPlanStopsTheMissionToo) {
  static_cast<void>(registered());
  const WorkspaceGrid truth = load_movingai_map(test::data_file("maps/movingai/empty-8-8.map"));
  RobotTeam team;
  team.types = {RobotType{}};
  team.types[0].name = "bot";
  for (const RobotState& s : place_robots(truth, 2, 1)) {
    team.robots.push_back({s, 0});
  }
  MissionParams params;
  params.planner.planner = "test-hopeless";
  params.team.emplace(team);
  params.schedule = TeamSchedule::async;
  params.stall_horizons = 3;
  params.max_horizons = 100;
  const MissionRecord record = run_mission(truth, "empty", team.starts(), params);
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_THAT(record.stop_reason, testing::HasSubstr("no new cell covered"));
  EXPECT_GE(record.metrics.iterations, params.stall_horizons);
  EXPECT_LT(record.metrics.iterations, params.max_horizons);
  for (std::size_t r = 0; r < team.robots.size(); ++r) {
    for (const RobotState& s : record.trajectories[r]) {
      EXPECT_EQ(s.cell, team.robots[r].start.cell);
    }
  }
  const auto problems = validate_run_record(run_record_to_json(record), truth);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(UserExtensions, RegisteredNamesAreListedAndAcceptedByConfigurationFiles) {
  static_cast<void>(registered());
  const auto planners = planner_names();
  ASSERT_GE(planners.size(), 3U);
  EXPECT_EQ(planners[0], "bnb");
  EXPECT_EQ(planners[1], "z3");
  EXPECT_NE(std::find(planners.begin(), planners.end(), "test-counting"), planners.end());
  const auto policies = guidance_names();
  EXPECT_NE(std::find(policies.begin(), policies.end(), "test-counting"), policies.end());
  const test::TempDir dir;
  const auto file = dir.write("user.yaml", "planner: test-counting\nguidance: test-counting\n");
  MissionParams params;
  load_mission_config(file, params);
  EXPECT_EQ(params.planner.planner, "test-counting");
  EXPECT_EQ(params.planner.guidance, "test-counting");
  EXPECT_NO_THROW(params.planner.check());
}

template <typename F>
void says(F&& f, const std::string& message) {
  const std::string what = test::error_message<Error>(std::forward<F>(f));
  EXPECT_NE(what.find(message), std::string::npos) << what;
}

TEST(UserExtensions, BadRegistrationsAndUnknownNamesAreClearErrors) {
  static_cast<void>(registered());
  const auto bnb = [] { return make_planner("bnb"); };
  says([&] { register_planner("bnb", bnb); }, "planner 'bnb' is already registered");
  says([&] { register_planner("", bnb); }, "expected 1-64 letters");
  says([&] { register_planner("my planner", bnb); }, "planner name 'my planner'");
  says([&] { register_planner("mine", PlannerFactory{}); }, "no factory given");
  says([] { register_guidance("shares", [] { return make_guidance("paper"); }); },
       "guidance 'shares' is already registered");
  says([] { (void)make_planner("cplex"); }, "unknown planner 'cplex': expected one of bnb, z3");
  says([] { (void)make_guidance("none"); },
       "unknown guidance 'none': expected one of paper, frontier, shares");
  says([] { (void)make_planner("test-null"); },
       "the factory of planner 'test-null' returned nothing");
  GlobalPlannerParams params;
  params.planner = "cplex";
  says([&] { params.check(); }, "planner 'cplex': expected bnb, z3");
}

/// A bumper ring: the robot's own cell and its four neighbours, the truth
/// read directly; `lie` reports a cell two away as well.
class Bumpers final : public SensorModel {
 public:
  explicit Bumpers(bool lie = false, int reach = 1) : lie_(lie), reach_(reach) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "bumpers"; }
  [[nodiscard]] int reach() const noexcept override { return reach_; }
  void observe(const WorkspaceGrid& truth, const RobotState& pose,
               std::vector<CellObservation>& out) const override {
    out.push_back({pose.cell, 0.0});
    for (const Heading h : kHeadings) {
      const Cell c = step(pose.cell, h);
      if (truth.contains(c)) {
        out.push_back({c, truth.is_free(c) ? 0.0 : 1.0});
      }
    }
    if (lie_) {
      out.push_back({{pose.cell.x, pose.cell.y}, 0.0});
      out.push_back({{pose.cell.x + 2, pose.cell.y}, 0.0});
    }
  }

 private:
  bool lie_;
  int reach_;
};

// A mission senses with the caller's sensor: it still covers the map, its
// record names the sensor's reach and passes the validator, and a sensor
// that reports beyond its reach or claims none is refused, named.
TEST(UserSensor, AMissionSensesWithTheCallersSensor) {
  const WorkspaceGrid truth = WorkspaceGrid::from_rows({
      "..........",
      "..@@@.....",
      "......@...",
      "..@...@...",
      "..........",
  });
  MissionParams params;
  params.threads = 1;
  params.sensor_model = std::make_shared<Bumpers>();
  const std::vector<RobotState> starts{{{0, 0}, Heading::south}, {{9, 4}, Heading::north}};
  const MissionRecord record = run_mission(truth, "bumpers", starts, params);
  EXPECT_TRUE(record.metrics.complete);
  EXPECT_EQ(record.sensor.range, 1);
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
  MissionParams ranged_params;
  ranged_params.threads = 1;
  const MissionRecord ranged = run_mission(truth, "ranged", starts, ranged_params);
  EXPECT_NE(run_record_to_json(record), run_record_to_json(ranged));  // it did sense otherwise

  params.sensor_model = std::make_shared<Bumpers>(true);
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(run_mission(truth, "liar", starts, params));
            }).find("sensor 'bumpers' observed"),
            std::string::npos);
  params.sensor_model = std::make_shared<Bumpers>(false, 0);
  EXPECT_NE(test::error_message<Error>([&] {
              static_cast<void>(run_mission(truth, "blind", starts, params));
            }).find("sensor 'bumpers' has a reach of 0"),
            std::string::npos);
}

}  // namespace
}  // namespace rhocop
