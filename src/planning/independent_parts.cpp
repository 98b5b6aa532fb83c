#include "rhocop/planning/independent_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>

#include "core/disjoint_sets.hpp"
#include "rhocop/core/error.hpp"

namespace rhocop {

namespace {

/// Robot `robot`'s reach: every allowed cell of the box within
/// `p.horizon` 4-connected moves of its start, each marked in `reached`
/// (box-relative, row-major) with the robot's index; a cell another robot
/// reached already joins the two in `groups`. Returns the bounding box of
/// the cells it reaches.
GridRect mark_reach(const ClusterProblem& p, std::size_t robot, std::vector<int>& reached,
                    std::vector<int>& depth, detail::DisjointSets& groups) {
  const auto index = [&](Cell c) {
    return static_cast<std::size_t>(c.y - p.box.y0) * static_cast<std::size_t>(p.box.width()) +
           static_cast<std::size_t>(c.x - p.box.x0);
  };
  const Cell start = p.starts[robot].cell;
  GridRect bounds{start.x, start.y, start.x, start.y};
  std::vector<Cell> visited;
  std::deque<Cell> todo;
  const auto visit = [&](Cell c, int d) {
    const std::size_t i = index(c);
    if (depth[i] != -1) {
      return;
    }
    depth[i] = d;
    visited.push_back(c);
    todo.push_back(c);
    if (reached[i] >= 0) {
      groups.unite(static_cast<std::size_t>(reached[i]), robot);
    }
    reached[i] = static_cast<int>(robot);
    bounds = bounds.united({c.x, c.y, c.x, c.y});
  };
  visit(start, 0);
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    const int d = depth[index(c)];
    if (d == p.horizon) {
      continue;
    }
    for (const Heading h : kHeadings) {
      const Cell next = step(c, h);
      if (p.is_allowed(next)) {
        visit(next, d + 1);
      }
    }
  }
  for (const Cell& c : visited) {
    depth[index(c)] = -1;
  }
  return bounds;
}

/// Every robot's reach bounds, and the groups (as representatives).
struct Reaches {
  std::vector<GridRect> bounds;
  std::vector<std::vector<std::size_t>> groups;
};

Reaches reaches_of(const ClusterProblem& p) {
  const std::size_t cells =
      static_cast<std::size_t>(p.box.width()) * static_cast<std::size_t>(p.box.height());
  std::vector<int> reached(cells, -1);
  std::vector<int> depth(cells, -1);
  detail::DisjointSets sets(p.starts.size());
  Reaches out;
  for (std::size_t r = 0; r < p.starts.size(); ++r) {
    out.bounds.push_back(mark_reach(p, r, reached, depth, sets));
  }
  std::vector<std::size_t> group_of(p.starts.size(), p.starts.size());
  for (std::size_t r = 0; r < p.starts.size(); ++r) {
    const std::size_t root = sets.find(r);
    if (group_of[root] == p.starts.size()) {
      group_of[root] = out.groups.size();
      out.groups.emplace_back();
    }
    out.groups[group_of[root]].push_back(r);
  }
  return out;
}

}  // namespace

std::vector<std::vector<std::size_t>> independent_groups(const ClusterProblem& p) {
  return reaches_of(p).groups;
}

namespace {

ClusterProblem part_within(const ClusterProblem& p, const std::vector<std::size_t>& robots,
                           const GridRect& box) {
  ClusterProblem part =
      ClusterProblem::empty_over(p.motion_model, p.horizon, p.map_width, p.map_height, box);
  part.costs = p.costs;
  const int dy = box.y0 - p.box.y0;
  const int dx = box.x0 - p.box.x0;
  part.utility = p.utility.block(dy, dx, box.height(), box.width());
  part.allowed = p.allowed.block(dy, dx, box.height(), box.width());
  for (const std::vector<Cell>& step : p.reserved) {
    std::vector<Cell>& kept = part.reserved.emplace_back();
    std::copy_if(step.begin(), step.end(), std::back_inserter(kept),
                 [&](const Cell& c) { return box.contains(c); });
  }
  for (const std::size_t r : robots) {
    part.starts.push_back(p.starts[r]);
    if (!p.robot_models.empty()) {
      part.robot_models.push_back(p.robot_models[r]);
    }
    if (!p.robot_durations.empty()) {
      part.robot_durations.push_back(p.robot_durations[r]);
    }
    if (!p.robot_costs.empty()) {
      part.robot_costs.push_back(p.robot_costs[r]);
    }
    const int headings = p.state_headings(r);
    if (!p.terminal.empty()) {
      part.terminal.emplace_back(p.terminal[r].block(dy, Eigen::Index{dx} * headings, box.height(),
                                                     Eigen::Index{box.width()} * headings));
    }
  }
  return part;
}

}  // namespace

ClusterProblem part_of(const ClusterProblem& p, const std::vector<std::size_t>& robots) {
  const Reaches reaches = reaches_of(p);
  GridRect box;
  for (const std::size_t r : robots) {
    if (r >= p.starts.size()) {
      throw Error(fmt::format("robot {}: the problem has {} robots", r, p.starts.size()));
    }
    box = box.united(reaches.bounds[r]);
  }
  return part_within(p, robots, box);
}

PlanResult solve_in_parts(const CoveragePlanner& planner, const ClusterProblem& problem,
                          const SolveLimits& limits) {
  check_cluster_problem(problem);
  const Reaches reaches = reaches_of(problem);
  if (reaches.groups.size() < 2) {
    return planner.solve(problem, limits);
  }
  PlanResult whole;
  whole.status = PlanStatus::optimal;
  whole.plan.resize(problem.starts.size());
  for (const std::vector<std::size_t>& group : reaches.groups) {
    GridRect box;
    for (const std::size_t r : group) {
      box = box.united(reaches.bounds[r]);
    }
    PlanResult part = planner.solve(part_within(problem, group, box), limits);
    whole.stats.solve_time_s += part.stats.solve_time_s;
    whole.stats.variables += part.stats.variables;
    whole.stats.constraints += part.stats.constraints;
    whole.stats.nodes += part.stats.nodes;
    whole.stats.fell_back = whole.stats.fell_back || part.stats.fell_back;
    if (!part || part.plan.size() != group.size()) {
      part.stats = whole.stats;
      part.plan.clear();
      return part;
    }
    if (part.status != PlanStatus::optimal) {
      whole.status = part.status;
      whole.message = part.message;
    }
    for (std::size_t j = 0; j < group.size(); ++j) {
      whole.plan[group[j]] = std::move(part.plan[j]);
    }
  }
  whole.objective = plan_objective(problem, whole.plan);
  return whole;
}

}  // namespace rhocop
