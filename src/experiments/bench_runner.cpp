#include "rhocop/experiments/bench_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct PreparedMap {
  WorkspaceGrid grid;
  std::filesystem::path copy;  ///< under out_dir/maps, named in the records
};

// What an earlier bench wrote into out_dir (and only that: the folder may
// hold the user's own files), so that no stale record, map or starts file
// survives beside this bench's.
void clear_earlier_outputs(const std::filesystem::path& out_dir) {
  std::error_code ec;
  for (const char* file : {"missions.csv", "summary.md"}) {
    std::filesystem::remove(out_dir / file, ec);
  }
  for (const auto& [folder, extension] : {std::pair{"records", ".json"}, std::pair{"jobs", ".json"},
                                          std::pair{"maps", ".map"}, std::pair{"starts", ".txt"}}) {
    const std::filesystem::path dir = out_dir / folder;
    if (!std::filesystem::is_directory(dir, ec)) {
      continue;
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.is_regular_file(ec) && entry.path().extension() == extension) {
        std::filesystem::remove(entry.path(), ec);
      }
    }
  }
}

// Finds the map `row` names and writes a copy under out_dir/maps (whole or
// not at all: separate jobs write the same copy).
PreparedMap prepare_map(const BenchOptions& o, const SuiteRow& row) {
  const std::filesystem::path dir = o.out_dir / "maps";
  create_folder(dir);
  SuiteMap found = find_suite_map(row.map, o.map_dirs);
  const std::filesystem::path copy = dir / (row.map + ".map");
  write_file_atomically(copy,
                        found.file ? read_file(*found.file) : format_movingai_map(found.grid));
  return PreparedMap{std::move(found.grid), copy};
}

// Finds every map the rows name and writes it under out_dir/maps.
std::map<std::string, PreparedMap> prepare_maps(const BenchOptions& o) {
  std::map<std::string, PreparedMap> maps;
  for (const SuiteRow& row : o.rows) {
    if (!maps.contains(row.map)) {
      maps.emplace(row.map, prepare_map(o, row));
    }
  }
  return maps;
}

// Writes the fixed starts of `row`, if it has them, under out_dir/starts,
// as a starts file `rhocop run --starts` reads.
void write_fixed_starts(const BenchOptions& o, const SuiteRow& row) {
  if (row.starts.empty()) {
    return;
  }
  create_folder(o.out_dir / "starts");
  std::string text;
  for (const RobotState& s : row.starts) {
    text += fmt::format("{} {} {}\n", s.cell.x, s.cell.y, heading_name(s.heading));
  }
  write_file_atomically(o.out_dir / "starts" / (row.id + ".txt"), text);
}

// What a mission's job file holds beside its record: what the record
// cannot say (its wall time, or the error that left no record).
void write_job_file(const BenchOptions& o, const BenchMission& m, const std::string& name) {
  nlohmann::ordered_json doc = {{"format", "rhocop-bench-job/1"},
                                {"row", o.rows[m.row].id},
                                {"seed", m.seed},
                                {"wall_time_s", m.wall_time_s}};
  if (!m.metrics) {
    doc["error"] = m.stop_reason;
  }
  write_file(o.out_dir / "jobs" / (name + ".json"), doc.dump(2) + "\n");
}

BenchMission run_one(const BenchOptions& o, std::size_t row_index, std::uint64_t seed,
                     const PreparedMap& map) {
  const SuiteRow& row = o.rows[row_index];
  BenchMission result;
  result.row = row_index;
  result.seed = seed;
  const auto start = Clock::now();
  try {
    MissionParams params = o.base;
    params.mode = row.mode;
    params.seed = seed;
    params.threads = o.threads;
    params.on_horizon = nullptr;
    params.stop = o.stop;
    const auto starts = row.starts.empty() ? place_robots(map.grid, row.robots, seed) : row.starts;
    if (!row.types.empty()) {
      RobotTeam team;
      team.types = row.types;
      for (std::size_t i = 0; i < starts.size(); ++i) {
        team.robots.push_back({starts[i], static_cast<int>(i % row.types.size())});
      }
      params.motion = row.types.front().motion;
      params.team = std::move(team);
      params.schedule = row.schedule;
    }
    MissionRecord record = run_mission(map.grid, map.copy.string(), starts, params);
    result.metrics = record.metrics;
    result.free_cells = record.metrics.reachable_free_cells;
    result.stop_reason = record.stop_reason;
    for (const HorizonRecord& h : record.horizons) {
      result.max_horizon_planning_s = std::max(result.max_horizon_planning_s, h.planning_time_s);
    }
    result.record = o.out_dir / "records" / (bench_job_name(row, seed) + ".json");
    record.map_source = path_for_record(record.map_source, result.record);
    write_file(result.record, run_record_to_json(record));
  } catch (const std::exception& e) {
    result.stop_reason = e.what();
  }
  result.wall_time_s = seconds_since(start);
  write_job_file(o, result, bench_job_name(row, seed));
  return result;
}

// A mission's metrics, stop reason and slowest horizon read back from its
// record (the inverse of run_record_to_json for what a bench reports).
void read_record_into(const std::filesystem::path& path, BenchMission& m) {
  try {
    const auto doc = nlohmann::json::parse(read_file(path, limits::kMaxRecordBytes));
    const auto& j = doc.at("metrics");
    const auto& b = j.at("behaviour");
    MissionMetrics metrics;
    metrics.iterations = j.at("iterations").get<int>();
    metrics.planning_time_s = j.at("planning_time_s").get<double>();
    metrics.total_horizon_length = j.at("total_horizon_length").get<std::int64_t>();
    metrics.avg_path_length = j.at("avg_path_length").get<double>();
    metrics.total_path_length = j.at("total_path_length").get<std::int64_t>();
    metrics.covered_cells = j.at("covered_cells").get<std::int64_t>();
    metrics.reachable_free_cells = j.at("reachable_free_cells").get<std::int64_t>();
    metrics.coverage_ratio = j.at("coverage_ratio").get<double>();
    metrics.complete = j.at("complete").get<bool>();
    metrics.behaviour.wait_steps = b.at("wait_steps").get<std::int64_t>();
    metrics.behaviour.rotate_steps = b.at("rotate_steps").get<std::int64_t>();
    metrics.behaviour.forward_steps = b.at("forward_steps").get<std::int64_t>();
    metrics.behaviour.forward_onto_covered = b.at("forward_onto_covered").get<std::int64_t>();
    metrics.behaviour.horizons_without_gain = b.at("horizons_without_gain").get<int>();
    metrics.behaviour.dropped_robots = b.at("dropped_robots").get<int>();
    metrics.behaviour.dropped_robot_steps = b.at("dropped_robot_steps").get<std::int64_t>();
    if (j.contains("makespan_ticks")) {  // a team mission's rhocop-run/2
      metrics.makespan_ticks = j.at("makespan_ticks").get<std::int64_t>();
      metrics.robot_idle_share = j.at("robot_idle_share").get<double>();
      metrics.planner_busy_share = j.at("planner_busy_share").get<double>();
    }
    for (const auto& h : doc.at("horizons")) {
      m.max_horizon_planning_s =
          std::max(m.max_horizon_planning_s, h.at("planning_time_s").get<double>());
    }
    m.free_cells = metrics.reachable_free_cells;
    m.stop_reason = doc.at("stop_reason").get<std::string>();
    m.metrics = metrics;
    m.record = path;
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path.string(), 0, 0,
                     fmt::format("not a rhocop-run record a bench wrote: {}", e.what()));
  }
}

// The wall time, and the error of a mission that left no record, from its
// job file.
void read_job_file_into(const std::filesystem::path& path, BenchMission& m) {
  try {
    const auto doc = nlohmann::json::parse(read_file(path));
    m.wall_time_s = doc.at("wall_time_s").get<double>();
    if (doc.contains("error") && !m.metrics) {
      m.stop_reason = doc.at("error").get<std::string>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path.string(), 0, 0,
                     fmt::format("not a rhocop-bench-job/1 file: {}", e.what()));
  }
}

}  // namespace

void BenchOptions::check() const {
  if (rows.empty()) {
    throw Error("the bench has no missions to run");
  }
  if (seeds < 1 || seeds > kMaxSeeds) {
    throw Error(fmt::format("seeds must be 1 to {}, got {}", kMaxSeeds, seeds));
  }
  if (first_seed < 1 || first_seed > kMaxFirstSeed) {
    throw Error(fmt::format("the first seed must be 1 to {}, got {}", kMaxFirstSeed, first_seed));
  }
  if (jobs < 1 || jobs > 256) {
    throw Error(fmt::format("jobs must be 1 to 256, got {}", jobs));
  }
  if (threads < 0 || threads > 1024) {
    throw Error(fmt::format("threads must be 0 (every core) to 1024, got {}", threads));
  }
  if (out_dir.empty()) {
    throw Error("the bench needs an output folder");
  }
  for (const SuiteRow& row : rows) {
    if (!row.starts.empty() && std::ssize(row.starts) != row.robots) {
      throw Error(
          fmt::format("row {} has {} robots but {} starts", row.id, row.robots, row.starts.size()));
    }
  }
  base.planner.check();
}

std::vector<BenchMission> run_bench(const BenchOptions& options) {
  options.check();
  clear_earlier_outputs(options.out_dir);
  const auto maps = prepare_maps(options);
  for (const SuiteRow& row : options.rows) {
    write_fixed_starts(options, row);
  }
  create_folder(options.out_dir / "records");
  create_folder(options.out_dir / "jobs");

  const std::size_t total = bench_job_count(options);
  std::vector<BenchMission> results(total);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  BenchProgress progress;
  progress.total = static_cast<int>(total);
  const auto start = Clock::now();

  auto worker = [&] {
    for (std::size_t k = next++; k < total; k = next++) {
      const auto [row, seed] = bench_job(options, k);
      if (options.stop.stop_requested()) {
        results[k].row = row;
        results[k].seed = seed;
        results[k].stop_reason = "not run: the bench was interrupted";
        continue;
      }
      results[k] = run_one(options, row, seed, maps.at(options.rows[row].map));
      const std::scoped_lock lock(progress_mutex);
      ++progress.done;
      progress.failed += results[k].succeeded() ? 0 : 1;
      progress.elapsed_s = seconds_since(start);
      progress.remaining_s = progress.elapsed_s / progress.done * (progress.total - progress.done);
      progress.last = fmt::format("{} seed {}", options.rows[row].id, seed);
      if (options.on_progress) {
        options.on_progress(progress);
      }
    }
  };
  const auto workers = std::min<std::size_t>(static_cast<std::size_t>(options.jobs), total);
  {
    std::vector<std::jthread> pool;
    for (std::size_t w = 1; w < workers; ++w) {
      pool.emplace_back(worker);
    }
    worker();
  }
  return results;
}

std::string bench_job_name(const SuiteRow& row, std::uint64_t seed) {
  return fmt::format("{}-s{}", row.id, seed);
}

std::size_t bench_job_count(const BenchOptions& options) noexcept {
  return options.rows.size() * static_cast<std::size_t>(std::max(options.seeds, 0));
}

BenchJob bench_job(const BenchOptions& options, std::size_t index) {
  if (index >= bench_job_count(options)) {
    throw Error(fmt::format("job {} of a bench of {} missions: jobs are 1 to {}", index + 1,
                            bench_job_count(options), bench_job_count(options)));
  }
  const auto seeds = static_cast<std::size_t>(options.seeds);
  return {index / seeds, static_cast<std::uint64_t>(index % seeds) +
                             static_cast<std::uint64_t>(options.first_seed)};
}

BenchMission run_bench_job(const BenchOptions& options, std::size_t index) {
  options.check();
  const auto [row, seed] = bench_job(options, index);
  const PreparedMap map = prepare_map(options, options.rows[row]);
  write_fixed_starts(options, options.rows[row]);
  create_folder(options.out_dir / "records");
  create_folder(options.out_dir / "jobs");
  return run_one(options, row, seed, map);
}

std::vector<BenchMission> collect_bench(const BenchOptions& options,
                                        std::span<const std::filesystem::path> folders) {
  if (folders.empty()) {
    throw Error("collecting a bench needs at least one folder");
  }
  std::vector<BenchMission> missions;
  for (std::size_t k = 0; k < bench_job_count(options); ++k) {
    const auto [row, seed] = bench_job(options, k);
    const std::string name = bench_job_name(options.rows[row], seed);
    BenchMission m;
    m.row = row;
    m.seed = seed;
    m.stop_reason = fmt::format("no record: job {} ({}) has not run", k + 1, name);
    std::optional<std::filesystem::path> found;
    for (const std::filesystem::path& folder : folders) {
      const auto record = folder / "records" / (name + ".json");
      const auto job = folder / "jobs" / (name + ".json");
      std::error_code ec;
      const bool has_record = std::filesystem::exists(record, ec);
      const bool has_job = std::filesystem::exists(job, ec);
      if (!has_record && !has_job) {
        continue;
      }
      if (found) {
        throw Error(
            fmt::format("mission {} is in both {} and {}", name, found->string(), folder.string()));
      }
      found = folder;
      if (has_record) {
        read_record_into(record, m);
      }
      if (has_job) {
        read_job_file_into(job, m);
      }
    }
    missions.push_back(std::move(m));
  }
  return missions;
}

}  // namespace rhocop
