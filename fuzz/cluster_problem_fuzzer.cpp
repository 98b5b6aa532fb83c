// Fuzzes the cluster problem JSON parser; a problem it accepts is solved
// under a small budget and the plan checked: a plan the planner itself
// found invalid (status error) traps, as an unsafe one would.
#include "fuzz_target.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rhocop::fuzz::run_parser(data, size, [](std::string_view text) {
    const rhocop::ClusterProblem problem = rhocop::parse_cluster_problem(text, "fuzz.json");
    const std::int64_t cells =
        std::int64_t{problem.box.x1 - problem.box.x0 + 1} * (problem.box.y1 - problem.box.y0 + 1);
    if (cells * (problem.horizon + 1) * static_cast<std::int64_t>(problem.starts.size()) > 20000) {
      return;  // parsing is what is fuzzed; big problems only cost time
    }
    rhocop::SolveLimits limits;
    limits.resource_limit = 2000;
    const rhocop::PlanResult result = rhocop::BranchAndBoundPlanner().solve(problem, limits);
    // The planner swaps a plan that fails its check for the all-wait plan
    // and says error: either is a planner bug, as is an unsafe plan.
    if (result.status == rhocop::PlanStatus::error ||
        !rhocop::check_cluster_plan(problem, result.plan).empty()) {
      __builtin_trap();
    }
  });
}
