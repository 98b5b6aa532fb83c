#pragma once
/// @file
/// Running a suite of missions (`rhocop bench`): every row once per seed,
/// several missions side by side, each record written to disk, every
/// failure kept in the results.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "rhocop/experiments/suites.hpp"
#include "rhocop/mission/mission.hpp"

namespace rhocop {

/// How far a bench has got; reported after every mission.
struct BenchProgress {
  int done = 0;
  int total = 0;
  int failed = 0;            ///< missions that threw or did not complete
  double elapsed_s = 0.0;    ///< wall time since the bench began
  double remaining_s = 0.0;  ///< estimate: elapsed per mission so far, times those left
  std::string last;          ///< the mission just finished, "row-id seed N"
};

/// The most seeds a bench row runs (BenchOptions::seeds).
inline constexpr int kMaxSeeds = 1000;
/// The largest first seed of a bench (BenchOptions::first_seed).
inline constexpr int kMaxFirstSeed = 1'000'000'000;

struct BenchOptions {
  std::vector<SuiteRow> rows;
  int seeds = 5;       ///< 1 to kMaxSeeds, each row run with first_seed, first_seed + 1, ...
  int first_seed = 1;  ///< 1 to kMaxFirstSeed
  int jobs = 1;        ///< missions side by side
  int threads = 0;     ///< threads of each mission's cluster solves; 0: every core
  /// Parameters every mission starts from; mode, seed and threads are set
  /// per mission.
  MissionParams base;
  std::filesystem::path out_dir;                ///< records/, maps/ are written here
  std::vector<std::filesystem::path> map_dirs;  ///< where find_suite_map looks
  /// Called after each mission, one call at a time, from any thread; it
  /// must not throw.
  std::function<void(const BenchProgress&)> on_progress;
  /// Interrupts the bench: the missions running stop with the record so
  /// far (incomplete), those not begun are not run; run_bench returns
  /// every result, so that the CSV and summary hold what was done.
  std::stop_token stop;

  /// Throws Error naming the first impossible value.
  void check() const;
};

/// One mission of a bench.
struct BenchMission {
  std::size_t row = 0;  ///< index into BenchOptions::rows
  std::uint64_t seed = 0;
  std::int64_t free_cells = 0;            ///< free cells reachable from the starts
  std::optional<MissionMetrics> metrics;  ///< empty when the mission threw
  double max_horizon_planning_s = 0.0;    ///< the slowest horizon's planning time
  double wall_time_s = 0.0;               ///< the whole mission, sensing and recording included
  std::string stop_reason;                ///< or the error the mission threw
  std::filesystem::path record;           ///< the rhocop-run/1 file, if written
  /// True when the mission ran to complete coverage.
  [[nodiscard]] bool succeeded() const noexcept { return metrics && metrics->complete; }
};

/// Runs every (row, seed) mission. What an earlier bench wrote into
/// `out_dir` goes first (missions.csv, summary.md, records/*.json,
/// jobs/*.json, maps/*.map, starts/*.txt; nothing else there is touched).
/// Maps are found and copied to
/// `out_dir/maps/` first (so a missing map stops the bench before any
/// mission runs, with an Error naming it); then each record goes to
/// `out_dir/records/<row id>-s<seed>.json`, naming that copy as its map,
/// with its job file beside (run_bench_job).
/// Results come in row-then-seed order whatever the jobs. A mission that
/// throws is recorded with its error, never rethrown.
[[nodiscard]] std::vector<BenchMission> run_bench(const BenchOptions& options);

/// One mission of a bench: a row and a seed.
struct BenchJob {
  std::size_t row = 0;  ///< index into BenchOptions::rows
  std::uint64_t seed = 1;
};

/// How many missions the bench has: rows times seeds.
[[nodiscard]] std::size_t bench_job_count(const BenchOptions& options) noexcept;

/// Mission `index` (0-based) in run_bench's order, row by row and seed by
/// seed within a row. Throws Error past the last.
[[nodiscard]] BenchJob bench_job(const BenchOptions& options, std::size_t index);

/// "<row id>-s<seed>": the file name, without extension, of a mission's
/// record under records/ and its job file under jobs/.
[[nodiscard]] std::string bench_job_name(const SuiteRow& row, std::uint64_t seed);

/// Runs mission `index` of the bench alone, for schedulers that run each
/// mission as a job of its own (`rhocop bench --job`, docs/benchmarks.md):
/// it writes the map copy and starts file it needs (whole files, so that
/// jobs side by side may write the same one), its record, and its job file
/// (jobs/<name>.json: the wall time, and the error of a mission that
/// threw), and touches nothing else in out_dir. Throws Error for an index
/// past the last mission or a map not found; a mission that throws is
/// returned with its error, as run_bench does.
[[nodiscard]] BenchMission run_bench_job(const BenchOptions& options, std::size_t index);

/// The bench's missions read back from what its jobs (or a whole run_bench)
/// wrote under `folders`, in run_bench's order, with the metrics of each
/// record: summarize_bench and the reports then give what one process
/// would have. A mission found nowhere comes back failed, saying so; one
/// found in two folders is an Error. Throws ParseError for a record or
/// job file that cannot be read.
[[nodiscard]] std::vector<BenchMission> collect_bench(
    const BenchOptions& options, std::span<const std::filesystem::path> folders);

}  // namespace rhocop
