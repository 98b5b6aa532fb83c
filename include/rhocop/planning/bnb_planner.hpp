#pragma once
/// @file
/// Exact branch and bound over joint primitives.

#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop {

/// Depth-first search over the robots' primitives, step by step and robot
/// by robot, rejecting any primitive that shares or sweeps a cell with a
/// robot already placed at that step. A branch is cut when its value so
/// far plus an upper bound on what the robots can still collect cannot beat
/// the best plan found. The bound is each robot's best value-to-go alone,
/// a dynamic programme over (step, state, last cell left) in which waiting,
/// rotating and stepping straight back earn nothing. Exact when it
/// finishes; on a limit, the best plan found is returned as feasible.
/// Limits are checked only once the first dive (children best first,
/// robots x L nodes) has reached a complete plan, so a plan at least as good
/// as that greedy one is always in hand. `resource_limit` counts search
/// nodes.
/// Branch and bound's budget in a mission: 100,000 nodes. Its first dives
/// find plans as good as the proof of optimality that a 2,000,000-node
/// budget often completes (held-out and peer missions: the same total
/// horizon length to within 1 %), in a fraction of the time on dense
/// clusters (docs/experiments.md, 2026-12-15).
inline constexpr std::uint64_t kBnbMissionBudget = 100'000;

class BranchAndBoundPlanner final : public CoveragePlanner {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "bnb"; }
  [[nodiscard]] std::uint64_t default_budget() const noexcept override { return kBnbMissionBudget; }
  [[nodiscard]] PlanResult solve(const ClusterProblem& problem,
                                 const SolveLimits& limits) const override;
};

}  // namespace rhocop
