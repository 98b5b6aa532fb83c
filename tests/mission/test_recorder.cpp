#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/recorder.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/generators.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

/// `record` with its wall-clock times zeroed, for comparing missions.
MissionRecord without_times(MissionRecord record) {
  record.metrics.planning_time_s = 0.0;
  for (HorizonRecord& h : record.horizons) {
    h.planning_time_s = 0.0;
  }
  return record;
}

/// A loop of the caller's own, as docs/integration.md writes it: plan,
/// execute, sense with its own sensor, report, record.
MissionRecord external_loop(const WorkspaceGrid& truth, const std::vector<RobotState>& starts,
                            const MissionParams& params) {
  MissionRecord header;
  header.mode = params.mode;
  header.motion = params.motion;
  header.seed = params.seed;
  header.map_source = "generated";
  header.planner = params.planner;
  header.sensor = default_range_finder(params.motion);
  header.starts = starts;
  MissionRecorder recorder(truth, header);
  const RangeFinder sensor(header.sensor);
  GlobalView view(truth.width(), truth.height());
  for (const RobotState& s : starts) {
    recorder.merge(view, sense_along(truth, std::span<const RobotState>(&s, 1), sensor));
  }
  GlobalPlanner planner(params.planner, params.motion, params.seed, 1);
  while (!recorder.complete() && recorder.horizons() < params.max_horizons) {
    const HorizonPlan plan = planner.plan(view, recorder.states(), recorder.newly_covered());
    recorder.begin_horizon(plan, 0.0);
    for (const Trajectory& tr : plan.trajectories) {
      recorder.merge(view, sense_along(truth, std::span<const RobotState>(tr), sensor));
    }
    recorder.end_horizon(plan.trajectories);
  }
  return std::move(recorder).finish("complete: every reachable free cell is covered");
}

// run_mission is built from the public recorder: a caller's own loop with
// the same planner and sensor records the same mission, and the record is
// one the validator accepts.
TEST(MissionRecorder, AnExternalLoopRecordsWhatRunMissionRecords) {
  const WorkspaceGrid truth = make_random_workspace({14, 12, 0.15, 5});
  const std::vector<RobotState> starts = place_robots(truth, 3, 2);
  MissionParams params;
  params.seed = 4;
  params.threads = 1;
  const MissionRecord mission = run_mission(truth, "generated", starts, params);
  const MissionRecord mine = external_loop(truth, starts, params);
  ASSERT_TRUE(mission.metrics.complete);
  EXPECT_TRUE(mine.metrics.complete);
  EXPECT_EQ(run_record_to_json(without_times(mine)), run_record_to_json(without_times(mission)));
  EXPECT_TRUE(validate_run_record(run_record_to_json(mine), truth).empty());
  EXPECT_GT(mine.metrics.behaviour.forward_steps, 0);
}

// The record follows what the robots did, not the plan: a robot that held
// still is recorded still, and the next horizon must begin where it is.
TEST(MissionRecorder, RecordsWhatTheRobotsDidAndChecksItFits) {
  const WorkspaceGrid truth = make_random_workspace({10, 10, 0.0, 1});
  const std::vector<RobotState> starts{{{1, 1}, Heading::south}, {{8, 8}, Heading::south}};
  MissionRecord header;
  header.starts = starts;
  header.sensor = default_range_finder(MotionModelKind::turtlebot);
  MissionRecorder recorder(truth, header);
  GlobalView view(10, 10);
  const RangeFinder sensor(header.sensor);
  for (const RobotState& s : starts) {
    recorder.merge(view, sense_along(truth, std::span<const RobotState>(&s, 1), sensor));
  }
  EXPECT_EQ(recorder.newly_covered(), 2);
  EXPECT_EQ(recorder.reachable_free_cells(), 100);
  EXPECT_FALSE(test::error_message<Error>([&] { recorder.end_horizon({}); }).empty());
  GlobalPlanner planner(GlobalPlannerParams{}, MotionModelKind::turtlebot, 1, 1);
  const HorizonPlan plan = planner.plan(view, recorder.states(), recorder.newly_covered());
  recorder.begin_horizon(plan, 0.01);
  EXPECT_EQ(recorder.newly_learnt(), 0U);
  EXPECT_NE(test::error_message<Error>([&] { recorder.begin_horizon(plan, 0.0); }).find("open"),
            std::string::npos);
  std::vector<Trajectory> did = plan.trajectories;
  did[1] = Trajectory(did[1].size(), starts[1]);  // robot 1 never moved
  std::vector<Trajectory> short_one = did;
  short_one[0].pop_back();
  EXPECT_NE(test::error_message<Error>([&] { recorder.end_horizon(short_one); }).find("robot 0"),
            std::string::npos);
  std::vector<Trajectory> elsewhere = did;
  elsewhere[0].front().cell = {5, 5};
  EXPECT_NE(test::error_message<Error>([&] { recorder.end_horizon(elsewhere); }).find("stood at"),
            std::string::npos);
  EXPECT_FALSE(test::error_message<Error>([&] {
                 recorder.end_horizon(std::span<const Trajectory>(did.data(), 1));
               }).empty());
  recorder.merge(view, sense_along(truth, std::span<const RobotState>(did[0]), sensor));
  recorder.end_horizon(did);
  EXPECT_GT(recorder.newly_learnt(), 0U);  // the stall rule's progress
  EXPECT_EQ(recorder.newly_learnt(), recorder.header().horizons.back().discovered.size());
  EXPECT_EQ(recorder.states()[1], starts[1]);
  EXPECT_EQ(recorder.states()[0], plan.trajectories[0].back());
  EXPECT_NE(test::error_message<Error>([&] { recorder.note_known(view); }).find("first horizon"),
            std::string::npos);
  const HorizonPlan next = planner.plan(view, recorder.states(), recorder.newly_covered());
  recorder.begin_horizon(next, 0.02);  // never executed: finish() drops it
  const MissionRecord record = std::move(recorder).finish("stopped by the test");
  ASSERT_EQ(record.horizons.size(), 1U);
  EXPECT_EQ(record.trajectories[1],
            Trajectory(static_cast<std::size_t>(plan.length) + 1, starts[1]));
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_DOUBLE_EQ(record.metrics.planning_time_s, 0.01);
  EXPECT_EQ(record.stop_reason, "stopped by the test");
  EXPECT_TRUE(validate_run_record(run_record_to_json(record), truth).empty());
}

TEST(MissionRecorder, RefusesStartsOffTheFreeCellsNamingTheRobot) {
  WorkspaceGrid truth = make_random_workspace({6, 6, 0.0, 1});
  truth.set({2, 2}, CellState::obstacle);
  MissionRecord header;
  header.starts = {{{0, 0}, Heading::north}, {{2, 2}, Heading::north}};
  EXPECT_NE(test::error_message<Error>([&] { MissionRecorder r(truth, header); }).find("robot 1"),
            std::string::npos);
  header.starts = {};
  EXPECT_FALSE(test::error_message<Error>([&] { MissionRecorder r(truth, header); }).empty());
}

}  // namespace
}  // namespace rhocop
