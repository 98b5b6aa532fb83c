// A host's own cluster planner in a whole mission: registered under a name,
// it reaches run_mission (and GlobalPlanner, rhocop bench and configuration
// files) like rhocop's own. This one hands each problem to branch and bound
// and counts the solves; a real one would plan its own way.
#include <rhocop/rhocop.hpp>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace {

class CountingPlanner final : public rhocop::CoveragePlanner {
 public:
  explicit CountingPlanner(std::shared_ptr<std::atomic<int>> solves)
      : solves_(std::move(solves)), inner_(rhocop::make_planner("bnb")) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "counting"; }
  [[nodiscard]] rhocop::PlanResult solve(const rhocop::ClusterProblem& problem,
                                         const rhocop::SolveLimits& limits) const override {
    ++*solves_;
    return inner_->solve(problem, limits);
  }

 private:
  std::shared_ptr<std::atomic<int>> solves_;
  std::unique_ptr<rhocop::CoveragePlanner> inner_;
};

}  // namespace

int main() {
  auto solves = std::make_shared<std::atomic<int>>(0);
  rhocop::register_planner("counting",
                           [solves] { return std::make_unique<CountingPlanner>(solves); });
  const rhocop::WorkspaceGrid world = rhocop::default_workspace();
  rhocop::MissionParams params;
  params.planner.planner = "counting";
  params.seed = 1;
  const rhocop::MissionRecord record =
      rhocop::run_mission(world, "default", rhocop::place_robots(world, 4, 1), params);
  const auto problems = rhocop::validate_run_record(rhocop::run_record_to_json(record), world);
  std::cout << "complete: " << record.metrics.complete << ", " << *solves << " solves, "
            << problems.size() << " problems in the record\n";
  return record.metrics.complete && *solves > 0 && problems.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
}
