#pragma once
/// @file
/// The reference planner: the cluster problem as a weighted MaxSAT problem
/// for Z3's Optimize.

#include <cstddef>
#include <string>

#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop {

struct Z3PlannerOptions {
  /// Z3's `opt.maxsat_engine`: "wmax", "maxres" (Z3's own default),
  /// "pd-maxres" or "sortmax", the engines Z3 4.8 knows (any other it
  /// would replace by maxres with a warning on stderr: the constructor
  /// refuses it instead). wmax measured 2.5-10x faster on cluster problems,
  /// with better plans when a limit stops it (docs/benchmarks.md).
  std::string maxsat_engine = "wmax";
  /// Z3's `memory_max_size` in MiB: past it a solve ends with an error
  /// (and the all-wait plan) instead of exhausting the machine; 0 for no
  /// bound, else at least kMinZ3MemoryMib. Z3 keeps one such bound for the
  /// whole process: constructing a planner sets it for every Z3 solve in
  /// the program, the host's too.
  std::size_t memory_limit_mib = 4096;
};

/// The smallest Z3 memory bound: below what a fresh context needs, Z3
/// crashes (a 2 or 8 MiB bound did) rather than report.
inline constexpr std::size_t kMinZ3MemoryMib = 64;

/// One-hot Booleans per robot, step and reachable state, exactly one true
/// per robot and step, a backward transition clause per state (Eq. 12),
/// binary clauses for shared, swapped and followed cells (Eq. 13), and the
/// objective as soft constraints: a credit per cell worth its scaled
/// utility, and a penalty per robot and step for moving or rotating. A
/// fresh z3::context per solve, so solves run in parallel. `resource_limit`
/// is Z3's rlimit; the deadline is checked while the encoding is built,
/// and a watch thread interrupts Z3 at it, since Z3 checks its own timeout
/// only now and then. When a limit stops Z3 before it has a model, the plan
/// is branch and bound's greedy first dive (status feasible, the message
/// says so) rather than the all-wait plan. Throws Error for a memory bound
/// below kMinZ3MemoryMib and for a MaxSAT engine Z3 does not know, before
/// Z3 is called.
class Z3Planner final : public CoveragePlanner {
 public:
  explicit Z3Planner(Z3PlannerOptions options = {});

  [[nodiscard]] std::string_view name() const noexcept override { return "z3"; }
  [[nodiscard]] PlanResult solve(const ClusterProblem& problem,
                                 const SolveLimits& limits) const override;

 private:
  Z3PlannerOptions options_;
};

}  // namespace rhocop
