#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/experiments/bench_report.hpp"
#include "rhocop/experiments/bench_runner.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

SuiteRow row(std::string map, MissionMode mode, int robots) {
  SuiteRow r;
  r.id = map + "-" + std::string(mission_mode_name(mode)) + "-" + std::to_string(robots);
  r.map = std::move(map);
  r.mode = mode;
  r.robots = robots;
  return r;
}

BenchOptions small_bench(const std::filesystem::path& out) {
  BenchOptions o;
  o.rows = {row("empty-8-8", MissionMode::rhocop, 2), row("room-32-32-4", MissionMode::rhocop, 4),
            row("empty-6-5", MissionMode::solo, 1)};
  o.seeds = 2;
  o.threads = 1;
  o.out_dir = out;
  o.map_dirs = {test::data_file("maps")};
  return o;
}

TEST(RunBench, EveryRowAndSeedInOrderWithRecordsThatValidate) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  std::vector<BenchProgress> seen;
  std::mutex m;
  o.on_progress = [&](const BenchProgress& p) {
    const std::scoped_lock lock(m);
    seen.push_back(p);
  };
  const auto missions = run_bench(o);
  ASSERT_EQ(missions.size(), 6U);
  for (std::size_t k = 0; k < missions.size(); ++k) {
    const BenchMission& b = missions[k];
    EXPECT_EQ(b.row, k / 2);
    EXPECT_EQ(b.seed, k % 2 + 1);
    ASSERT_TRUE(b.succeeded()) << b.stop_reason;
    const WorkspaceGrid truth =
        load_movingai_map(dir.path() / "maps" / (o.rows[b.row].map + ".map"));
    EXPECT_EQ(b.free_cells, truth.count(CellState::free));
    const auto problems = validate_run_record(read_file(b.record), truth);
    EXPECT_TRUE(problems.empty()) << b.record << ": " << problems.front();
    EXPECT_GE(b.max_horizon_planning_s, 0.0);
  }
  ASSERT_EQ(seen.size(), 6U);
  EXPECT_EQ(seen.back().done, 6);
  EXPECT_EQ(seen.back().total, 6);
  EXPECT_EQ(seen.back().failed, 0);
}

TEST(RunBench, JobsChangeNeitherTheOrderNorTheMissions) {
  const test::TempDir one_dir;
  const test::TempDir two_dir;
  BenchOptions one = small_bench(one_dir.path());
  BenchOptions two = small_bench(two_dir.path());
  two.jobs = 3;
  const auto a = run_bench(one);
  const auto b = run_bench(two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_TRUE(a[k].metrics && b[k].metrics);
    EXPECT_EQ(a[k].metrics->total_horizon_length, b[k].metrics->total_horizon_length);
    EXPECT_EQ(a[k].metrics->total_path_length, b[k].metrics->total_path_length);
    EXPECT_EQ(a[k].metrics->iterations, b[k].metrics->iterations);
  }
}

TEST(RunBench, AMissionThatThrowsIsReportedAndTheOthersRun) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  o.rows.push_back(row("empty-3-3", MissionMode::rhocop, 10));  // 10 robots on 9 cells
  const auto missions = run_bench(o);
  ASSERT_EQ(missions.size(), 8U);
  EXPECT_TRUE(std::all_of(missions.begin(), missions.begin() + 6,
                          [](const BenchMission& b) { return b.succeeded(); }));
  EXPECT_FALSE(missions[6].succeeded());
  EXPECT_FALSE(missions[6].metrics.has_value());
  EXPECT_FALSE(missions[6].stop_reason.empty());
  const auto summaries = summarize_bench(o.rows, missions);
  EXPECT_EQ(summaries[3].failures, 2);
  EXPECT_EQ(summaries[3].runs, 0);
  BenchContext context;
  context.suite = "test";
  const std::string md = bench_markdown(context, o.rows, summaries, missions);
  EXPECT_THAT(md, testing::HasSubstr("## Failed missions"));
  EXPECT_NE(md.find(o.rows[3].id + " seed 2"), std::string::npos) << md;
  const std::string csv = bench_csv(o.rows, missions);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_THAT(csv, testing::HasSubstr(",error,"));
}

TEST(RunBench, AMissingMapStopsItBeforeAnyMissionRuns) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  o.rows.push_back(row("no-such-map", MissionMode::rhocop, 2));
  int missions_run = 0;
  o.on_progress = [&](const BenchProgress&) { ++missions_run; };
  const std::string message = test::error_message<Error>([&] { (void)run_bench(o); });
  EXPECT_NE(message.find("no-such-map"), std::string::npos) << message;
  EXPECT_EQ(missions_run, 0);
}

TEST(RunBench, RefusesImpossibleOptions) {
  const test::TempDir dir;
  const std::vector<std::pair<std::function<void(BenchOptions&)>, std::string>> refused{
      {[](BenchOptions& o) { o.rows.clear(); }, "no missions to run"},
      {[](BenchOptions& o) { o.seeds = 0; }, "seeds must be 1 to 1000, got 0"},
      {[](BenchOptions& o) { o.first_seed = 0; }, "the first seed must be 1 to 1000000000, got 0"},
      {[](BenchOptions& o) { o.first_seed = kMaxFirstSeed + 1; },
       "the first seed must be 1 to 1000000000, got 1000000001"},
      {[](BenchOptions& o) { o.jobs = 0; }, "jobs must be 1 to 256, got 0"},
      {[](BenchOptions& o) { o.threads = -1; }, "threads must be 0 (every core) to 1024, got -1"},
      {[](BenchOptions& o) { o.out_dir.clear(); }, "needs an output folder"},
      {[](BenchOptions& o) { o.base.planner.lmin = 0; }, "L_min 0: must be in 1..64"}};
  for (const auto& [change, says] : refused) {
    BenchOptions o = small_bench(dir.path());
    change(o);
    EXPECT_THAT(test::error_message<Error>([&] { (void)run_bench(o); }), testing::HasSubstr(says));
  }
}

// Two metrics the same in everything a bench reports but time.
void expect_same_outcome(const BenchMission& a, const BenchMission& b) {
  EXPECT_EQ(a.row, b.row);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.free_cells, b.free_cells);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
  ASSERT_EQ(a.metrics.has_value(), b.metrics.has_value());
  if (!a.metrics) {
    return;
  }
  const MissionMetrics& x = *a.metrics;
  const MissionMetrics& y = *b.metrics;
  EXPECT_EQ(x.iterations, y.iterations);
  EXPECT_EQ(x.total_horizon_length, y.total_horizon_length);
  EXPECT_DOUBLE_EQ(x.avg_path_length, y.avg_path_length);
  EXPECT_EQ(x.total_path_length, y.total_path_length);
  EXPECT_EQ(x.covered_cells, y.covered_cells);
  EXPECT_EQ(x.reachable_free_cells, y.reachable_free_cells);
  EXPECT_DOUBLE_EQ(x.coverage_ratio, y.coverage_ratio);
  EXPECT_EQ(x.complete, y.complete);
  EXPECT_EQ(x.behaviour.wait_steps, y.behaviour.wait_steps);
  EXPECT_EQ(x.behaviour.rotate_steps, y.behaviour.rotate_steps);
  EXPECT_EQ(x.behaviour.forward_steps, y.behaviour.forward_steps);
  EXPECT_EQ(x.behaviour.forward_onto_covered, y.behaviour.forward_onto_covered);
  EXPECT_EQ(x.behaviour.horizons_without_gain, y.behaviour.horizons_without_gain);
  EXPECT_EQ(x.behaviour.dropped_robots, y.behaviour.dropped_robots);
  EXPECT_EQ(x.behaviour.dropped_robot_steps, y.behaviour.dropped_robot_steps);
}

TEST(BenchJobs, AreTheMissionsOfRunBenchInItsOrder) {
  const test::TempDir dir;
  const BenchOptions o = small_bench(dir.path());
  ASSERT_EQ(bench_job_count(o), 6U);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(bench_job(o, k).row, k / 2);
    EXPECT_EQ(bench_job(o, k).seed, k % 2 + 1);
  }
  EXPECT_EQ(bench_job_name(o.rows[1], 2), "room-32-32-4-rhocop-4-s2");
  EXPECT_THAT(test::error_message<Error>([&] { (void)bench_job(o, 6); }),
              testing::HasSubstr("job 7 of a bench of 6 missions"));
}

TEST(BenchJobs, FreshSeedsFollowTheFirstSeed) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  o.first_seed = 13;
  ASSERT_EQ(bench_job_count(o), 6U);  // as many missions as from seed 1
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(bench_job(o, k).row, k / 2);
    EXPECT_EQ(bench_job(o, k).seed, k % 2 + 13);
  }
  // A mission of seed 13 is the mission of seed 13, whichever bench runs it.
  o.rows.resize(1);
  const BenchMission fresh = run_bench_job(o, 0);
  ASSERT_TRUE(fresh.succeeded()) << fresh.stop_reason;
  EXPECT_EQ(fresh.record.filename(), "empty-8-8-rhocop-2-s13.json");
  const test::TempDir other;
  BenchOptions from_one = small_bench(other.path());
  from_one.rows.resize(1);
  from_one.seeds = 13;
  expect_same_outcome(fresh, run_bench_job(from_one, 12));
}

TEST(BenchJobs, RunApartInTwoFoldersAndCollectedGiveWhatOneProcessDoes) {
  const test::TempDir whole_dir;
  const test::TempDir odd_dir;
  const test::TempDir even_dir;
  const auto whole = run_bench(small_bench(whole_dir.path()));
  BenchOptions odd = small_bench(odd_dir.path());
  BenchOptions even = small_bench(even_dir.path());
  for (std::size_t k = 0; k < bench_job_count(odd); ++k) {
    const BenchMission m = run_bench_job(k % 2 == 0 ? even : odd, k);
    ASSERT_TRUE(m.succeeded()) << m.stop_reason;
  }
  // Each job wrote only its own record, job file, map and starts.
  EXPECT_FALSE(std::filesystem::exists(odd_dir.path() / "records" / "empty-8-8-rhocop-2-s1.json"));
  EXPECT_FALSE(std::filesystem::exists(odd_dir.path() / "summary.md"));
  const std::vector<std::filesystem::path> folders{even_dir.path(), odd_dir.path()};
  const auto collected = collect_bench(small_bench(whole_dir.path()), folders);
  ASSERT_EQ(collected.size(), whole.size());
  for (std::size_t k = 0; k < whole.size(); ++k) {
    SCOPED_TRACE(k);
    expect_same_outcome(collected[k], whole[k]);
    EXPECT_GT(collected[k].wall_time_s, 0.0);
    EXPECT_GT(collected[k].max_horizon_planning_s, 0.0);
    EXPECT_EQ(collected[k].record.parent_path().parent_path(), folders[k % 2]);
  }
  // A whole run's folder collects to the same.
  const std::vector<std::filesystem::path> itself{whole_dir.path()};
  const auto again = collect_bench(small_bench(whole_dir.path()), itself);
  for (std::size_t k = 0; k < whole.size(); ++k) {
    expect_same_outcome(again[k], whole[k]);
    EXPECT_DOUBLE_EQ(again[k].wall_time_s, whole[k].wall_time_s);
  }
}

TEST(BenchJobs, CollectingNamesWhatIsMissingTwiceOrBroken) {
  const test::TempDir dir;
  const test::TempDir other;
  BenchOptions o = small_bench(dir.path());
  ASSERT_TRUE(run_bench_job(o, 1).succeeded());
  const std::vector<std::filesystem::path> one{dir.path()};
  const auto missions = collect_bench(o, one);
  ASSERT_EQ(missions.size(), 6U);
  EXPECT_TRUE(missions[1].succeeded());
  EXPECT_FALSE(missions[0].succeeded());
  EXPECT_THAT(missions[0].stop_reason,
              testing::HasSubstr("no record: job 1 (empty-8-8-rhocop-2-s1) has not run"));

  BenchOptions twin = small_bench(other.path());
  ASSERT_TRUE(run_bench_job(twin, 1).succeeded());
  const std::vector<std::filesystem::path> both{dir.path(), other.path()};
  EXPECT_THAT(test::error_message<Error>([&] { (void)collect_bench(o, both); }),
              testing::HasSubstr("mission empty-8-8-rhocop-2-s2 is in both"));

  write_file(dir.path() / "records" / "empty-8-8-rhocop-2-s2.json", "{\"metrics\": {}}");
  EXPECT_THAT(test::error_message<ParseError>([&] { (void)collect_bench(o, one); }),
              testing::HasSubstr("not a rhocop-run record a bench wrote"));
}

TEST(BenchJobs, AMissionThatThrowsLeavesItsErrorInItsJobFile) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  o.rows.push_back(row("empty-3-3", MissionMode::rhocop, 10));  // 10 robots on 9 cells
  const BenchMission m = run_bench_job(o, 6);
  ASSERT_FALSE(m.succeeded());
  const std::vector<std::filesystem::path> one{dir.path()};
  const auto collected = collect_bench(o, one);
  EXPECT_FALSE(collected[6].metrics.has_value());
  EXPECT_EQ(collected[6].stop_reason, m.stop_reason);
  EXPECT_THAT(m.stop_reason, testing::HasSubstr("10 robots"));
}

TEST(BenchReport, StatsAndFloor) {
  const std::vector<double> values{2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0};
  const SampleStat s = sample_stat(values);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.std, 2.138, 1e-3);
  EXPECT_DOUBLE_EQ(sample_stat(std::vector<double>{3.0}).std, 0.0);
  EXPECT_DOUBLE_EQ(sample_stat(std::vector<double>{}).mean, 0.0);
  EXPECT_DOUBLE_EQ(coverage_floor(1024, 8), 127.0);
  EXPECT_DOUBLE_EQ(coverage_floor(5, 8), 0.0);
  EXPECT_DOUBLE_EQ(coverage_floor(5, 0), 0.0);
}

// A row's statistics are over its completed missions (mean and sample
// standard deviation), coverage over every mission that ran, the floor
// multiple against (free - robots) / robots, planning per horizon in ms
// and the slowest horizon over the completed missions.
TEST(BenchReport, ARowsStatisticsAreOverItsCompletedMissions) {
  const std::vector<SuiteRow> rows{row("empty-6-6", MissionMode::rhocop, 2)};
  std::vector<BenchMission> missions;
  for (const int thl : {10, 20, 30, 100}) {
    BenchMission m;
    m.row = 0;
    m.seed = static_cast<std::uint64_t>(missions.size() + 1);
    m.free_cells = 34;  // floor (34 - 2) / 2 = 16
    m.max_horizon_planning_s = thl == 100 ? 9.0 : 0.001 * thl;
    MissionMetrics x;
    x.iterations = thl / 2;
    x.total_horizon_length = thl;
    x.planning_time_s = 0.01 * thl;
    x.coverage_ratio = thl == 100 ? 0.5 : 1.0;
    x.complete = thl != 100;
    m.metrics = x;
    if (thl == 100) {
      m.stop_reason = "stopped: in 200 horizons no new cell covered";
    }
    missions.push_back(m);
  }
  const BenchRowSummary s = summarize_bench(rows, missions).at(0);
  EXPECT_EQ(s.runs, 3);
  EXPECT_EQ(s.failures, 1);
  EXPECT_DOUBLE_EQ(s.total_horizon_length.mean, 20.0);
  EXPECT_DOUBLE_EQ(s.total_horizon_length.std, 10.0);
  EXPECT_DOUBLE_EQ(s.iterations.mean, 10.0);
  EXPECT_DOUBLE_EQ(s.coverage_percent.mean, 87.5);
  EXPECT_DOUBLE_EQ(s.floor_multiple.mean, 20.0 / 16.0);
  EXPECT_DOUBLE_EQ(s.planning_per_horizon_ms.mean, 20.0);  // 0.01 THL s over THL / 2 horizons
  EXPECT_DOUBLE_EQ(s.max_horizon_planning_ms, 30.0);
}

TEST(BenchReport, PaperRowsPrintThePaperBesideOursWithTheRatio) {
  const auto rows = suite_rows(SuiteKind::paper, true);
  BenchMission m;
  m.row = 0;  // 16 x 16, SOLO
  m.seed = 1;
  m.free_cells = 256;
  MissionMetrics x;
  x.iterations = 49;
  x.total_horizon_length = 242;
  x.avg_path_length = 242;
  x.planning_time_s = 0.5;
  x.coverage_ratio = 1.0;
  x.complete = true;
  m.metrics = x;
  const std::vector<BenchMission> missions{m};
  const auto summaries = summarize_bench(rows, missions);
  EXPECT_EQ(summaries[0].runs, 1);
  EXPECT_EQ(summaries[1].runs, 0);
  BenchContext context;
  context.suite = "paper";
  const std::string md = bench_markdown(context, rows, summaries, missions);
  // Ours 49 against the paper's 98 iterations; 242 against 484 steps.
  EXPECT_NE(md.find("| 49.0 ± 0.0 | 98.0 ± 0.5 | 0.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 242.0 ± 0.0 | 484.0 ± 1.0 | 0.5 |"), std::string::npos) << md;
}

TEST(RunBench, FixedStartsAreUsedForEverySeedAndWrittenAsStartsFiles) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  o.rows = {row("empty-8-8", MissionMode::rhocop, 2)};
  o.rows[0].starts = {{{1, 6}, Heading::east}, {{6, 1}, Heading::south}};
  const auto missions = run_bench(o);
  ASSERT_EQ(missions.size(), 2U);
  for (const BenchMission& m : missions) {
    ASSERT_TRUE(m.succeeded()) << m.stop_reason;
    const auto doc = nlohmann::json::parse(read_file(m.record));
    EXPECT_EQ(doc.at("robots").at(0).at("start"), nlohmann::json::parse(R"([1, 6, "E"])"));
    EXPECT_EQ(doc.at("robots").at(1).at("start"), nlohmann::json::parse(R"([6, 1, "S"])"));
  }
  EXPECT_EQ(read_file(dir.path() / "starts" / (o.rows[0].id + ".txt")), "1 6 E\n6 1 S\n");
  o.rows[0].robots = 3;
  EXPECT_THAT(test::error_message<Error>([&] { (void)run_bench(o); }),
              testing::HasSubstr("row empty-8-8-rhocop-2 has 3 robots but 2 starts"));
}

// A team row runs in ticks: its record is a rhocop-run/2 that validates,
// the CSV gives the makespan, the summary a table of the teams, and a
// collected bench reads the team metrics back from the records.
TEST(RunBench, TeamRowsRunInTicks) {
  const test::TempDir dir;
  BenchOptions o = small_bench(dir.path());
  o.rows = {row("room-32-32-4", MissionMode::rhocop, 4),
            row("room-32-32-4", MissionMode::rhocop, 4)};
  o.rows[0].id += "-half-slow";
  o.rows[0].types.resize(2);
  o.rows[0].types[0].name = "fast";
  o.rows[0].types[1].name = "slow";
  o.rows[0].types[1].durations.forward = 2;
  o.seeds = 1;
  const auto missions = run_bench(o);
  ASSERT_EQ(missions.size(), 2U);
  ASSERT_TRUE(missions[0].succeeded()) << missions[0].stop_reason;
  const auto doc = nlohmann::json::parse(read_file(missions[0].record));
  EXPECT_EQ(doc.at("format"), "rhocop-run/2");
  EXPECT_EQ(doc.at("robots").at(1).at("type"), "slow");
  const WorkspaceGrid truth = load_movingai_map(dir.path() / "maps" / "room-32-32-4.map");
  EXPECT_THAT(validate_run_record(read_file(missions[0].record), truth), testing::IsEmpty());
  const MissionMetrics& team = *missions[0].metrics;
  EXPECT_GT(team.makespan_ticks, team.total_horizon_length);
  EXPECT_EQ(missions[1].metrics->makespan_ticks, 0);  // identical robots: no clock
  const std::string csv = bench_csv(o.rows, missions);
  EXPECT_THAT(csv, testing::HasSubstr(",makespan_ticks,robot_idle_share,planner_busy_share,"));
  EXPECT_THAT(csv, testing::HasSubstr(fmt::format(",{},", team.makespan_ticks)));
  const auto summaries = summarize_bench(o.rows, missions);
  const std::string md = bench_markdown({}, o.rows, summaries, missions);
  EXPECT_THAT(md, testing::HasSubstr("## Teams in ticks"));
  EXPECT_THAT(md, testing::HasSubstr("| room-32-32-4-rhocop-4-half-slow | 4 | sync | fast "
                                     "(turtlebot, 1), slow (turtlebot, 2) | "));
  const std::vector<std::filesystem::path> folders{dir.path()};
  const auto collected = collect_bench(o, folders);
  ASSERT_TRUE(collected[0].metrics);
  EXPECT_EQ(collected[0].metrics->makespan_ticks, team.makespan_ticks);
  EXPECT_DOUBLE_EQ(collected[0].metrics->robot_idle_share, team.robot_idle_share);
}

TEST(BenchReport, PeerRowsPrintThePeerBesideOursWithBehaviour) {
  std::vector<SuiteRow> rows{row("empty-8-8", MissionMode::rhocop, 2),
                             row("empty-6-6", MissionMode::rhocop, 2)};
  rows[0].peer = PeerRow{50, 0.1, 0.1, 0.2, 0.7, 0.25};
  rows[1].peer = PeerRow{20, 0.1, 0.1, 0.2, 0.7, 0.25};
  std::vector<BenchMission> missions(2);
  for (std::size_t k = 0; k < 2; ++k) {
    missions[k].row = k;
    missions[k].seed = 1;
    missions[k].free_cells = 64;
    MissionMetrics x;
    x.iterations = 10;
    x.total_horizon_length = 40;  // 0.8 and 2.0 of the peer's
    x.planning_time_s = 0.2;
    x.coverage_ratio = 1.0;
    x.complete = true;
    x.behaviour.wait_steps = 8;
    x.behaviour.rotate_steps = 12;
    x.behaviour.forward_steps = 60;
    x.behaviour.forward_onto_covered = 6;
    x.behaviour.horizons_without_gain = 3;
    missions[k].metrics = x;
  }
  const auto summaries = summarize_bench(rows, missions);
  EXPECT_DOUBLE_EQ(summaries[0].forward_share.mean, 0.75);
  EXPECT_DOUBLE_EQ(summaries[0].forward_onto_covered_share.mean, 0.1);
  BenchContext context;
  context.suite = "peer";
  const std::string md = bench_markdown(context, rows, summaries, missions);
  EXPECT_NE(md.find("| 50 | 0.8 | 0.100 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("geometric mean 1.265 over 2 row(s), highest 2.000 (empty-6-6-rhocop-2)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| empty-8-8 | 2 | 75.0 (70.0) | 10.0 (25.0) | 15.0 (20.0) | 10.0 (10.0) | "
                    "3.0 | 0.0 |"),
            std::string::npos)
      << md;
  const std::string csv = bench_csv(rows, missions);
  EXPECT_NE(csv.find(",0.100000,0.150000,0.750000,0.100000,3,0,0,"), std::string::npos) << csv;
}

TEST(BenchReport, CsvQuotesFieldsThatNeedIt) {
  std::vector<SuiteRow> rows{row("empty-8-8", MissionMode::rhocop, 2)};
  BenchMission m;
  m.stop_reason = "a, \"quoted\" reason";
  const std::string csv = bench_csv(rows, std::vector<BenchMission>{m});
  EXPECT_NE(csv.find(",\"a, \"\"quoted\"\" reason\","), std::string::npos) << csv;
}

}  // namespace
}  // namespace rhocop
