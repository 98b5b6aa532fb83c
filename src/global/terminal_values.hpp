#pragma once
/// @file
/// Terminal values toward work (ClusterProblem::terminal): shares guidance
/// sets them toward each robot's share, and the global planner's livelock
/// repair toward the nearest work where a policy sets none.
#include <span>

#include "rhocop/core/types.hpp"
#include "rhocop/global/guidance.hpp"
#include "rhocop/planning/cluster_problem.hpp"

namespace rhocop {

/// What a step of travel toward work is worth at the end of a horizon,
/// against Eq. 10's utilities and the move cost: at least 0.5, more where
/// the costs would outweigh it.
[[nodiscard]] double terminal_step_value(const GuidanceContext& context) noexcept;

/// Robot `robot` of `problem` (terminal values enabled) ends each state of
/// `reach` worth -step x its steps (steps_to_targets over `reach`, -1 for
/// none), every other state of the box as the worst.
void set_terminal_steps(ClusterProblem& problem, std::size_t robot,
                        const GridArray<std::int32_t>& steps, const GridRect& reach, double step);

/// Terminal values for every robot of `problem` (robot j is `robots[j]`)
/// toward the nearest of `targets`, turn-aware, or of `fallback` for a
/// robot with none of `targets` in reach: the livelock repair of a policy
/// that sets none (docs/algorithm.md, step 3). Robots with neither in
/// reach are left indifferent.
void value_last_states_toward(const GuidanceContext& context, std::span<const Cell> targets,
                              std::span<const Cell> fallback, std::span<const int> robots,
                              ClusterProblem& problem);

}  // namespace rhocop
