#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {
namespace {

/// A planner may overrun its deadline (Z3 stops only at its own safe points,
/// docs/solver-notes.md): past the deadline and a grace of 5 s plus a tenth
/// of the limit, this watch ends the process from outside.
class OverrunWatch {
 public:
  OverrunWatch(double limit_s, std::string planner) {
    const auto grace = std::chrono::duration<double>(limit_s * 1.1 + 5.0);
    const auto at = std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(grace);
    thread_ =
        std::jthread([at, limit_s, planner = std::move(planner)](const std::stop_token& done) {
          std::mutex mutex;
          std::condition_variable_any wake;
          std::unique_lock lock(mutex);
          if (!wake.wait_until(lock, done, at, [] { return false; }) && !done.stop_requested()) {
            std::cerr << "rhocop: the " << planner << " planner overran its " << limit_s
                      << " s time limit and was stopped\n";
            std::_Exit(kExitNoResult);
          }
        });
  }

 private:
  std::jthread thread_;
};

}  // namespace

Command add_solve_command(CLI::App& parent) {
  struct Options {
    std::string problem;
    std::string out;
    std::string planner{kDefaultPlanner};
    double time_limit = 60.0;
    std::uint64_t resource_limit = kDefaultSolveBudget;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "solve", "Solve one cluster problem (rhocop-cluster-problem/1) and print its plan");
  app->add_option("PROBLEM", options->problem, "The problem file (JSON)")->required();
  app->add_option("--out", options->out, "Write the plan here instead of standard output");
  app->add_option("--planner", options->planner, "The planner: bnb (default) or z3")
      ->check(one_of(planner_names()));
  app->add_option("--time-limit", options->time_limit,
                  "Stop after this many seconds and return the best plan found (default 60)")
      ->check(finite_number(0.0, 1e6));
  app->add_option("--resource-limit", options->resource_limit,
                  "A deterministic budget: Z3 rlimit units, or branch-and-bound nodes "
                  "(default 2000000)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  return {app, [options] {
            const ClusterProblem problem = load_cluster_problem(options->problem);
            const auto planner = make_planner(options->planner);
            SolveLimits limits = SolveLimits::within(options->time_limit);
            limits.resource_limit = options->resource_limit;
            PlanResult result;
            {
              const OverrunWatch watch(options->time_limit, std::string(planner->name()));
              result = planner->solve(problem, limits);
            }
            const std::string doc = cluster_plan_to_json(problem, result, planner->name());
            if (options->out.empty()) {
              std::cout << doc;
            } else {
              write_file(options->out, doc);
            }
            if (!result) {
              std::cerr << "rhocop: " << plan_status_name(result.status) << ": " << result.message
                        << '\n';
              return kExitNoResult;
            }
            return kExitOk;
          }};
}

}  // namespace rhocop::cli
