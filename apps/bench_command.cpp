#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "interrupt.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {
namespace {

/// An exclusive lock on OUT/.rhocop-bench.lock for as long as the bench
/// runs (flock(2): the system drops it when the process ends, however it
/// ends), so that a second bench into the same folder is refused rather
/// than mixing its records with the first's.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& folder) {
    create_folder(folder);
    const std::filesystem::path file = folder / ".rhocop-bench.lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw FileError(fmt::format("{}: cannot open: {}", file.string(), std::strerror(errno)));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw Error(
          fmt::format("{}: another rhocop bench is writing into this folder", folder.string()));
    }
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock() { ::close(fd_); }

 private:
  int fd_ = -1;
};

struct BenchCliOptions {
  std::string suite;
  int seeds = 5;
  int first_seed = 1;
  int threads = 0;
  int jobs = 1;
  std::string out;
  bool quick = false;
  std::vector<std::string> maps_dirs;
  std::string preset;
  std::string planner;
  bool quiet = false;
  std::string filter;
  std::string config;
  bool list = false;                 ///< print one command per mission
  std::optional<std::size_t> job;    ///< run mission K (1-based) alone
  std::vector<std::string> collect;  ///< build the reports from these folders
};

// Where the shipped maps are: folders given on the command line, then the
// installed data folder beside this executable, then the configured install
// prefix, then the source tree this binary was built from.
std::vector<std::filesystem::path> map_search_path(const std::vector<std::string>& given) {
  std::vector<std::filesystem::path> dirs(given.begin(), given.end());
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path().parent_path() / "share" / "rhocop" / "maps");
  }
  dirs.emplace_back(RHOCOP_INSTALLED_MAPS_DIR);
  dirs.emplace_back(RHOCOP_SOURCE_MAPS_DIR);
  return dirs;
}

/// `text` quoted for a POSIX shell.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

/// The flags that choose a bench's missions and how each runs, in one
/// order: as the summary's "run again" line shows them, or for a job's
/// command (every path absolute, every value shell-quoted, the maps'
/// folders named, and no --jobs, a job being one mission).
std::string bench_flags(const BenchCliOptions& o, int seeds, bool for_job) {
  const auto value = [&](const std::string& text) { return for_job ? shell_quoted(text) : text; };
  const auto path = [&](const std::string& text) {
    return for_job ? shell_quoted(absolute(text)) : text;
  };
  std::string line = " --suite " + o.suite;
  line += o.quick ? " --quick" : fmt::format(" --seeds {}", seeds);
  if (o.first_seed != 1) {
    line += fmt::format(" --first-seed {}", o.first_seed);
  }
  if (!o.preset.empty()) {
    line += " --preset " + o.preset;
  }
  if (!o.config.empty()) {
    line += " --config " + path(o.config);
  }
  if (!o.planner.empty()) {
    line += " --planner " + o.planner;
  }
  if (!o.filter.empty()) {
    line += " --filter " + value(o.filter);
  }
  if (o.threads != 0) {
    line += fmt::format(" --threads {}", o.threads);
  }
  if (for_job) {
    for (const std::string& dir : o.maps_dirs) {
      line += " --maps-dir " + path(dir);
    }
  } else if (o.jobs != 1) {
    line += fmt::format(" --jobs {}", o.jobs);
  }
  return line;
}

std::string command_line(const BenchCliOptions& o, int seeds) {
  return "rhocop bench" + bench_flags(o, seeds, false);
}

/// The suite's rows that --filter keeps; throws Error when none is left.
std::vector<SuiteRow> bench_rows(const std::string& suite, bool quick, const std::string& filter) {
  std::vector<SuiteRow> rows = suite_rows(*parse_suite_name(suite), quick);
  if (!filter.empty()) {
    std::erase_if(rows, [&](const SuiteRow& r) { return r.id.find(filter) == std::string::npos; });
    if (rows.empty()) {
      throw Error(fmt::format("no row of suite {} matches --filter '{}'", suite, filter));
    }
  }
  return rows;
}

BenchOptions bench_options(const BenchCliOptions& o) {
  BenchOptions options;
  options.rows = bench_rows(o.suite, o.quick, o.filter);
  options.seeds = o.quick ? 1 : o.seeds;
  options.first_seed = o.first_seed;
  options.jobs = o.jobs;
  options.threads = o.threads;
  options.out_dir =
      o.out.empty() ? std::filesystem::path("bench-" + o.suite) : std::filesystem::path(o.out);
  options.map_dirs = map_search_path(o.maps_dirs);
  if (o.preset == "paper") {
    options.base.planner = preset_paper();
  }
  if (!o.config.empty()) {
    load_mission_config(o.config, options.base);
  }
  if (!o.planner.empty()) {
    options.base.planner.planner = o.planner;
  }
  return options;
}

// OUT/bench.json: which bench a folder's records belong to, so that the
// jobs of one bench can be collected and those of another refused.
constexpr const char* kManifest = "bench.json";
constexpr const char* kManifestFormat = "rhocop-bench/1";

nlohmann::ordered_json manifest(const BenchCliOptions& o, const BenchOptions& options) {
  return {{"format", kManifestFormat},
          {"suite", o.suite},
          {"quick", o.quick},
          {"seeds", options.seeds},
          {"first_seed", options.first_seed},
          {"filter", o.filter},
          {"missions", bench_job_count(options)},
          {"command", command_line(o, options.seeds)}};
}

nlohmann::json read_manifest(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / kManifest;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw FileError(fmt::format("{}: no {}: not the output folder of a bench or its jobs",
                                folder.string(), kManifest));
  }
  try {
    auto doc = nlohmann::json::parse(read_file(path));
    if (doc.at("format") != kManifestFormat) {
      throw ParseError(path.string(), 0, 0, fmt::format("format is not {}", kManifestFormat));
    }
    for (const char* key : {"suite", "filter", "command"}) {
      static_cast<void>(doc.at(key).get<std::string>());
    }
    static_cast<void>(doc.at("quick").get<bool>());
    // Manifests written before --first-seed have none: their seeds begin at 1.
    if (!doc.contains("first_seed")) {
      doc["first_seed"] = 1;
    }
    const int seeds = doc.at("seeds").get<int>();
    const int first_seed = doc.at("first_seed").get<int>();
    if (seeds < 1 || seeds > kMaxSeeds || first_seed < 1 || first_seed > kMaxFirstSeed) {
      throw ParseError(path.string(), 0, 0,
                       fmt::format("seeds {} from {}: a bench has 1 to {} seeds from 1 to {}",
                                   seeds, first_seed, kMaxSeeds, kMaxFirstSeed));
    }
    return doc;
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path.string(), 0, 0, fmt::format("not a bench manifest: {}", e.what()));
  }
}

/// The part of a manifest that says which missions a bench has.
bool same_bench(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"suite", "quick", "seeds", "first_seed", "filter"}) {
    if (a.at(key) != b.at(key)) {
      return false;
    }
  }
  return true;
}

/// Writes OUT/bench.json, or checks that the one there names the same bench.
void claim_folder(const BenchCliOptions& o, const BenchOptions& options, bool replace) {
  create_folder(options.out_dir);
  const auto mine = manifest(o, options);
  std::error_code ec;
  if (!replace && std::filesystem::exists(options.out_dir / kManifest, ec)) {
    const auto theirs = read_manifest(options.out_dir);
    if (!same_bench(nlohmann::json(mine), theirs)) {
      throw Error(fmt::format("{} holds the jobs of another bench ({}); give another --out",
                              options.out_dir.string(), theirs.at("command").get<std::string>()));
    }
    return;
  }
  write_file_atomically(options.out_dir / kManifest, mine.dump(2) + "\n");
}

/// The command that runs job `k` (1-based) as this bench would, from any
/// folder: every path absolute, the executable this one.
std::string job_command(const BenchCliOptions& o, const BenchOptions& options, std::size_t k) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return shell_quoted(ec ? std::string("rhocop") : exe.string()) + " bench" +
         bench_flags(o, options.seeds, true) +
         fmt::format(" --out {} --quiet --job {}", shell_quoted(absolute(options.out_dir.string())),
                     k);
}

int list_jobs(const BenchCliOptions& o) {
  const BenchOptions options = bench_options(o);
  options.check();
  claim_folder(o, options, false);
  for (std::size_t k = 1; k <= bench_job_count(options); ++k) {
    std::cout << job_command(o, options, k) << '\n';
  }
  return kExitOk;
}

int run_job(const BenchCliOptions& o) {
  const BenchOptions options = bench_options(o);
  options.check();
  const std::size_t total = bench_job_count(options);
  if (*o.job < 1 || *o.job > total) {
    throw Error(fmt::format("--job {}: this bench has jobs 1 to {}", *o.job, total));
  }
  claim_folder(o, options, false);
  const BenchMission m = run_bench_job(options, *o.job - 1);
  const SuiteRow& row = options.rows[m.row];
  if (m.succeeded()) {
    std::cout << fmt::format("job {} of {}: {} seed {}: complete, THL {}, record {}\n", *o.job,
                             total, row.id, m.seed, m.metrics->total_horizon_length,
                             m.record.string());
    return kExitOk;
  }
  std::cerr << fmt::format("rhocop: job {} of {}: {} seed {}: {}\n", *o.job, total, row.id, m.seed,
                           m.stop_reason);
  return kExitNoResult;
}

/// Prints and writes the reports of a bench; the exit status says whether
/// every mission completed.
int report(const BenchOptions& options, const std::vector<BenchMission>& missions,
           const BenchContext& context, const std::filesystem::path& out_dir) {
  const auto summaries = summarize_bench(options.rows, missions);
  const std::string markdown = bench_markdown(context, options.rows, summaries, missions);
  write_file(out_dir / "missions.csv", bench_csv(options.rows, missions));
  write_file(out_dir / "summary.md", markdown);
  std::cout << markdown;
  std::cout << fmt::format("\nrecords, missions.csv and summary.md are in {}\n", out_dir.string());
  int failed = 0;
  for (const BenchMission& m : missions) {
    failed += m.succeeded() ? 0 : 1;
  }
  if (failed > 0) {
    std::cerr << fmt::format("rhocop: {} of {} missions failed (listed in {})\n", failed,
                             missions.size(), (out_dir / "summary.md").string());
    return kExitNoResult;
  }
  return kExitOk;
}

/// This process's peak resident memory so far, MiB (Linux reports KiB).
std::optional<double> peak_rss_mib() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) {
    return std::nullopt;
  }
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

std::string machine() {
  return fmt::format("{} hardware thread(s), rhocop {}", std::thread::hardware_concurrency(),
                     version());
}

int collect(const BenchCliOptions& o) {
  std::vector<std::filesystem::path> folders(o.collect.begin(), o.collect.end());
  const nlohmann::json first = read_manifest(folders.front());
  for (const auto& folder : std::span(folders).subspan(1)) {
    const nlohmann::json other = read_manifest(folder);
    if (!same_bench(first, other)) {
      throw Error(fmt::format("{} and {} hold the missions of different benches ({}; {})",
                              folders.front().string(), folder.string(),
                              first.at("command").get<std::string>(),
                              other.at("command").get<std::string>()));
    }
  }
  const std::string suite = first.at("suite").get<std::string>();
  if (!o.suite.empty() && o.suite != suite) {
    throw Error(
        fmt::format("--suite {}: {} holds suite {}", o.suite, folders.front().string(), suite));
  }
  BenchOptions options;
  options.rows =
      bench_rows(suite, first.at("quick").get<bool>(), first.at("filter").get<std::string>());
  options.seeds = first.at("seeds").get<int>();
  options.first_seed = first.at("first_seed").get<int>();
  const std::vector<BenchMission> missions = collect_bench(options, folders);
  BenchContext context;
  context.suite = suite + (first.at("quick").get<bool>() ? " (quick)" : "");
  context.command = first.at("command").get<std::string>();
  context.machine = machine();
  context.seeds = options.seeds;
  context.first_seed = options.first_seed;
  context.collected_folders = static_cast<int>(folders.size());
  for (const BenchMission& m : missions) {
    context.wall_time_s += m.wall_time_s;
  }
  const std::filesystem::path out_dir =
      o.out.empty() ? folders.front() : std::filesystem::path(o.out);
  create_folder(out_dir);
  return report(options, missions, context, out_dir);
}

int bench(const BenchCliOptions& o) {
  if (!o.collect.empty()) {
    return collect(o);
  }
  if (o.list) {
    return list_jobs(o);
  }
  if (o.job) {
    return run_job(o);
  }
  BenchOptions options = bench_options(o);
  if (!o.quiet) {
    options.on_progress = [](const BenchProgress& p) {
      std::cerr << fmt::format("[{}/{}] {:.1f} s elapsed, about {:.0f} s left{}: {}\n", p.done,
                               p.total, p.elapsed_s, p.remaining_s,
                               p.failed > 0 ? fmt::format(", {} failed", p.failed) : "", p.last);
    };
  }
  const FolderLock lock(options.out_dir);
  options.check();
  claim_folder(o, options, true);
  const auto start = std::chrono::steady_clock::now();
  std::vector<BenchMission> missions;
  bool interrupted = false;
  {
    const InterruptWatch interrupt;
    options.stop = interrupt.token();
    missions = run_bench(options);
    interrupted = interrupt.token().stop_requested();
  }
  BenchContext context;
  context.suite = o.suite + (o.quick ? " (quick)" : "");
  context.command = command_line(o, options.seeds);
  context.machine = machine();
  context.seeds = options.seeds;
  context.first_seed = options.first_seed;
  context.jobs = options.jobs;
  context.threads = options.threads;
  context.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.peak_rss_mib = peak_rss_mib();
  const int status = report(options, missions, context, options.out_dir);
  if (interrupted) {
    std::cerr << fmt::format("rhocop: bench interrupted; what was done is in {}\n",
                             (options.out_dir / "summary.md").string());
    return InterruptWatch::exit_status();
  }
  return status;
}

}  // namespace

Command add_bench_command(CLI::App& parent) {
  auto o = std::make_shared<BenchCliOptions>();
  CLI::App* app = parent.add_subcommand(
      "bench", "Run a benchmark suite: records, a CSV and a Markdown summary (docs/benchmarks.md)");
  app->add_option("--suite", o->suite,
                  "paper (Table VIII), maps (MovingAI maps), scale, peer (the online peer "
                  "planner's own starts), or teams (fast and slow robots in ticks)")
      ->check(one_of(suite_names()));
  app->add_option("--seeds", o->seeds,
                  "Seeds 1..K for every row (default 5; 1 for the peer suite, whose starts are "
                  "fixed)")
      ->check(CLI::Range(1, kMaxSeeds));
  app->add_option("--first-seed", o->first_seed,
                  "The first of the seeds: S..S+K-1 with --seeds K (default 1; fresh seeds "
                  "check what seeds 1..K showed)")
      ->check(CLI::Range(1, kMaxFirstSeed));
  app->add_option("--threads", o->threads, "Solver threads of each mission (default: every core)")
      ->check(CLI::Range(0, 1024));
  app->add_option("--jobs", o->jobs, "Missions side by side (default 1)")
      ->check(CLI::Range(1, 256));
  app->add_option("--out", o->out, "Output folder (default: bench-SUITE)");
  app->add_flag("--quick", o->quick, "Only the suite's smallest rows, one seed");
  app->add_option("--filter", o->filter, "Only the rows whose id contains this text");
  app->add_option("--maps-dir", o->maps_dirs,
                  "A folder holding the suite's MovingAI maps (repeatable; searched first)");
  app->add_option("--preset", o->preset, "paper: Table VII with the paper's potential field")
      ->check(CLI::IsMember({"paper"}));
  app->add_option("--config", o->config,
                  "A YAML configuration file for every mission (docs/cli.md)");
  app->add_option("--planner", o->planner, "Cluster planner: bnb (default) or z3")
      ->check(one_of(planner_names()));
  app->add_flag("--quiet", o->quiet, "No progress on standard error");
  auto* list = app->add_flag("--list", o->list,
                             "Print one shell command per mission (each runs --job K into --out) "
                             "instead of running them");
  auto* job = app->add_option("--job", o->job,
                              "Run mission K (1-based, as --list numbers them) alone into --out")
                  ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30));
  app->add_option("--collect", o->collect,
                  "Build missions.csv and summary.md from the records the jobs wrote into these "
                  "folders (into --out, default the first)")
      ->excludes(list)
      ->excludes(job)
      ->check(CLI::ExistingDirectory);
  list->excludes(job);
  app->parse_complete_callback([o] {
    if (o->suite.empty() && o->collect.empty()) {
      throw CLI::RequiredError("--suite (or --collect FOLDER...)");
    }
  });
  return {app, [o, app] {
            if (o->suite == "peer" && app->count("--seeds") == 0) {
              o->seeds = 1;
            }
            return bench(*o);
          }};
}

}  // namespace rhocop::cli
