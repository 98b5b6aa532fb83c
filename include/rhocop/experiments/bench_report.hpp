#pragma once
/// @file
/// What `rhocop bench` writes beside its records: one CSV row per mission,
/// and a Markdown summary of each suite row over its seeds, set beside the
/// published numbers where the row has them.

#include <span>
#include <string>
#include <vector>

#include <optional>

#include "rhocop/experiments/bench_runner.hpp"

namespace rhocop {

/// Mean and sample standard deviation (0 for fewer than two values).
struct SampleStat {
  double mean = 0.0;
  double std = 0.0;
};
[[nodiscard]] SampleStat sample_stat(std::span<const double> values);

/// One suite row over the seeds whose missions completed.
struct BenchRowSummary {
  std::size_t row = 0;
  int runs = 0;
  int failures = 0;  ///< missions that threw or stopped short of complete coverage
  SampleStat iterations;
  SampleStat planning_time_s;
  SampleStat planning_per_horizon_ms;
  double max_horizon_planning_ms = 0.0;
  SampleStat total_horizon_length;
  SampleStat avg_path_length;
  SampleStat coverage_percent;  ///< over every mission that ran, complete or not
  /// Total horizon length over the physical floor (free cells - robots) /
  /// robots: each forward move covers at most one new cell.
  SampleStat floor_multiple;
  /// Where the robot-steps went (MissionBehaviour), shares in [0, 1].
  SampleStat forward_share;
  SampleStat forward_onto_covered_share;
  SampleStat rotate_share;
  SampleStat wait_share;
  SampleStat horizons_without_gain;
  SampleStat dropped_robots;
  /// Team rows (SuiteRow::types): the mission in ticks.
  SampleStat makespan_ticks;
  SampleStat robot_idle_share;
  SampleStat planner_busy_share;
};

[[nodiscard]] std::vector<BenchRowSummary> summarize_bench(std::span<const SuiteRow> rows,
                                                           std::span<const BenchMission> missions);

/// The physical floor of a row: (free cells - robots) / robots steps.
[[nodiscard]] double coverage_floor(std::int64_t free_cells, int robots) noexcept;

/// One line per mission, with a header.
[[nodiscard]] std::string bench_csv(std::span<const SuiteRow> rows,
                                    std::span<const BenchMission> missions);

/// What the Markdown summary says about how the bench ran.
struct BenchContext {
  std::string suite;
  std::string command;  ///< the command line, to run it again
  std::string machine;  ///< e.g. "2 cores"
  int seeds = 0;
  int first_seed = 1;  ///< the seeds are first_seed .. first_seed + seeds - 1
  int jobs = 1;
  int threads = 0;
  double wall_time_s = 0.0;  ///< the bench's, or the collected missions' summed
  /// > 0: the missions ran as separate jobs, collected from this many
  /// folders (collect_bench); `jobs` and `threads` then say nothing.
  int collected_folders = 0;
  /// The bench process's peak resident memory, MiB, when known (the CLI
  /// reads it from getrusage): every mission and its record at once, so an
  /// upper bound on any one mission's.
  std::optional<double> peak_rss_mib;
};

/// The summary: a table of every row (mean +- std over seeds), the
/// paper's or the peer planner's numbers beside ours with the ratio where
/// the suite has them, where the robot-steps went, and every failed
/// mission listed by name.
[[nodiscard]] std::string bench_markdown(const BenchContext& context,
                                         std::span<const SuiteRow> rows,
                                         std::span<const BenchRowSummary> summaries,
                                         std::span<const BenchMission> missions);

}  // namespace rhocop
