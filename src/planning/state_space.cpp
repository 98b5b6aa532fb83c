#include "planning/state_space.hpp"

#include <algorithm>

#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop::detail {

StateSpace::StateSpace(const ClusterProblem& problem, MotionModelKind kind,
                       PrimitiveDurations durations, PrimitiveCosts costs)
    : box_(problem.box),
      width_(problem.box.width()),
      height_(problem.box.height()),
      headings_(kind == MotionModelKind::turtlebot ? 4 : 1) {
  const MotionModel model(kind, costs);
  const double wait_cost = model.cost({Action::wait, Heading::north});
  // Per state its moves; the states on the way are added as they are met.
  std::vector<std::vector<Move>> out(static_cast<std::size_t>(resting_count()));
  for (int s = 0; s < resting_count(); ++s) {
    const RobotState from = state_at(s, Heading::north);
    if (!problem.is_allowed(from.cell)) {
      continue;
    }
    for (const Primitive& p : model.applicable(from)) {
      const RobotState to = model.post(from, p);
      if (!problem.is_allowed(to.cell)) {
        continue;
      }
      const bool moves = p.action == Action::move;
      const Move last{p, state_index(to), model.cost(p), moves};
      const int ticks = p.action == Action::wait ? 1 : durations.ticks(p);
      int at = s;
      for (int k = 1; k < ticks; ++k) {
        const int next = state_count();
        on_the_way_.push_back({s, moves ? cell_index(to.cell) : -1});
        out[static_cast<std::size_t>(at)].push_back({p, next, wait_cost, false});
        out.emplace_back();
        at = next;
      }
      out[static_cast<std::size_t>(at)].push_back(last);
    }
  }
  const auto n = static_cast<std::size_t>(state_count());
  first_move_.assign(n + 1, 0);
  std::vector<std::vector<int>> incoming(n);
  for (std::size_t s = 0; s < n; ++s) {
    first_move_[s] = moves_.size();
    for (const Move& m : out[s]) {
      moves_.push_back(m);
      incoming[static_cast<std::size_t>(m.next)].push_back(static_cast<int>(s));
    }
  }
  first_move_[n] = moves_.size();
  first_pred_.assign(n + 1, 0);
  for (std::size_t s = 0; s < n; ++s) {
    first_pred_[s] = preds_.size();
    preds_.insert(preds_.end(), incoming[s].begin(), incoming[s].end());
  }
  first_pred_[n] = preds_.size();
}

std::vector<std::vector<int>> StateSpace::reachable_layers(int start, int horizon) const {
  std::vector<std::vector<int>> layers{{start}};
  std::vector<std::uint8_t> in_layer(static_cast<std::size_t>(state_count()), 0);
  for (int t = 1; t <= horizon; ++t) {
    std::vector<int> next;
    for (int s : layers.back()) {
      for (const Move& m : moves(s)) {
        if (in_layer[static_cast<std::size_t>(m.next)] == 0) {
          in_layer[static_cast<std::size_t>(m.next)] = 1;
          next.push_back(m.next);
        }
      }
    }
    for (int s : next) {
      in_layer[static_cast<std::size_t>(s)] = 0;
    }
    std::sort(next.begin(), next.end());
    layers.push_back(std::move(next));
  }
  return layers;
}

namespace {

/// What a robot's state space depends on.
struct Kind {
  MotionModelKind motion;
  PrimitiveDurations durations;
  PrimitiveCosts costs;
  friend bool operator==(const Kind& a, const Kind& b) {
    return a.motion == b.motion && a.durations == b.durations && a.costs.move == b.costs.move &&
           a.costs.rotate == b.costs.rotate && a.costs.wait == b.costs.wait;
  }
};

}  // namespace

RobotSpaces::RobotSpaces(const ClusterProblem& problem) {
  // Grid robots' rotations never happen: their durations are not told apart.
  const auto key = [&](std::size_t r) {
    PrimitiveDurations d = problem.durations_of(r);
    d.wait = 1;
    if (problem.model_kind(r) == MotionModelKind::grid) {
      d.rotate = 1;
    }
    return Kind{problem.model_kind(r), d, problem.costs_of(r)};
  };
  std::vector<Kind> kinds;
  for (std::size_t r = 0; r < problem.starts.size(); ++r) {
    const Kind kind = key(r);
    auto it = std::find(kinds.begin(), kinds.end(), kind);
    if (it == kinds.end()) {
      spaces_.emplace_back(problem, kind.motion, kind.durations, kind.costs);
      it = kinds.insert(kinds.end(), kind);
    }
    space_of_.push_back(static_cast<std::size_t>(it - kinds.begin()));
  }
  if (spaces_.empty()) {
    spaces_.emplace_back(problem, problem.motion_model, PrimitiveDurations{}, problem.costs);
  }
}

std::vector<double> cell_gains(const ClusterProblem& problem, const StateSpace& space) {
  std::vector<double> gains(static_cast<std::size_t>(space.cell_count()), 0.0);
  for (int c = 0; c < space.cell_count(); ++c) {
    gains[static_cast<std::size_t>(c)] = problem.utility_of(space.cell_at(c)).value_or(0.0);
  }
  for (const RobotState& s : problem.starts) {
    gains[static_cast<std::size_t>(space.cell_index(s.cell))] = 0.0;
  }
  return gains;
}

std::vector<Trajectory> trajectories_from_states(const ClusterProblem& problem,
                                                 const RobotSpaces& spaces,
                                                 const std::vector<std::vector<int>>& states) {
  std::vector<Trajectory> plan;
  plan.reserve(states.size());
  for (std::size_t r = 0; r < states.size(); ++r) {
    Trajectory trajectory;
    trajectory.reserve(states[r].size());
    for (int s : states[r]) {
      trajectory.push_back(spaces.of(r).state_at(s, problem.starts[r].heading));
    }
    plan.push_back(std::move(trajectory));
  }
  return plan;
}

bool refuse_invalid_plan(const ClusterProblem& problem, PlanResult& result) {
  if (result.plan.empty()) {
    return false;
  }
  const auto problems = check_cluster_plan(problem, result.plan);
  if (problems.empty()) {
    return false;
  }
  result.message += result.message.empty() ? "" : "; ";
  result.message += "the planner's plan failed the validity check: " + problems.front();
  result.status = PlanStatus::error;
  result.plan = all_wait_plan(problem);
  result.stats.fell_back = true;
  return true;
}

void finish_result(const ClusterProblem& problem, PlanResult& result,
                   std::chrono::steady_clock::time_point started) {
  // Nothing trustworthy in hand: the all-wait plan is always safe. A plan
  // that fails its own check is a planner bug and says so (status error),
  // never passes for a feasible plan; no plan at all after a limit is a
  // timeout.
  if (result.plan.empty()) {
    if (result.status == PlanStatus::optimal || result.status == PlanStatus::feasible) {
      result.status = PlanStatus::timeout;
    }
    result.plan = all_wait_plan(problem);
    result.stats.fell_back = true;
  } else {
    refuse_invalid_plan(problem, result);
  }
  result.objective = plan_objective(problem, result.plan);
  result.stats.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace rhocop::detail
