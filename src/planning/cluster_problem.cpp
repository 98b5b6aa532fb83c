#include "rhocop/planning/cluster_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {
namespace {

/// The column of robot `robot`'s state `s` in its terminal table:
/// (x - box.x0) H + heading.
int terminal_column(const ClusterProblem& p, std::size_t robot, const RobotState& s) noexcept {
  const int headings = p.state_headings(robot);
  const int h = headings == 1 ? 0 : static_cast<int>(s.heading);
  return (s.cell.x - p.box.x0) * headings + h;
}

}  // namespace

ClusterProblem ClusterProblem::empty_over(MotionModelKind model, int horizon, int map_width,
                                          int map_height, GridRect box) {
  check_workspace_dimensions(map_width, map_height);
  if (box.empty() || box.intersected({0, 0, map_width - 1, map_height - 1}) != box) {
    throw Error(fmt::format("box [{}, {}, {}, {}] is not inside the {} x {} map", box.x0, box.y0,
                            box.x1, box.y1, map_width, map_height));
  }
  ClusterProblem p;
  p.motion_model = model;
  p.horizon = horizon;
  p.map_width = map_width;
  p.map_height = map_height;
  p.box = box;
  p.utility.setZero(box.height(), box.width());
  p.allowed.setOnes(box.height(), box.width());
  return p;
}

void ClusterProblem::set_utility(Cell c, double u) {
  if (!in_box(c)) {
    throw Error(fmt::format("cell ({}, {}) is outside the box", c.x, c.y));
  }
  utility(c.y - box.y0, c.x - box.x0) = u;
  allowed(c.y - box.y0, c.x - box.x0) = 1;
}

void ClusterProblem::forbid(Cell c) {
  if (!in_box(c)) {
    throw Error(fmt::format("cell ({}, {}) is outside the box", c.x, c.y));
  }
  utility(c.y - box.y0, c.x - box.x0) = 0.0;
  allowed(c.y - box.y0, c.x - box.x0) = 0;
}

void ClusterProblem::enable_terminal_values() {
  if (terminal.size() != starts.size()) {
    terminal.clear();
    for (std::size_t r = 0; r < starts.size(); ++r) {
      terminal.push_back(
          GridArray<double>::Zero(box.height(), Eigen::Index{box.width()} * state_headings(r)));
    }
  }
}

double ClusterProblem::terminal_value(std::size_t robot, const RobotState& s) const noexcept {
  if (robot >= terminal.size()) {
    return 0.0;
  }
  return terminal[robot](s.cell.y - box.y0, terminal_column(*this, robot, s));
}

void ClusterProblem::set_terminal_value(std::size_t robot, const RobotState& s, double v) {
  if (robot >= starts.size()) {
    throw Error(
        fmt::format("terminal value for robot {}: there are {} robots", robot, starts.size()));
  }
  if (!in_box(s.cell)) {
    throw Error(fmt::format("terminal value at ({}, {}): outside the box", s.cell.x, s.cell.y));
  }
  enable_terminal_values();
  terminal[robot](s.cell.y - box.y0, terminal_column(*this, robot, s)) = v;
}

namespace {

/// The reservations: none, or one list per step of cells in the map, none
/// of them a start (`starts`: cell -> robot).
void check_reservations(const ClusterProblem& p, const GridRect& map,
                        const std::unordered_map<Cell, std::size_t>& starts) {
  if (p.reserved.empty()) {
    return;
  }
  if (p.reserved.size() != static_cast<std::size_t>(p.horizon)) {
    throw Error(fmt::format("reservations for {} steps, horizon {}", p.reserved.size(), p.horizon));
  }
  for (std::size_t t = 0; t < p.reserved.size(); ++t) {
    for (const Cell& c : p.reserved[t]) {
      if (!map.contains(c)) {
        throw Error(fmt::format("step {}: reserved cell ({}, {}) is outside the {} x {} map", t + 1,
                                c.x, c.y, p.map_width, p.map_height));
      }
      if (const auto it = starts.find(c); it != starts.end()) {
        throw Error(
            fmt::format("step {}: robot {}'s start ({}, {}) is reserved, so it could not even wait",
                        t + 1, it->second, c.x, c.y));
      }
    }
  }
}

}  // namespace

void check_cluster_problem(const ClusterProblem& p) {
  if (p.horizon < 1 || p.horizon > limits::kMaxHorizon) {
    throw Error(fmt::format("horizon {}: must be in 1..{}", p.horizon, limits::kMaxHorizon));
  }
  check_workspace_dimensions(p.map_width, p.map_height);
  const GridRect map{0, 0, p.map_width - 1, p.map_height - 1};
  if (p.box.empty() || p.box.intersected(map) != p.box) {
    throw Error(fmt::format("box [{}, {}, {}, {}] is not a non-empty part of the {} x {} map",
                            p.box.x0, p.box.y0, p.box.x1, p.box.y1, p.map_width, p.map_height));
  }
  if (p.utility.rows() != p.box.height() || p.utility.cols() != p.box.width() ||
      p.allowed.rows() != p.box.height() || p.allowed.cols() != p.box.width()) {
    throw Error("utility and allowed arrays do not match the box");
  }
  if (!p.robot_models.empty() && p.robot_models.size() != p.starts.size()) {
    throw Error(fmt::format("{} robot motion models for {} robots", p.robot_models.size(),
                            p.starts.size()));
  }
  if (!p.robot_durations.empty() && p.robot_durations.size() != p.starts.size()) {
    throw Error(
        fmt::format("{} robot durations for {} robots", p.robot_durations.size(), p.starts.size()));
  }
  std::int64_t longest = 1;
  for (std::size_t r = 0; r < p.robot_durations.size(); ++r) {
    const PrimitiveDurations& d = p.robot_durations[r];
    for (const auto& [what, ticks] :
         {std::pair{"move", d.forward}, std::pair{"rotation", d.rotate}}) {
      if (ticks < 1 || ticks > kMaxPrimitiveTicks) {
        throw Error(fmt::format("robot {}'s {} takes {} ticks: must be 1..{}", r, what, ticks,
                                kMaxPrimitiveTicks));
      }
      longest = std::max<std::int64_t>(longest, ticks);
    }
  }
  const bool any_turtlebot = p.motion_model == MotionModelKind::turtlebot ||
                             std::ranges::count(p.robot_models, MotionModelKind::turtlebot) > 0;
  const std::int64_t headings = any_turtlebot ? 4 : 1;
  // A primitive of d ticks adds d - 1 states on the way (at most four
  // primitives leave a state).
  const std::int64_t pairs = std::int64_t{p.box.width()} * p.box.height() * headings *
                             (1 + 4 * (longest - 1)) * (p.horizon + 1);
  if (pairs > limits::kMaxPlanningStates) {
    throw LimitError(
        fmt::format("a {} x {} box over {} steps has {} (state, step) pairs, over the "
                    "limit of {}",
                    p.box.width(), p.box.height(), p.horizon, pairs, limits::kMaxPlanningStates));
  }
  if (!p.utility.isFinite().all()) {
    throw Error("a utility is not a finite number");
  }
  if (!p.robot_costs.empty() && p.robot_costs.size() != p.starts.size()) {
    throw Error(fmt::format("{} robot costs for {} robots", p.robot_costs.size(), p.starts.size()));
  }
  static_cast<void>(MotionModel(p.motion_model, p.costs));  // checks the costs
  for (std::size_t r = 0; r < p.robot_costs.size(); ++r) {
    try {
      static_cast<void>(p.model(r));
    } catch (const Error& e) {
      throw Error(fmt::format("robot {}: {}", r, e.what()));
    }
  }
  if (p.starts.empty()) {
    throw Error("no robots");
  }
  if (p.starts.size() > static_cast<std::size_t>(limits::kMaxClusterRobots)) {
    throw Error(fmt::format("{} robots exceed the limit of {} per cluster", p.starts.size(),
                            limits::kMaxClusterRobots));
  }
  if (!p.terminal.empty()) {
    if (p.terminal.size() != p.starts.size()) {
      throw Error(
          fmt::format("{} terminal tables for {} robots", p.terminal.size(), p.starts.size()));
    }
    for (std::size_t r = 0; r < p.terminal.size(); ++r) {
      if (p.terminal[r].rows() != p.box.height() ||
          p.terminal[r].cols() != std::int64_t{p.box.width()} * p.state_headings(r)) {
        throw Error(fmt::format("robot {}'s terminal table does not match the box", r));
      }
      if (!p.terminal[r].isFinite().all()) {
        throw Error(fmt::format("robot {}: a terminal value is not a finite number", r));
      }
    }
  }
  std::unordered_map<Cell, std::size_t> taken;
  for (std::size_t r = 0; r < p.starts.size(); ++r) {
    const Cell c = p.starts[r].cell;
    if (!p.in_box(c)) {
      throw Error(fmt::format("robot {} starts at ({}, {}), outside the box", r, c.x, c.y));
    }
    if (!p.is_allowed(c)) {
      throw Error(fmt::format("robot {} starts at ({}, {}), a forbidden cell", r, c.x, c.y));
    }
    if (const auto [it, fresh] = taken.emplace(c, r); !fresh) {
      throw Error(fmt::format("robots {} and {} both start at ({}, {})", it->second, r, c.x, c.y));
    }
  }
  check_reservations(p, map, taken);
}

std::vector<Trajectory> all_wait_plan(const ClusterProblem& p) {
  std::vector<Trajectory> plan;
  plan.reserve(p.starts.size());
  for (const RobotState& s : p.starts) {
    plan.emplace_back(static_cast<std::size_t>(p.horizon) + 1, s);
  }
  return plan;
}

double plan_objective(const ClusterProblem& p, const std::vector<Trajectory>& plan) {
  std::unordered_set<Cell> starts;
  for (const RobotState& s : p.starts) {
    starts.insert(s.cell);
  }
  std::unordered_set<Cell> credited;
  double utility = 0.0;
  double cost = 0.0;
  double terminal = 0.0;
  for (std::size_t r = 0; r < plan.size(); ++r) {
    const Trajectory& trajectory = plan[r];
    const MotionModel model = p.model(r);
    if (!trajectory.empty() && p.in_box(trajectory.back().cell)) {
      terminal += p.terminal_value(r, trajectory.back());
    }
    for (std::size_t t = 1; t < trajectory.size(); ++t) {
      const Cell c = trajectory[t].cell;
      if (!starts.contains(c) && credited.insert(c).second) {
        utility += p.utility_of(c).value_or(0.0);
      }
      if (const auto primitive = model.primitive_between(trajectory[t - 1], trajectory[t])) {
        cost += model.cost(*primitive);
      }
    }
  }
  // The inputs are decimals: drop the binary noise below 1e-9 so that equal
  // plans print equal values.
  return std::round((utility - cost + terminal) * 1e9) / 1e9;
}

std::vector<std::string> check_cluster_plan(const ClusterProblem& p,
                                            const std::vector<Trajectory>& plan) {
  std::vector<std::string> problems;
  const auto length = static_cast<std::size_t>(p.horizon) + 1;
  if (plan.size() != p.starts.size()) {
    problems.push_back(fmt::format("{} trajectories for {} robots", plan.size(), p.starts.size()));
    return problems;
  }
  for (std::size_t r = 0; r < plan.size(); ++r) {
    const Trajectory& tr = plan[r];
    const MotionModel model = p.model(r);
    const MotionModelKind kind = p.model_kind(r);
    if (tr.size() != length) {
      problems.push_back(
          fmt::format("robot {}: {} states, horizon {} needs {}", r, tr.size(), p.horizon, length));
      return problems;
    }
    if (tr[0].cell != p.starts[r].cell ||
        (model.has_heading() && tr[0].heading != p.starts[r].heading)) {
      problems.push_back(fmt::format("robot {}: starts at {}, not at its start {}", r,
                                     state_text(tr[0], kind), state_text(p.starts[r], kind)));
    }
    for (std::size_t t = 0; t < length; ++t) {
      if (!p.is_allowed(tr[t].cell)) {
        problems.push_back(
            fmt::format("robot {} at t={}: {} is {}", r, t, state_text(tr[t], kind),
                        p.in_box(tr[t].cell) ? "a forbidden cell" : "outside the box"));
      }
      if (t > 0 && !model.primitive_between(tr[t - 1], tr[t])) {
        problems.push_back(fmt::format("robot {} t={}->{}: {} -> {} is no primitive of {}", r,
                                       t - 1, t, state_text(tr[t - 1], kind),
                                       state_text(tr[t], kind), motion_model_name(kind)));
      }
    }
  }
  if (!problems.empty()) {
    return problems;
  }
  // swept[r][t]: what robot r holds during step t - 1 -> t. A change of
  // state at t is a primitive of d ticks that began at t - d, the robot
  // holding its pre-state and sweeping its cells all that while.
  std::vector<std::vector<SweptCells>> swept(plan.size(), std::vector<SweptCells>(length));
  for (std::size_t r = 0; r < plan.size(); ++r) {
    const Trajectory& tr = plan[r];
    const MotionModel model = p.model(r);
    const PrimitiveDurations durations = p.durations_of(r);
    for (std::size_t t = 1; t < length; ++t) {
      swept[r][t] = {{tr[t - 1].cell, tr[t - 1].cell}, 1};
    }
    for (std::size_t t = 1; t < length; ++t) {
      const Primitive primitive = *model.primitive_between(tr[t - 1], tr[t]);
      if (primitive.action == Action::wait) {
        continue;
      }
      const auto ticks = static_cast<std::size_t>(durations.ticks(primitive));
      bool held = ticks <= t;
      for (std::size_t k = t - std::min(ticks, t); held && k + 1 < t; ++k) {
        held = tr[k].cell == tr[t - 1].cell &&
               (!model.has_heading() || tr[k].heading == tr[t - 1].heading);
      }
      if (!held) {
        problems.push_back(fmt::format(
            "robot {} t={}->{}: {} takes {} ticks, but the robot did not hold {} from t={}", r,
            t - 1, t, model.name(primitive), ticks, state_text(tr[t - 1], p.model_kind(r)),
            static_cast<std::int64_t>(t) - static_cast<std::int64_t>(ticks)));
        continue;
      }
      for (std::size_t k = t + 1 - ticks; k <= t; ++k) {
        swept[r][k] = model.intermediate(tr[t - 1], primitive);
      }
    }
  }
  if (!problems.empty()) {
    return problems;
  }
  for (std::size_t t = 1; t < length; ++t) {
    std::unordered_map<Cell, std::size_t> owner;
    if (!p.reserved.empty()) {
      for (const Cell& c : p.reserved[t - 1]) {
        owner.emplace(c, plan.size());
      }
    }
    for (std::size_t r = 0; r < plan.size(); ++r) {
      for (const Cell& c : swept[r][t].span()) {
        const auto [it, fresh] = owner.emplace(c, r);
        if (!fresh && it->second == plan.size()) {
          problems.push_back(fmt::format("t={}->{}: robot {} occupies or sweeps reserved ({}, {})",
                                         t - 1, t, r, c.x, c.y));
        } else if (!fresh && it->second != r) {
          problems.push_back(fmt::format("t={}->{}: robots {} and {} both occupy or sweep ({}, {})",
                                         t - 1, t, it->second, r, c.x, c.y));
        }
      }
    }
  }
  return problems;
}

}  // namespace rhocop
