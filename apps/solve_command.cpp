#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {

Command add_solve_command(CLI::App& parent) {
  struct Options {
    std::string problem;
    std::string out;
    std::string planner{kDefaultPlanner};
    std::optional<double> time_limit;
    std::optional<std::uint64_t> resource_limit;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "solve", "Solve one cluster problem (rhocop-cluster-problem/1) and print its plan");
  app->add_option("PROBLEM", options->problem, "The problem file (JSON)")->required();
  app->add_option("--out", options->out, "Write the plan here instead of standard output");
  const auto names = planner_names();
  app->add_option("--planner", options->planner, "The planner: bnb (default) or z3")
      ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())));
  app->add_option("--time-limit", options->time_limit,
                  "Stop after this many seconds and return the best plan found")
      ->check(CLI::Range(0.0, 1e7));
  app->add_option("--resource-limit", options->resource_limit,
                  "A deterministic budget: Z3 rlimit units, or branch-and-bound nodes");
  return {app, [options] {
            const ClusterProblem problem = load_cluster_problem(options->problem);
            const auto planner = make_planner(options->planner);
            SolveLimits limits =
                options->time_limit ? SolveLimits::within(*options->time_limit) : SolveLimits{};
            limits.resource_limit = options->resource_limit;
            const PlanResult result = planner->solve(problem, limits);
            const std::string doc = cluster_plan_to_json(problem, result, planner->name());
            if (options->out.empty()) {
              std::cout << doc;
            } else {
              write_file(options->out, doc);
            }
            if (!result) {
              std::cerr << "rhocop: " << plan_status_name(result.status) << ": " << result.message
                        << '\n';
              return kExitFailure;
            }
            return kExitOk;
          }};
}

}  // namespace rhocop::cli
