#include "rhocop/planning/bnb_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planning/state_space.hpp"

namespace rhocop {
namespace {

using detail::StateSpace;

constexpr double kEpsilon = 1e-9;
/// "No last cell": the robot has not left a cell yet this horizon.
constexpr int kNoLast = 4;

/// The direction from `from` to its neighbour `to` (0..3 as Heading).
int direction_between(Cell from, Cell to) {
  for (Heading h : kHeadings) {
    if (step(from, h) == to) {
      return static_cast<int>(h);
    }
  }
  return kNoLast;
}

/// V[k][s][last]: an upper bound on what one robot in state s, which
/// entered its cell from direction `last` (or kNoLast), can still earn in k
/// steps if it were alone, its terminal value of the state it ends in
/// included (V[0] is the terminal value). Waiting, rotating and stepping
/// straight back into the cell it left earn nothing: both cells have been
/// credited already.
///
/// Each robot has its own table (its start and terminal values are its
/// own), holding only the states it can be in with k steps to go: those
/// reachable from its start in horizon - k steps, a few dozen where the
/// box has thousands.
class ValueToGo {
 public:
  /// Robot `robot`'s table, from its start, its terminal values included.
  ValueToGo(const ClusterProblem& problem, const StateSpace& space,
            const std::vector<double>& gains, std::size_t robot)
      : horizon_(problem.horizon), slot_of_(static_cast<std::size_t>(space.state_count()), -1) {
    // layers_[t]: the states reachable in exactly t steps.
    layers_.assign(static_cast<std::size_t>(horizon_) + 1, {});
    layers_[0].push_back(space.state_index(problem.starts[robot]));
    std::vector<int> seen(static_cast<std::size_t>(space.state_count()), -1);
    for (int t = 1; t <= horizon_; ++t) {
      for (const int st : layers_[static_cast<std::size_t>(t) - 1]) {
        for (const StateSpace::Move& m : space.moves(st)) {
          if (seen[static_cast<std::size_t>(m.next)] != t) {
            seen[static_cast<std::size_t>(m.next)] = t;
            layers_[static_cast<std::size_t>(t)].push_back(m.next);
          }
        }
      }
    }
    for (const auto& layer : layers_) {
      for (const int st : layer) {
        if (slot_of_[static_cast<std::size_t>(st)] == -1) {
          slot_of_[static_cast<std::size_t>(st)] = slots_++;
        }
      }
    }
    fill(problem, space, gains, robot);
  }

  [[nodiscard]] double at(int steps, int state, int last) const {
    return table_[index(steps, slot(state), last)];
  }

 private:
  void fill(const ClusterProblem& problem, const StateSpace& space,
            const std::vector<double>& gains, std::size_t robot) {
    table_.assign(static_cast<std::size_t>(horizon_ + 1) * static_cast<std::size_t>(slots_) * 5,
                  0.0);
    for (const int st : layers_[static_cast<std::size_t>(horizon_)]) {
      const double v = problem.terminal_value(robot, space.state_at(st, Heading::north));
      for (int last = 0; last <= kNoLast; ++last) {
        table_[index(0, slot(st), last)] = v;
      }
    }
    for (int k = 1; k <= horizon_; ++k) {
      for (const int st : layers_[static_cast<std::size_t>(horizon_ - k)]) {
        const Cell here = space.cell_at(space.cell_of(st));
        for (int last = 0; last <= kNoLast; ++last) {
          double best = -std::numeric_limits<double>::infinity();
          for (const StateSpace::Move& m : space.moves(st)) {
            double v = -m.cost;
            int next_last = last;
            if (m.moves) {
              const Cell there = space.cell_at(space.cell_of(m.next));
              const int dir = direction_between(here, there);
              if (dir != last) {
                v += std::max(0.0, gains[static_cast<std::size_t>(space.cell_of(m.next))]);
              }
              next_last = direction_between(there, here);
            }
            best = std::max(best, v + at(k - 1, m.next, next_last));
          }
          // A state with no move has no future; it is never reached.
          table_[index(k, slot(st), last)] = std::isfinite(best) ? best : 0.0;
        }
      }
    }
  }

  [[nodiscard]] int slot(int state) const { return slot_of_[static_cast<std::size_t>(state)]; }
  [[nodiscard]] std::size_t index(int steps, int slot, int last) const {
    return (static_cast<std::size_t>(steps) * static_cast<std::size_t>(slots_) +
            static_cast<std::size_t>(slot)) *
               5 +
           static_cast<std::size_t>(last);
  }

  int horizon_;
  int slots_ = 0;
  std::vector<int> slot_of_;              ///< state -> slot, -1 for states out of reach
  std::vector<std::vector<int>> layers_;  ///< the states with horizon - k steps taken
  std::vector<double> table_;
};

class Search {
 public:
  Search(const ClusterProblem& problem, const SolveLimits& limits)
      : limits_(limits),
        spaces_(problem),
        gains_(detail::cell_gains(problem, spaces_.cells())),
        robots_(static_cast<int>(problem.starts.size())),
        horizon_(problem.horizon),
        states_(static_cast<std::size_t>(robots_),
                std::vector<int>(static_cast<std::size_t>(horizon_) + 1, 0)),
        last_(static_cast<std::size_t>(robots_), kNoLast),
        covered_(static_cast<std::size_t>(spaces_.cells().cell_count()), 0),
        owner_(static_cast<std::size_t>(horizon_) + 1,
               std::vector<int>(static_cast<std::size_t>(spaces_.cells().cell_count()), -1)),
        reserved_(reservations(problem, spaces_.cells())) {
    for (std::size_t r = 0; r < problem.starts.size(); ++r) {
      bounds_.emplace_back(problem, spaces_.of(r), gains_, r);
    }
    for (int r = 0; r < robots_; ++r) {
      const auto robot = static_cast<std::size_t>(r);
      states_[robot][0] = spaces_.of(robot).state_index(problem.starts[robot]);
    }
    // The all-wait plan is the first incumbent.
    best_value_ = 0.0;
    for (int r = 0; r < robots_; ++r) {
      best_value_ += terminal_of(r, states_[static_cast<std::size_t>(r)][0]) -
                     problem.costs_of(static_cast<std::size_t>(r)).wait * horizon_;
    }
    best_states_ = states_;
    for (auto& row : best_states_) {
      std::fill(row.begin(), row.end(), row[0]);
    }
  }

  /// Runs the search; false when a limit stopped it.
  bool run() {
    hold_cells(1, true);
    place(1, 0, 0.0);
    return !stopped_;
  }

  [[nodiscard]] const std::vector<std::vector<int>>& best_states() const { return best_states_; }
  [[nodiscard]] std::int64_t nodes() const { return nodes_; }
  [[nodiscard]] const detail::RobotSpaces& spaces() const { return spaces_; }

 private:
  [[nodiscard]] const StateSpace& space_of(int r) const {
    return spaces_.of(static_cast<std::size_t>(r));
  }
  [[nodiscard]] const ValueToGo& bound_of(int r) const {
    return bounds_[static_cast<std::size_t>(r)];
  }
  [[nodiscard]] double terminal_of(int r, int s) const { return bound_of(r).at(0, s, kNoLast); }

  int& state(int r, int t) {
    return states_[static_cast<std::size_t>(r)][static_cast<std::size_t>(t)];
  }
  /// owner(t, cell): the robot that occupies or sweeps `cell` during step t.
  int& owner(int t, int cell) {
    return owner_[static_cast<std::size_t>(t)][static_cast<std::size_t>(cell)];
  }
  /// True when robot r may hold `cell` during step t.
  [[nodiscard]] bool free_for(int t, int cell, int r) {
    const int holder = owner(t, cell);
    return (holder == -1 || holder == r) && !reserved(t, cell);
  }
  /// True when a robot outside the problem holds `cell` during step t.
  [[nodiscard]] bool reserved(int t, int cell) const {
    return !reserved_.empty() &&
           reserved_[static_cast<std::size_t>(t)][static_cast<std::size_t>(cell)] != 0;
  }
  /// ClusterProblem::reserved by step (1..L) and cell index; empty for none.
  static std::vector<std::vector<std::uint8_t>> reservations(const ClusterProblem& problem,
                                                             const StateSpace& cells) {
    std::vector<std::vector<std::uint8_t>> out;
    if (problem.reserved.empty()) {
      return out;
    }
    out.assign(problem.reserved.size() + 1,
               std::vector<std::uint8_t>(static_cast<std::size_t>(cells.cell_count()), 0));
    for (std::size_t t = 0; t < problem.reserved.size(); ++t) {
      for (const Cell& c : problem.reserved[t]) {
        if (problem.in_box(c)) {
          out[t + 1][static_cast<std::size_t>(cells.cell_index(c))] = 1;
        }
      }
    }
    return out;
  }

  /// At the start of step t every robot holds its cell of step t - 1, and
  /// a robot on its way in a primitive of several ticks the other cell too:
  /// no other robot may enter them during the step (that would be a shared
  /// cell, a swap or following into a vacated cell). `owned` sets or clears
  /// that.
  void hold_cells(int t, bool owned) {
    for (int r = 0; r < robots_; ++r) {
      const StateSpace& space = space_of(r);
      owner(t, space.cell_of(state(r, t - 1))) = owned ? r : -1;
      if (const int second = space.second_cell(state(r, t - 1)); second >= 0) {
        owner(t, second) = owned ? r : -1;
      }
    }
  }

  [[nodiscard]] double bound(int t, int r) {
    double b = 0.0;
    for (int q = 0; q < robots_; ++q) {
      const int at_step = q < r ? t : t - 1;
      b +=
          bound_of(q).at(horizon_ - at_step, state(q, at_step), last_[static_cast<std::size_t>(q)]);
    }
    return b;
  }

  /// Limits apply once the first dive has reached a leaf: children are
  /// tried best first and waiting is always allowed, so that dive takes
  /// about robots x L nodes and leaves a greedy plan in hand, better than
  /// all-wait, however small the budget. When the bound cuts that dive
  /// short (nothing on it beats the all-wait plan), the limits apply from
  /// as many nodes as the dive would have taken: without that, a search
  /// that never reaches a leaf would never stop (a dense cluster once
  /// searched for minutes).
  bool out_of_budget() {
    ++nodes_;
    if (!reached_leaf_ && nodes_ <= static_cast<std::int64_t>(robots_ + 1) *
                                        static_cast<std::int64_t>(horizon_ + 1)) {
      return false;
    }
    const bool over_budget =
        limits_.resource_limit && static_cast<std::uint64_t>(nodes_) > *limits_.resource_limit;
    if (over_budget || ((nodes_ & 1023) == 0 && limits_.expired())) {
      stopped_ = true;
    }
    return stopped_;
  }

  /// Places robot r at step t, with `value` earned so far.
  void place(int t, int r, double value) {
    if (stopped_ || out_of_budget()) {
      return;
    }
    if (r == robots_) {
      if (t == horizon_) {
        reached_leaf_ = true;
        for (int q = 0; q < robots_; ++q) {
          value += terminal_of(q, state(q, horizon_));
        }
        if (value > best_value_ + kEpsilon) {
          best_value_ = value;
          best_states_ = states_;
        }
        return;
      }
      hold_cells(t + 1, true);
      place(t + 1, 0, value);
      hold_cells(t + 1, false);
      return;
    }
    if (value + bound(t, r) <= best_value_ + kEpsilon) {
      return;
    }
    const StateSpace& space = space_of(r);
    const int from = state(r, t - 1);
    // A robot outside the problem comes into the cells this one holds: no
    // plan goes on from here.
    if (const int second = space.second_cell(from);
        reserved(t, space.cell_of(from)) || (second >= 0 && reserved(t, second))) {
      return;
    }
    const Cell here = space.cell_at(space.cell_of(from));
    const int last = last_[static_cast<std::size_t>(r)];

    // Children in the order of their own bound, best first, so that good
    // plans are found early and cut more.
    struct Child {
      const StateSpace::Move* move;
      double gain;
      double promise;
    };
    std::array<Child, 5> children{};
    std::size_t count = 0;
    for (const StateSpace::Move& m : space.moves(from)) {
      const int cell = space.cell_of(m.next);
      const int second = space.second_cell(m.next);
      if (!free_for(t, cell, r) || (second >= 0 && !free_for(t, second, r))) {
        continue;
      }
      double gain = 0.0;
      int next_last = last;
      if (m.moves) {
        gain = covered_[static_cast<std::size_t>(cell)] == 0
                   ? gains_[static_cast<std::size_t>(cell)]
                   : 0.0;
        next_last = direction_between(space.cell_at(cell), here);
      }
      children[count++] = {&m, gain,
                           gain - m.cost + bound_of(r).at(horizon_ - t, m.next, next_last)};
    }
    std::stable_sort(children.begin(), children.begin() + static_cast<std::ptrdiff_t>(count),
                     [](const Child& a, const Child& b) { return a.promise > b.promise; });
    for (std::size_t i = 0; i < count; ++i) {
      const StateSpace::Move& m = *children[i].move;
      const int cell = space.cell_of(m.next);
      const int second = space.second_cell(m.next);
      state(r, t) = m.next;
      const int saved_last = last;
      const int held_cell = owner(t, cell);
      const int held_second = second >= 0 ? owner(t, second) : -1;
      if (m.moves) {
        last_[static_cast<std::size_t>(r)] = direction_between(space.cell_at(cell), here);
      }
      owner(t, cell) = r;
      if (second >= 0) {
        owner(t, second) = r;
      }
      ++covered_[static_cast<std::size_t>(cell)];
      place(t, r + 1, value + children[i].gain - m.cost);
      --covered_[static_cast<std::size_t>(cell)];
      owner(t, cell) = held_cell;
      if (second >= 0) {
        owner(t, second) = held_second;
      }
      last_[static_cast<std::size_t>(r)] = saved_last;
      if (stopped_) {
        return;
      }
    }
  }

  const SolveLimits& limits_;
  detail::RobotSpaces spaces_;
  std::vector<double> gains_;
  std::vector<ValueToGo> bounds_;  ///< one per robot
  int robots_;
  bool reached_leaf_ = false;
  int horizon_;
  std::vector<std::vector<int>> states_;
  std::vector<int> last_;
  std::vector<int> covered_;
  std::vector<std::vector<int>> owner_;
  std::vector<std::vector<std::uint8_t>> reserved_;  ///< [step][cell], empty for none
  double best_value_ = 0.0;
  std::vector<std::vector<int>> best_states_;
  std::int64_t nodes_ = 0;
  bool stopped_ = false;
};

}  // namespace

PlanResult BranchAndBoundPlanner::solve(const ClusterProblem& problem,
                                        const SolveLimits& limits) const {
  const auto started = std::chrono::steady_clock::now();
  check_cluster_problem(problem);
  Search search(problem, limits);
  const bool finished = search.run();
  PlanResult result;
  result.status = finished ? PlanStatus::optimal : PlanStatus::feasible;
  if (!finished) {
    result.message = "a limit stopped the search; the plan is the best found";
  }
  result.plan = detail::trajectories_from_states(problem, search.spaces(), search.best_states());
  result.stats.nodes = search.nodes();
  detail::finish_result(problem, result, started);
  return result;
}

}  // namespace rhocop
