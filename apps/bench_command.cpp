#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/format.h>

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

std::string command_line(const BenchCliOptions& o, int seeds) {
  std::string line = fmt::format("rhocop bench --suite {}", o.suite);
  line += o.quick ? " --quick" : fmt::format(" --seeds {}", seeds);
  if (!o.preset.empty()) {
    line += " --preset " + o.preset;
  }
  if (!o.config.empty()) {
    line += " --config " + o.config;
  }
  if (!o.planner.empty()) {
    line += " --planner " + o.planner;
  }
  if (!o.filter.empty()) {
    line += " --filter " + o.filter;
  }
  if (o.threads != 0) {
    line += fmt::format(" --threads {}", o.threads);
  }
  if (o.jobs != 1) {
    line += fmt::format(" --jobs {}", o.jobs);
  }
  return line;
}

int bench(const BenchCliOptions& o) {
  const SuiteKind kind = *parse_suite_name(o.suite);
  BenchOptions options;
  options.rows = suite_rows(kind, o.quick);
  if (!o.filter.empty()) {
    std::erase_if(options.rows,
                  [&](const SuiteRow& r) { return r.id.find(o.filter) == std::string::npos; });
    if (options.rows.empty()) {
      throw Error(fmt::format("no row of suite {} matches --filter '{}'", o.suite, o.filter));
    }
  }
  options.seeds = o.quick ? 1 : o.seeds;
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
  if (!o.quiet) {
    options.on_progress = [](const BenchProgress& p) {
      std::cerr << fmt::format("[{}/{}] {:.1f} s elapsed, about {:.0f} s left{}: {}\n", p.done,
                               p.total, p.elapsed_s, p.remaining_s,
                               p.failed > 0 ? fmt::format(", {} failed", p.failed) : "", p.last);
    };
  }
  const FolderLock lock(options.out_dir);
  const auto start = std::chrono::steady_clock::now();
  std::vector<BenchMission> missions;
  bool interrupted = false;
  {
    const InterruptWatch interrupt;
    options.stop = interrupt.token();
    missions = run_bench(options);
    interrupted = interrupt.token().stop_requested();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const auto summaries = summarize_bench(options.rows, missions);
  BenchContext context;
  context.suite = o.suite + (o.quick ? " (quick)" : "");
  context.command = command_line(o, options.seeds);
  context.machine = fmt::format("{} hardware thread(s), rhocop {}",
                                std::thread::hardware_concurrency(), version());
  context.seeds = options.seeds;
  context.jobs = options.jobs;
  context.threads = options.threads;
  context.wall_time_s = wall;
  const std::string markdown = bench_markdown(context, options.rows, summaries, missions);
  write_file(options.out_dir / "missions.csv", bench_csv(options.rows, missions));
  write_file(options.out_dir / "summary.md", markdown);
  std::cout << markdown;
  std::cout << fmt::format("\nrecords, missions.csv and summary.md are in {}\n",
                           options.out_dir.string());

  if (interrupted) {
    std::cerr << fmt::format("rhocop: bench interrupted; what was done is in {}\n",
                             (options.out_dir / "summary.md").string());
    return InterruptWatch::exit_status();
  }
  int failed = 0;
  for (const BenchMission& m : missions) {
    failed += m.succeeded() ? 0 : 1;
  }
  if (failed > 0) {
    std::cerr << fmt::format("rhocop: {} of {} missions failed (listed in {})\n", failed,
                             missions.size(), (options.out_dir / "summary.md").string());
    return kExitNoResult;
  }
  return kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& parent) {
  auto o = std::make_shared<BenchCliOptions>();
  CLI::App* app = parent.add_subcommand(
      "bench", "Run a benchmark suite: records, a CSV and a Markdown summary (docs/benchmarks.md)");
  app->add_option("--suite", o->suite,
                  "paper (Table VIII), maps (MovingAI maps), scale, or peer (the online peer "
                  "planner's own starts)")
      ->required()
      ->check(CLI::IsMember({"paper", "maps", "scale", "peer"}));
  app->add_option("--seeds", o->seeds,
                  "Seeds 1..K for every row (default 5; 1 for the peer suite, whose starts are "
                  "fixed)")
      ->check(CLI::Range(1, 1000));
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
      ->check(CLI::IsMember({"bnb", "z3"}));
  app->add_flag("--quiet", o->quiet, "No progress on standard error");
  return {app, [o, app] {
            if (o->suite == "peer" && app->count("--seeds") == 0) {
              o->seeds = 1;
            }
            return bench(*o);
          }};
}

}  // namespace rhocop::cli
