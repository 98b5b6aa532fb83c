#pragma once
/// @file
/// The planner seam: a cluster problem in, a plan out (the role OMPL's
/// base::Planner plays for motion planning).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/planning/cluster_problem.hpp"

namespace rhocop {

/// How a solve ended.
enum class PlanStatus : std::uint8_t {
  optimal,     ///< the plan's value is proven maximal
  feasible,    ///< a limit stopped the search; the plan is safe, maybe not optimal
  infeasible,  ///< no feasible plan exists
  timeout,     ///< a limit stopped the search before any plan was in hand
  error,       ///< the planner failed; `message` says why
};

/// "optimal", "feasible", "infeasible", "timeout" or "error".
[[nodiscard]] std::string_view plan_status_name(PlanStatus s) noexcept;

/// What a planner measured while solving.
struct PlanStatistics {
  double solve_time_s = 0.0;     ///< wall time of solve()
  std::int64_t variables = 0;    ///< Boolean variables (Z3) or 0
  std::int64_t constraints = 0;  ///< clauses and soft constraints (Z3) or 0
  std::int64_t nodes = 0;        ///< search nodes (branch and bound) or 0
  bool fell_back = false;        ///< the plan is the all-wait fallback
};

/// A planner's answer. Its plan, when there is one, has passed
/// check_cluster_plan().
struct PlanResult {
  PlanStatus status = PlanStatus::error;
  double objective = 0.0;        ///< plan_objective() of `plan`
  std::vector<Trajectory> plan;  ///< L + 1 states per robot, or empty
  PlanStatistics stats;
  std::string message;  ///< why, when the status is not optimal

  /// True when the result carries a plan to execute (optimal or feasible).
  explicit operator bool() const noexcept {
    return status == PlanStatus::optimal || status == PlanStatus::feasible;
  }
};

/// The deterministic budget a solve has unless told otherwise: branch-and-
/// bound nodes or Z3 rlimit units, a few seconds of search on one core.
inline constexpr std::uint64_t kDefaultSolveBudget = 2'000'000;

/// When a solve must stop. All limits that are given hold; a default
/// SolveLimits has the default budget and no deadline (reset
/// `resource_limit` for a search without any bound).
struct SolveLimits {
  /// Wall-clock deadline. Best effort: a planner checks it between steps of
  /// its search (Z3 only at its own safe points), so use `resource_limit`
  /// where reproducible bounds matter.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// A deterministic budget: Z3's rlimit units, or branch-and-bound nodes.
  /// The same problem and budget stop at the same point on every machine.
  std::optional<std::uint64_t> resource_limit = kDefaultSolveBudget;
  /// Cooperative cancellation from another thread.
  std::stop_token stop;
  /// A termination condition of the caller's, as OMPL's
  /// PlannerTerminationCondition: polled between steps of the search (Z3:
  /// every few milliseconds from a watching thread), true stops it. It may
  /// be called from several solves' threads at once.
  std::function<bool()> stop_when;

  /// A deadline `seconds` from now.
  static SolveLimits within(double seconds);

  /// True once a stop is requested, the deadline has passed or stop_when
  /// says so.
  [[nodiscard]] bool expired() const {
    return stop.stop_requested() || (deadline && std::chrono::steady_clock::now() >= *deadline) ||
           (stop_when && stop_when());
  }
};

/// A planner for one cluster and one horizon. solve() is const and keeps no
/// state between calls, so one planner may serve clusters on many threads.
class CoveragePlanner {
 public:
  CoveragePlanner() = default;
  CoveragePlanner(const CoveragePlanner&) = delete;
  CoveragePlanner& operator=(const CoveragePlanner&) = delete;
  virtual ~CoveragePlanner() = default;

  /// A short name: "z3", "bnb".
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;

  /// The deterministic budget (SolveLimits::resource_limit) a mission's
  /// solves get unless GlobalPlannerParams::solve_budget says otherwise:
  /// what this planner's unit of work (nodes, rlimit units) needs for
  /// plans as good as an unbounded search gives. kDefaultSolveBudget
  /// unless a planner knows better.
  [[nodiscard]] virtual std::uint64_t default_budget() const noexcept {
    return kDefaultSolveBudget;
  }

  /// Solves `problem` within `limits`. Throws Error when the problem is
  /// malformed (see check_cluster_problem); otherwise returns a result whose
  /// plan, if any, is valid.
  [[nodiscard]] virtual PlanResult solve(const ClusterProblem& problem,
                                         const SolveLimits& limits) const = 0;
};

/// Makes a new planner for each mission (or GlobalPlanner) that names it.
using PlannerFactory = std::function<std::unique_ptr<CoveragePlanner>()>;

/// Makes the planner `factory` builds available under `name` to
/// make_planner(), and so to every GlobalPlanner, mission, bench and
/// configuration file of this program (GlobalPlannerParams::planner). The
/// factory may capture the planner's options; its planners' solve() is
/// called from several threads at once. Thread-safe. Throws Error for an
/// empty factory, a name already taken (bnb and z3 are rhocop's), or a
/// name that is not 1-64 letters, digits, '-' and '_'.
void register_planner(std::string name, PlannerFactory factory);

/// The names make_planner() accepts: bnb, z3, then those registered.
[[nodiscard]] std::vector<std::string_view> planner_names();

/// A new planner called `name`; throws Error for an unknown name.
[[nodiscard]] std::unique_ptr<CoveragePlanner> make_planner(std::string_view name);

/// The planner rhocop uses unless told otherwise (see docs/experiments.md).
inline constexpr std::string_view kDefaultPlanner = "bnb";

}  // namespace rhocop
