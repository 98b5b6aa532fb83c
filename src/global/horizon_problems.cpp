#include "global/horizon_problems.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <functional>
#include <iterator>

#include "global/plan_shaping.hpp"
#include "planning/state_space.hpp"
#include "rhocop/core/logging.hpp"
#include "rhocop/planning/independent_parts.hpp"

namespace rhocop {

namespace {

/// What the robots outside a plan request hold in each of the horizon's
/// ticks inside `box` (ClusterProblem::reserved). A robot stays parked
/// where its plan ends until its next plan, so the last tick also reserves
/// every cell the others will hold after the horizon: no plan ends where
/// another robot is still to come.
std::vector<std::vector<Cell>> reserved_in(const PlanRequest& request, const GridRect& box,
                                           int length) {
  std::vector<std::vector<Cell>> out;
  if (request.held.empty()) {
    return out;
  }
  const auto in_box = [&](const std::vector<Cell>& held, std::vector<Cell>& into) {
    std::copy_if(held.begin(), held.end(), std::back_inserter(into),
                 [&](const Cell& c) { return box.contains(c); });
  };
  for (int t = 1; t <= length; ++t) {
    in_box(request.held[std::min(static_cast<std::size_t>(t), request.held.size()) - 1],
           out.emplace_back());
  }
  for (std::size_t t = static_cast<std::size_t>(length); t < request.held.size(); ++t) {
    in_box(request.held[t], out.back());
  }
  std::sort(out.back().begin(), out.back().end());
  out.back().erase(std::unique(out.back().begin(), out.back().end()), out.back().end());
  return out;
}

}  // namespace

int slowest_primitive(std::span<const PrimitiveDurations> durations, std::span<const int> robots) {
  int slowest = 1;
  if (durations.empty()) {
    return slowest;
  }
  for (const int r : robots) {
    const PrimitiveDurations& d = durations[static_cast<std::size_t>(r)];
    slowest = std::max({slowest, d.forward, d.rotate});
  }
  return slowest;
}

ClusterProblems build_problems(const GlobalView& view, std::span<const RobotState> states,
                               const HorizonPlan& plan, const GridArray<std::uint8_t>& blocked,
                               const GridArray<double>& utility,
                               std::span<const MotionModelKind> motions,
                               std::span<const PrimitiveCosts> costs,
                               std::span<const PrimitiveDurations> durations,
                               const PlanRequest* request, int steps,
                               const GlobalPlannerParams& params) {
  const bool mixed = std::ranges::adjacent_find(motions, std::not_equal_to<>{}) != motions.end();
  GridArray<std::uint8_t> still = blocked;
  for (const ClusterAssignment& a : plan.clusters) {
    for (int r : a.dormant) {
      const Cell c = states[static_cast<std::size_t>(r)].cell;
      still(c.y, c.x) = 1;
    }
  }
  ClusterProblems out;
  for (std::size_t k = 0; k < plan.clusters.size(); ++k) {
    const ClusterAssignment& a = plan.clusters[k];
    if (a.active.empty()) {
      continue;
    }
    const MotionModelKind first = motions[static_cast<std::size_t>(a.active.front())];
    // A request's clusters each plan L steps of their own slowest robot.
    const int length = request != nullptr
                           ? std::min(steps * slowest_primitive(durations, a.active), plan.length)
                           : plan.length;
    ClusterProblem p =
        ClusterProblem::empty_over(first, length, view.width(), view.height(), a.box);
    p.costs = params.costs;
    for (int y = a.box.y0; y <= a.box.y1; ++y) {
      for (int x = a.box.x0; x <= a.box.x1; ++x) {
        if (view.known_free({x, y}) && still(y, x) == 0) {
          p.set_utility({x, y}, utility(y, x));
        } else {
          p.forbid({x, y});
        }
      }
    }
    for (int r : a.active) {
      p.starts.push_back(states[static_cast<std::size_t>(r)]);
      if (mixed) {
        p.robot_models.push_back(motions[static_cast<std::size_t>(r)]);
      }
      if (!costs.empty()) {
        p.robot_costs.push_back(costs[static_cast<std::size_t>(r)]);
      }
      if (!durations.empty()) {
        p.robot_durations.push_back(durations[static_cast<std::size_t>(r)]);
      }
    }
    if (request != nullptr) {
      p.reserved = reserved_in(*request, a.box, length);
    }
    out.cluster.push_back(k);
    out.problems.push_back(std::move(p));
  }
  return out;
}

void solve_problems(const ClusterProblems& problems, HorizonPlan& plan,
                    std::span<const RobotState> states, const CoveragePlanner& planner,
                    SolvePool& pool, const GlobalPlannerParams& params,
                    const HorizonLimits& horizon) {
  std::vector<PlanResult> results(problems.problems.size());
  pool.run(problems.problems.size(), [&](std::size_t i) {
    SolveLimits limits = SolveLimits::within(params.solve_time_limit_s);
    if (horizon.deadline) {
      limits.deadline = std::min(*limits.deadline, *horizon.deadline);
    }
    limits.resource_limit = params.solve_budget.value_or(planner.default_budget());
    limits.stop = horizon.stop;
    limits.stop_when = horizon.stop_when;
    results[i] = solve_in_parts(planner, problems.problems[i], limits);
    // Whatever planner solved it (a user's too), a plan that breaks its
    // problem's rules is never executed: the cluster waits.
    if (detail::refuse_invalid_plan(problems.problems[i], results[i])) {
      logger()->warn("a cluster of {} robots waits: {}", problems.problems[i].starts.size(),
                     results[i].message);
    }
  });
  plan.trajectories.reserve(states.size());
  for (const RobotState& st : states) {
    plan.trajectories.emplace_back(static_cast<std::size_t>(plan.length) + 1, st);
  }
  const auto log = logger();
  for (std::size_t i = 0; i < results.size(); ++i) {
    ClusterAssignment& a = plan.clusters[problems.cluster[i]];
    const PlanResult& result = results[i];
    if (log->should_log(spdlog::level::debug)) {
      log->debug("cluster of {} robots ({} active): {}, {} nodes, {} Z3 variables, {:.4f} s{}{}",
                 a.robots.size(), a.active.size(), plan_status_name(result.status),
                 result.stats.nodes, result.stats.variables, result.stats.solve_time_s,
                 result.stats.fell_back ? ", fell back to waiting" : "",
                 result.message.empty() ? "" : ": " + result.message);
    }
    a.status = result.status;
    // No plan at all (a planner that found none) leaves the cluster waiting too.
    a.fell_back = result.stats.fell_back || result.plan.empty();
    plan.fallbacks += result.status == PlanStatus::optimal ? 0 : 1;
    if (!result.plan.empty()) {
      for (std::size_t j = 0; j < a.active.size(); ++j) {
        plan.trajectories[static_cast<std::size_t>(a.active[j])] = result.plan[j];
      }
    }
  }
}

void move_idle_ticks_to_end_where_safe(const ClusterProblems& problems, HorizonPlan& plan) {
  for (std::size_t i = 0; i < problems.problems.size(); ++i) {
    const ClusterProblem& problem = problems.problems[i];
    const ClusterAssignment& a = plan.clusters[problems.cluster[i]];
    std::vector<Trajectory> active = trajectories_of(plan, a.active);
    std::vector<Trajectory> compacted = active;
    compact_idle_steps(compacted);
    if (check_cluster_plan(problem, compacted).empty()) {
      active = std::move(compacted);
    }
    // Then robot by robot: an optimum often has one robot wait for nothing
    // while the others move (waiting is free). Each tick a robot keeps its
    // state is cut from its plan, its later states a tick earlier, when
    // the problem still accepts it.
    for (Trajectory& tr : active) {
      for (std::size_t t = 1; t < tr.size(); ++t) {
        while (tr[t] == tr[t - 1] &&
               std::any_of(tr.begin() + static_cast<std::ptrdiff_t>(t), tr.end(),
                           [&](const RobotState& x) { return x != tr[t]; })) {
          const Trajectory before = tr;
          tr.erase(tr.begin() + static_cast<std::ptrdiff_t>(t));
          tr.push_back(tr.back());
          if (!check_cluster_plan(problem, active).empty()) {
            tr = before;
            break;
          }
        }
      }
    }
    put_trajectories(plan, a.active, std::move(active));
  }
}

}  // namespace rhocop
