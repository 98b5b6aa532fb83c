#include "rhocop/experiments/bench_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>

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
  for (const auto& [folder, extension] :
       {std::pair{"records", ".json"}, std::pair{"maps", ".map"}, std::pair{"starts", ".txt"}}) {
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

// Finds every map the rows name and writes it under out_dir/maps.
std::map<std::string, PreparedMap> prepare_maps(const BenchOptions& o) {
  std::map<std::string, PreparedMap> maps;
  const std::filesystem::path dir = o.out_dir / "maps";
  create_folder(dir);
  for (const SuiteRow& row : o.rows) {
    if (maps.contains(row.map)) {
      continue;
    }
    SuiteMap found = find_suite_map(row.map, o.map_dirs);
    const std::filesystem::path copy = dir / (row.map + ".map");
    write_file(copy, found.file ? read_file(*found.file) : format_movingai_map(found.grid));
    maps.emplace(row.map, PreparedMap{std::move(found.grid), copy});
  }
  return maps;
}

// Writes the fixed starts of every row that has them under out_dir/starts,
// as starts files `rhocop run --starts` reads.
void write_fixed_starts(const BenchOptions& o) {
  for (const SuiteRow& row : o.rows) {
    if (row.starts.empty()) {
      continue;
    }
    create_folder(o.out_dir / "starts");
    std::string text;
    for (const RobotState& s : row.starts) {
      text += fmt::format("{} {} {}\n", s.cell.x, s.cell.y, heading_name(s.heading));
    }
    write_file(o.out_dir / "starts" / (row.id + ".txt"), text);
  }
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
    MissionRecord record = run_mission(map.grid, map.copy.string(), starts, params);
    result.metrics = record.metrics;
    result.free_cells = record.metrics.reachable_free_cells;
    result.stop_reason = record.stop_reason;
    for (const HorizonRecord& h : record.horizons) {
      result.max_horizon_planning_s = std::max(result.max_horizon_planning_s, h.planning_time_s);
    }
    result.record = o.out_dir / "records" / fmt::format("{}-s{}.json", row.id, seed);
    record.map_source = path_for_record(record.map_source, result.record);
    write_file(result.record, run_record_to_json(record));
  } catch (const std::exception& e) {
    result.stop_reason = e.what();
  }
  result.wall_time_s = seconds_since(start);
  return result;
}

}  // namespace

void BenchOptions::check() const {
  if (rows.empty()) {
    throw Error("the bench has no missions to run");
  }
  if (seeds < 1 || seeds > 1000) {
    throw Error(fmt::format("seeds must be 1 to 1000, got {}", seeds));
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
  write_fixed_starts(options);
  create_folder(options.out_dir / "records");

  const std::size_t total = options.rows.size() * static_cast<std::size_t>(options.seeds);
  std::vector<BenchMission> results(total);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  BenchProgress progress;
  progress.total = static_cast<int>(total);
  const auto start = Clock::now();

  auto worker = [&] {
    for (std::size_t k = next++; k < total; k = next++) {
      const std::size_t row = k / static_cast<std::size_t>(options.seeds);
      const auto seed = static_cast<std::uint64_t>(k % static_cast<std::size_t>(options.seeds)) + 1;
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

}  // namespace rhocop
