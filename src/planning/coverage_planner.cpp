#include "rhocop/planning/coverage_planner.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/registry.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/planning/bnb_planner.hpp"
#include "rhocop/planning/z3_planner.hpp"

namespace rhocop {

std::string_view plan_status_name(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::optimal: return "optimal";
    case PlanStatus::feasible: return "feasible";
    case PlanStatus::infeasible: return "infeasible";
    case PlanStatus::timeout: return "timeout";
    case PlanStatus::error: break;
  }
  return "error";
}

SolveLimits SolveLimits::within(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw Error(fmt::format("time limit {} s: must be a number of seconds >= 0", seconds));
  }
  SolveLimits limits;
  limits.deadline = std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(std::min(seconds, 1e7)));
  return limits;
}

namespace {

detail::Registry<CoveragePlanner>& planners() {
  static detail::Registry<CoveragePlanner> registry(
      "planner", {{"bnb", [] { return std::make_unique<BranchAndBoundPlanner>(); }},
                  {"z3", [] { return std::make_unique<Z3Planner>(); }}});
  return registry;
}

}  // namespace

void register_planner(std::string name, PlannerFactory factory) {
  planners().add(std::move(name), std::move(factory));
}

std::vector<std::string_view> planner_names() {
  return planners().names();
}

std::unique_ptr<CoveragePlanner> make_planner(std::string_view name) {
  return planners().make(name);
}

}  // namespace rhocop
