#pragma once
/// @file
/// A horizon's cluster problems (Section IV-B): built from the global view
/// and the robots' roles, solved in parallel, and a plan request's plans
/// with their idle ticks moved to the end where that is safe.
#include <cstddef>
#include <span>
#include <vector>

#include "global/solve_pool.hpp"
#include "rhocop/core/types.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/planning/coverage_planner.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// Section IV-B: the problems, and the index of each one's cluster.
struct ClusterProblems {
  std::vector<ClusterProblem> problems;
  std::vector<std::size_t> cluster;
};

/// The longest any of `robots` takes for a move or a turn, in ticks.
int slowest_primitive(std::span<const PrimitiveDurations> durations, std::span<const int> robots);

/// One cluster problem per cluster with active robots: the utilities over
/// its box, the known-free cells no dormant or dropped robot holds, the
/// active robots' states (Eq. 11); for a plan request, each robot's
/// durations and the cells the others hold.
ClusterProblems build_problems(const GlobalView& view, std::span<const RobotState> states,
                               const HorizonPlan& plan, const GridArray<std::uint8_t>& blocked,
                               const GridArray<double>& utility,
                               std::span<const MotionModelKind> motions,
                               std::span<const PrimitiveCosts> costs,
                               std::span<const PrimitiveDurations> durations,
                               const PlanRequest* request, int steps,
                               const GlobalPlannerParams& params);

/// The cluster problems solved in parallel, each within the deterministic
/// budget, and their plans written into every robot's trajectory (the
/// others wait).
void solve_problems(const ClusterProblems& problems, HorizonPlan& plan,
                    std::span<const RobotState> states, const CoveragePlanner& planner,
                    SolvePool& pool, const GlobalPlannerParams& params,
                    const HorizonLimits& horizon);

/// A plan request's clusters, their idle ticks moved to the end where that
/// is still safe: it changes when the robots pass the cells the others
/// hold, and may cut short a primitive a robot was on its way through, so
/// each change is kept only when the cluster's problem accepts the plan.
void move_idle_ticks_to_end_where_safe(const ClusterProblems& problems, HorizonPlan& plan);

}  // namespace rhocop
