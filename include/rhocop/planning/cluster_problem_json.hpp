#pragma once
/// @file
/// The file forms `rhocop-cluster-problem/1` and `rhocop-cluster-plan/1`
/// (docs/cluster-planner.md; the contract is the project's spec).

#include <filesystem>
#include <string>
#include <string_view>

#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop {

/// Parses a `rhocop-cluster-problem/1` document. Throws ParseError naming
/// the source and the field (or the line and column of a JSON syntax error)
/// for anything malformed, including what check_cluster_problem() refuses.
[[nodiscard]] ClusterProblem parse_cluster_problem(std::string_view json,
                                                   const std::string& source);

/// Reads and parses a problem file.
[[nodiscard]] ClusterProblem load_cluster_problem(const std::filesystem::path& path);

/// The problem as a `rhocop-cluster-problem/1` document (cells outside the
/// box are written as null).
[[nodiscard]] std::string cluster_problem_to_json(const ClusterProblem& problem);

/// The result as a `rhocop-cluster-plan/1` document, with the planner's
/// name and statistics added.
[[nodiscard]] std::string cluster_plan_to_json(const ClusterProblem& problem,
                                               const PlanResult& result, std::string_view planner);

}  // namespace rhocop
