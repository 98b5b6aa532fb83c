#pragma once
// Random small cluster problems, and an exhaustive planner to check the
// real ones against: it tries every joint sequence of primitives, pruning
// only what collides, and shares no code with them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "rhocop/core/random.hpp"
#include "rhocop/planning/cluster_problem.hpp"

namespace rhocop::test {

struct RandomProblemParams {
  MotionModelKind model = MotionModelKind::grid;
  int robots = 2;
  int horizon = 3;
  int max_side = 5;       ///< the box's sides are 2..max_side
  bool terminal = false;  ///< random terminal values, most of them <= 0
  /// Each robot turtlebot or grid at random, with costs of its own
  /// (robot_models, robot_costs).
  bool mixed = false;
  bool slow = false;  ///< moves and rotations of 1 to 3 ticks at random (robot_durations)
  /// Up to two reserved cells of the box at each step, never a start
  /// (ClusterProblem::reserved): robots outside the problem passing by.
  bool reserved = false;
};

/// A random problem: a box inside a slightly larger map, decimal utilities
/// (a few negative, about one cell in seven forbidden), random costs.
inline ClusterProblem random_problem(const RandomProblemParams& params, std::uint64_t seed) {
  Rng rng(seed);
  const auto pick = [&rng](int lo, int hi) {
    return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
  };
  const int bw = pick(2, params.max_side);
  const int bh = pick(2, params.max_side);
  const int x0 = pick(0, 2);
  const int y0 = pick(0, 2);
  ClusterProblem p =
      ClusterProblem::empty_over(params.model, params.horizon, x0 + bw + pick(0, 2),
                                 y0 + bh + pick(0, 2), {x0, y0, x0 + bw - 1, y0 + bh - 1});
  constexpr double kValues[] = {0.0, 0.5, 1.0, 1.0, 1.5, 2.0, 3.0, 0.3, -0.5};
  std::vector<Cell> open;
  for (int y = p.box.y0; y <= p.box.y1; ++y) {
    for (int x = p.box.x0; x <= p.box.x1; ++x) {
      if (rng.below(7) == 0) {
        p.forbid({x, y});
      } else {
        p.set_utility({x, y}, kValues[rng.below(std::size(kValues))]);
        open.push_back({x, y});
      }
    }
  }
  constexpr double kCosts[] = {0.0, 0.1, 0.2, 0.5};
  p.costs = {.move = kCosts[rng.below(4)],
             .rotate = kCosts[rng.below(4)],
             .wait = rng.below(3) == 0 ? 0.1 : 0.0};
  rng.shuffle(std::span<Cell>(open));
  for (int r = 0; r < params.robots && r < static_cast<int>(open.size()); ++r) {
    p.starts.push_back({open[static_cast<std::size_t>(r)], kHeadings[rng.below(4)]});
    if (params.mixed) {
      p.robot_models.push_back(rng.below(2) == 0 ? MotionModelKind::grid
                                                 : MotionModelKind::turtlebot);
      p.robot_costs.push_back({.move = kCosts[rng.below(4)],
                               .rotate = kCosts[rng.below(4)],
                               .wait = rng.below(3) == 0 ? 0.1 : 0.0});
    }
    if (params.slow) {
      p.robot_durations.push_back({.forward = pick(1, 3), .rotate = pick(1, 2), .wait = 1});
    }
  }
  if (params.reserved) {
    const auto first_free = static_cast<std::size_t>(params.robots);
    for (int t = 0; t < params.horizon && first_free < open.size(); ++t) {
      std::vector<Cell>& step = p.reserved.emplace_back();
      for (std::uint64_t k = rng.below(3); k > 0; --k) {
        step.push_back(open[first_free + rng.below(open.size() - first_free)]);
      }
    }
    if (p.reserved.size() != static_cast<std::size_t>(params.horizon)) {
      p.reserved.clear();
    }
  }
  if (params.terminal && !p.starts.empty()) {
    constexpr double kTerminal[] = {0.0, -0.4, -0.8, -1.2, -2.0, -3.5, 0.6};
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      for (int y = p.box.y0; y <= p.box.y1; ++y) {
        for (int x = p.box.x0; x <= p.box.x1; ++x) {
          for (Heading h : kHeadings) {
            p.set_terminal_value(r, {{x, y}, h}, kTerminal[rng.below(std::size(kTerminal))]);
          }
        }
      }
    }
  }
  return p;
}

/// The exhaustive optimum, with or without the collision rule (Eq. 13 and
/// the reservations of robots outside the problem). A
/// robot whose primitive takes d ticks (ClusterProblem::robot_durations)
/// stays in its pre-state for d - 1 ticks, sweeping the primitive's cells
/// all d ticks, and is in its post-state at the last.
class ExhaustivePlanner {
 public:
  ExhaustivePlanner(const ClusterProblem& p, bool avoid_collisions)
      : p_(p), avoid_(avoid_collisions) {
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      start_cells_.push_back(p.starts[r].cell);
      models_.push_back(p.model(r));
    }
    previous_.assign(p.starts.size(), Doing{});
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      previous_[r].state = p.starts[r];
    }
    current_ = previous_;
    swept_.resize(p.starts.size());
  }

  /// The best value over all plans; fails the test past `max_leaves`.
  double best(std::int64_t max_leaves = 3'000'000) {
    max_leaves_ = max_leaves;
    best_ = -1e300;
    step(1, 0, 0.0);
    EXPECT_LE(leaves_, max_leaves_) << "problem too large to enumerate";
    return best_;
  }

 private:
  /// A robot's state after a tick, and the primitive it is in, if any.
  struct Doing {
    RobotState state;
    Primitive primitive;
    int ticks_left = 0;  ///< > 0: on its way through `primitive`
  };

  [[nodiscard]] double gain(Cell c) const {
    if (std::find(start_cells_.begin(), start_cells_.end(), c) != start_cells_.end()) {
      return 0.0;
    }
    return p_.utility_of(c).value_or(0.0);
  }

  void step(int t, std::size_t r, double value) {
    if (leaves_ > max_leaves_) {
      return;
    }
    if (r == p_.starts.size()) {
      if (t == p_.horizon) {
        ++leaves_;
        double terminal = 0.0;
        for (std::size_t q = 0; q < current_.size(); ++q) {
          terminal += p_.terminal_value(q, current_[q].state);
        }
        best_ = std::max(best_, value + terminal);
        return;
      }
      const auto saved = previous_;
      previous_ = current_;
      step(t + 1, 0, value);
      current_ = previous_;
      previous_ = saved;
      return;
    }
    const Doing& before = previous_[r];
    const MotionModel& model = models_[r];
    const double wait_cost = model.cost({Action::wait, Heading::north});
    if (before.ticks_left > 0) {  // on its way: the next tick is forced
      Doing now = before;
      now.ticks_left = before.ticks_left - 1;
      double v = -wait_cost;
      if (now.ticks_left == 0) {
        now.state = model.post(before.state, before.primitive);
        v = -model.cost(before.primitive);
      }
      try_tick(t, r, value + v, now, model.intermediate(before.state, before.primitive));
      return;
    }
    const RobotState from = before.state;
    const PrimitiveDurations durations = p_.durations_of(r);
    for (const Primitive& prim : model.applicable(from)) {
      const RobotState to = model.post(from, prim);
      if (!p_.is_allowed(to.cell)) {
        continue;
      }
      const int ticks = prim.action == Action::wait ? 1 : durations.ticks(prim);
      Doing now{to, prim, 0};
      double v = -model.cost(prim);
      if (ticks > 1) {
        now = {from, prim, ticks - 1};
        v = -wait_cost;
      }
      try_tick(t, r, value + v, now, model.intermediate(from, prim));
    }
  }

  /// Robot r's tick t ends in `now`, sweeping `swept`.
  void try_tick(int t, std::size_t r, double value, const Doing& now, const SweptCells& swept) {
    if (avoid_ && collides(t, r, swept)) {
      return;
    }
    current_[r] = now;
    const SweptCells swept_before = swept_[r];  // a later tick's, when this one was tried last
    swept_[r] = swept;
    const bool entered = now.state.cell != previous_[r].state.cell;
    const int fresh = entered ? ++visits_[now.state.cell] : 0;
    step(t, r + 1, value + (fresh == 1 ? gain(now.state.cell) : 0.0));
    if (entered) {
      --visits_[now.state.cell];
    }
    swept_[r] = swept_before;
    current_[r] = previous_[r];
  }

  /// Robot r's swept cells in tick t against the reservations and every
  /// other robot's this tick: those placed already, and the others at what
  /// they hold at least (their cell, and both cells of a primitive they are
  /// on their way through).
  [[nodiscard]] bool collides(int t, std::size_t r, const SweptCells& mine) const {
    if (!p_.reserved.empty()) {
      const std::vector<Cell>& step = p_.reserved[static_cast<std::size_t>(t) - 1];
      for (const Cell& c : mine.span()) {
        if (std::find(step.begin(), step.end(), c) != step.end()) {
          return true;
        }
      }
    }
    for (std::size_t q = 0; q < p_.starts.size(); ++q) {
      if (q == r) {
        continue;
      }
      SweptCells theirs;
      if (q < r) {
        theirs = swept_[q];
      } else if (previous_[q].ticks_left > 0) {
        theirs = models_[q].intermediate(previous_[q].state, previous_[q].primitive);
      } else {
        theirs = {{previous_[q].state.cell, previous_[q].state.cell}, 1};
      }
      if (sweeps_collide(mine, theirs)) {
        return true;
      }
    }
    return false;
  }

  const ClusterProblem& p_;
  std::vector<MotionModel> models_;  ///< per robot
  bool avoid_;
  std::vector<Cell> start_cells_;
  std::vector<Doing> current_;
  std::vector<Doing> previous_;
  std::vector<SweptCells> swept_;  ///< per robot placed this tick
  std::unordered_map<Cell, int> visits_;
  std::int64_t leaves_ = 0;
  std::int64_t max_leaves_ = 0;
  double best_ = 0.0;
};

}  // namespace rhocop::test
