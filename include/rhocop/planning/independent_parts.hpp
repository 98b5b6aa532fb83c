#pragma once
/// @file
/// A cluster problem cut into the parts its robots cannot reach across:
/// an exact decomposition (docs/cluster-planner.md, "Independent parts").
/// Two robots that cannot reach a common cell within the horizon cannot
/// collide, cannot sweep a cell the other uses and never both cover a
/// cell, and their terminal values are their own, so the best plan of the
/// whole is the best plan of each part side by side. Box merging (IV-A3)
/// chains robots far apart into one cluster on a crowded map; cut apart,
/// such a cluster costs the sum of its parts' searches, not their product.

#include <cstddef>
#include <vector>

#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop {

/// The robots of `p`, as indices into `p.starts`, grouped so that no robot
/// of one group can reach, within `p.horizon` moves through the allowed
/// cells of the box, a cell that a robot of another group can reach. Each
/// group sorted, groups ordered by their first robot. The problem must
/// pass check_cluster_problem().
[[nodiscard]] std::vector<std::vector<std::size_t>> independent_groups(const ClusterProblem& p);

/// The problem of `robots` alone (a group of independent_groups()), over
/// the smallest box holding every cell they can reach: the same horizon,
/// costs, utilities and allowed cells, and their terminal values, robot j
/// of the part being robots[j].
[[nodiscard]] ClusterProblem part_of(const ClusterProblem& p,
                                     const std::vector<std::size_t>& robots);

/// Solves `problem` part by part with `planner`, each part within
/// `limits`, and joins the parts' plans: the plan of the whole, its
/// objective, the statistics summed, and the status optimal only when
/// every part's is. A part without a plan (infeasible, timed out, failed)
/// leaves the whole without one, with that part's status and message. A
/// problem of one part is solved as it is.
[[nodiscard]] PlanResult solve_in_parts(const CoveragePlanner& planner,
                                        const ClusterProblem& problem, const SolveLimits& limits);

}  // namespace rhocop
