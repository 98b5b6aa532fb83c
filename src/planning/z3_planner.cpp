#include "rhocop/planning/z3_planner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <z3++.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <thread>
#include <unordered_map>

#include "planning/state_space.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/planning/bnb_planner.hpp"

namespace rhocop {
namespace {

using detail::StateSpace;

/// The smallest power of ten (up to 10^6) that makes every value an integer:
/// a problem's values are exact decimals, and MaxSAT wants small integer
/// weights (docs/solver-notes pitfall 5).
double integer_scale(const std::vector<double>& values) {
  double scale = 1.0;
  for (int digits = 0; digits <= 6; ++digits, scale *= 10.0) {
    const bool exact = std::all_of(values.begin(), values.end(), [scale](double v) {
      return std::abs(v * scale - std::round(v * scale)) <
             1e-6 * std::max(1.0, std::abs(v * scale));
    });
    if (exact) {
      return scale;
    }
  }
  return scale / 10.0;
}

std::string weight_text(double w) {
  return fmt::format("{:.0f}", w);
}

/// The problem is beyond what the encoding may build.
struct TooLarge : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The deadline passed, or a stop was asked for, while the encoding was
/// being built: a large cluster's encoding alone can take longer than the
/// limit (16 turtlebots at L = 14 in a 20 x 20 box: over 30 s).
struct TooLate : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The encoding of one cluster problem, built in a context of its own.
class Encoding {
 public:
  Encoding(const ClusterProblem& problem, z3::context& ctx, z3::optimize& opt,
           const SolveLimits& limits)
      : problem_(problem),
        ctx_(ctx),
        opt_(opt),
        limits_(limits),
        spaces_(problem),
        gains_(detail::cell_gains(problem, spaces_.cells())),
        robots_(problem.starts.size()),
        horizon_(static_cast<std::size_t>(problem.horizon)) {
    std::int64_t states = 0;
    for (std::size_t r = 0; r < robots_; ++r) {
      const StateSpace& space = spaces_.of(r);
      layers_.push_back(
          space.reachable_layers(space.state_index(problem.starts[r]), problem.horizon));
      for (const auto& layer : layers_.back()) {
        states += static_cast<std::int64_t>(layer.size());
      }
    }
    if (states > limits::kMaxZ3StateVariables) {
      throw TooLarge(fmt::format("{} state variables exceed the Z3 encoding's limit of {}", states,
                                 limits::kMaxZ3StateVariables));
    }
    std::vector<double> values = gains_;
    for (std::size_t r = 0; r < robots_; ++r) {
      const PrimitiveCosts& c = problem.costs_of(r);
      values.push_back(c.move - c.wait);
      values.push_back(c.rotate - c.wait);
    }
    for (std::size_t r = 0; r < problem.terminal.size(); ++r) {
      for (int s : layers_[r][horizon_]) {
        values.push_back(problem.terminal_value(r, spaces_.of(r).state_at(s, Heading::north)));
      }
    }
    scale_ = integer_scale(values);
    declare_states();
    declare_occupancy();
    add_transitions();
    add_collisions();
    add_reservations();
    add_objective();
  }

  [[nodiscard]] std::int64_t variables() const { return variables_; }
  [[nodiscard]] std::int64_t constraints() const { return constraints_; }
  [[nodiscard]] const detail::RobotSpaces& spaces() const { return spaces_; }

  /// The states the model chooses, or std::nullopt when it does not choose
  /// exactly one per robot and step.
  [[nodiscard]] std::optional<std::vector<std::vector<int>>> read(const z3::model& model) const {
    std::vector<std::vector<int>> states(robots_, std::vector<int>(horizon_ + 1, 0));
    for (std::size_t r = 0; r < robots_; ++r) {
      states[r][0] = layers_[r][0][0];
      for (std::size_t t = 1; t <= horizon_; ++t) {
        int chosen = -1;
        for (std::size_t i = 0; i < layers_[r][t].size(); ++i) {
          if (model.eval(b_[r][t][i], true).is_true()) {
            if (chosen != -1) {
              return std::nullopt;
            }
            chosen = layers_[r][t][i];
          }
        }
        if (chosen == -1) {
          return std::nullopt;
        }
        states[r][t] = chosen;
      }
    }
    return states;
  }

 private:
  z3::expr fresh(const std::string& name) {
    ++variables_;
    check_time();
    return ctx_.bool_const(name.c_str());
  }
  void hard(const z3::expr& e) {
    ++constraints_;
    check_time();
    opt_.add(e);
  }
  // Every 4096 variables and constraints made, whether the solve is still
  // wanted.
  void check_time() {
    if (++made_ % 4096 != 0) {
      return;
    }
    if (limits_.expired()) {
      throw TooLate(fmt::format("the limit passed while the Z3 encoding was built ({} constraints)",
                                constraints_));
    }
  }
  /// A soft constraint paying `cost` (problem units) when `e` is false.
  void soft(const z3::expr& e, double cost) {
    const double w = std::round(cost * scale_);
    if (w <= 0.0) {
      return;
    }
    ++constraints_;
    check_time();
    opt_.add_soft(e, weight_text(w).c_str());
  }

  /// b[r][t][i]: robot r is in state layers[r][t][i] at step t (t >= 1).
  void declare_states() {
    b_.resize(robots_);
    for (std::size_t r = 0; r < robots_; ++r) {
      b_[r].resize(horizon_ + 1);
      for (std::size_t t = 1; t <= horizon_; ++t) {
        z3::expr_vector all(ctx_);
        for (int s : layers_[r][t]) {
          b_[r][t].push_back(fresh(fmt::format("b_{}_{}_{}", r, t, s)));
          all.push_back(b_[r][t].back());
        }
        // Exactly one state per robot and step.
        hard(z3::mk_or(all));
        if (all.size() > 1) {
          hard(z3::atmost(all, 1));
        }
      }
    }
  }

  /// occ[r][t][cell] and hd[r][t][heading]: the cell and heading robot r
  /// is in at step t, as unions of its state variables (t = 0 is
  /// constant); held[r][t][cell]: the cells it holds, which on the way
  /// through a primitive of several ticks include the primitive's other cell.
  void declare_occupancy() {
    occ_.resize(robots_);
    hd_.resize(robots_);
    held_.resize(robots_);
    for (std::size_t r = 0; r < robots_; ++r) {
      occ_[r].resize(horizon_ + 1);
      hd_[r].resize(horizon_ + 1);
      held_[r].resize(horizon_ + 1);
      const StateSpace& space = spaces_.of(r);
      const int start = layers_[r][0][0];
      occ_[r][0].emplace(space.cell_of(start), ctx_.bool_val(true));
      hd_[r][0].emplace(space.heading_of(start), ctx_.bool_val(true));
      held_[r][0] = occ_[r][0];
      for (std::size_t t = 1; t <= horizon_; ++t) {
        std::map<int, z3::expr_vector> by_cell;
        std::map<int, z3::expr_vector> by_heading;
        std::map<int, z3::expr_vector> by_held;
        bool on_the_way = false;
        for (std::size_t i = 0; i < layers_[r][t].size(); ++i) {
          const int s = layers_[r][t][i];
          by_cell.try_emplace(space.cell_of(s), ctx_).first->second.push_back(b_[r][t][i]);
          by_heading.try_emplace(space.heading_of(s), ctx_).first->second.push_back(b_[r][t][i]);
          by_held.try_emplace(space.cell_of(s), ctx_).first->second.push_back(b_[r][t][i]);
          if (const int second = space.second_cell(s); second >= 0) {
            by_held.try_emplace(second, ctx_).first->second.push_back(b_[r][t][i]);
            on_the_way = true;
          }
        }
        occ_[r][t] = union_of(by_cell, fmt::format("occ_{}_{}", r, t));
        hd_[r][t] = union_of(by_heading, fmt::format("hd_{}_{}", r, t));
        held_[r][t] = on_the_way ? union_of(by_held, fmt::format("held_{}_{}", r, t)) : occ_[r][t];
      }
    }
  }

  std::map<int, z3::expr> union_of(const std::map<int, z3::expr_vector>& parts,
                                   const std::string& prefix) {
    std::map<int, z3::expr> out;
    for (const auto& [key, members] : parts) {
      if (members.size() == 1) {
        out.emplace(key, members[0]);
        continue;
      }
      const z3::expr u = fresh(fmt::format("{}_{}", prefix, key));
      hard(u == z3::mk_or(members));
      out.emplace(key, u);
    }
    return out;
  }

  /// Eq. 12: a state at step t follows one of its predecessors at t - 1.
  void add_transitions() {
    for (std::size_t r = 0; r < robots_; ++r) {
      for (std::size_t t = 2; t <= horizon_; ++t) {
        std::unordered_map<int, std::size_t> index_before;
        for (std::size_t i = 0; i < layers_[r][t - 1].size(); ++i) {
          index_before.emplace(layers_[r][t - 1][i], i);
        }
        for (std::size_t i = 0; i < layers_[r][t].size(); ++i) {
          z3::expr_vector preds(ctx_);
          for (int p : spaces_.of(r).predecessors(layers_[r][t][i])) {
            if (const auto it = index_before.find(p); it != index_before.end()) {
              preds.push_back(b_[r][t - 1][it->second]);
            }
          }
          hard(z3::implies(b_[r][t][i], z3::mk_or(preds)));
        }
      }
    }
  }

  /// ¬(a ∧ b), folding the constants of step 0.
  void exclude(const z3::expr& a, const z3::expr& b) {
    if (a.is_true() && b.is_true()) {
      hard(ctx_.bool_val(false));
    } else if (a.is_true()) {
      hard(!b);
    } else if (b.is_true()) {
      hard(!a);
    } else {
      hard(!a || !b);
    }
  }

  /// Eq. 13: in step t the two robots' swept cells (held at t - 1 and at t)
  /// are disjoint: no shared cell, no swap, no following.
  void add_collisions() {
    for (std::size_t r = 0; r < robots_; ++r) {
      for (std::size_t q = r + 1; q < robots_; ++q) {
        for (std::size_t t = 1; t <= horizon_; ++t) {
          for (const auto& [a_t, b_t] :
               {std::pair{t, t}, std::pair{t - 1, t}, std::pair{t, t - 1}}) {
            for (const auto& [cell, x] : held_[r][a_t]) {
              if (const auto it = held_[q][b_t].find(cell); it != held_[q][b_t].end()) {
                exclude(x, it->second);
              }
            }
          }
        }
      }
    }
  }

  /// Reservations: no robot holds a cell at step t - 1 or t that a robot
  /// outside the problem holds in step t (a start is never reserved).
  void add_reservations() {
    for (std::size_t t = 1; t <= problem_.reserved.size(); ++t) {
      for (const Cell& c : problem_.reserved[t - 1]) {
        if (!problem_.in_box(c)) {
          continue;
        }
        const int cell = spaces_.cells().cell_index(c);
        for (std::size_t r = 0; r < robots_; ++r) {
          for (const std::size_t at : {t - 1, t}) {
            if (const auto it = held_[r][at].find(cell); it != held_[r][at].end()) {
              exclude(it->second, ctx_.bool_val(true));
            }
          }
        }
      }
    }
  }

  /// same(prev, now): the robot holds the same key (cell or heading) at
  /// t - 1 and t, defined both ways so any sign of its cost is exact.
  z3::expr same(const std::map<int, z3::expr>& prev, const std::map<int, z3::expr>& now,
                const std::string& name) {
    z3::expr s = fresh(name);
    for (const auto& [key, before] : prev) {
      const auto it = now.find(key);
      if (it == now.end()) {
        hard(z3::implies(s && before, ctx_.bool_val(false)));
        continue;
      }
      hard(z3::implies(before && it->second, s));
      hard(z3::implies(s && before, it->second));
    }
    return s;
  }

  /// Eq. 8, read as coverage counted once: a credit per cell worth its
  /// utility, true only if some robot holds the cell at a step 1..L; the
  /// primitives' costs, relative to waiting, per robot and step; and each
  /// robot's terminal value of its last state, as what it loses against
  /// its best last state.
  void add_objective() {
    for (std::size_t r = 0; r < problem_.terminal.size(); ++r) {
      const std::vector<int>& last = layers_[r][horizon_];
      std::vector<double> value(last.size());
      for (std::size_t i = 0; i < last.size(); ++i) {
        value[i] = problem_.terminal_value(r, spaces_.of(r).state_at(last[i], Heading::north));
      }
      const double best = *std::max_element(value.begin(), value.end());
      for (std::size_t i = 0; i < last.size(); ++i) {
        soft(!b_[r][horizon_][i], best - value[i]);
      }
    }
    std::map<int, z3::expr_vector> holders;
    for (std::size_t r = 0; r < robots_; ++r) {
      for (std::size_t t = 1; t <= horizon_; ++t) {
        for (const auto& [cell, x] : occ_[r][t]) {
          holders.try_emplace(cell, ctx_).first->second.push_back(x);
        }
      }
    }
    for (const auto& [cell, xs] : holders) {
      const double gain = gains_[static_cast<std::size_t>(cell)];
      if (gain > 0.0) {
        const z3::expr credit = fresh(fmt::format("credit_{}", cell));
        hard(z3::implies(credit, z3::mk_or(xs)));
        soft(credit, gain);
      } else if (gain < 0.0) {
        const z3::expr visited = fresh(fmt::format("visited_{}", cell));
        hard(z3::implies(z3::mk_or(xs), visited));
        soft(!visited, -gain);
      }
    }
    for (std::size_t r = 0; r < robots_; ++r) {
      const PrimitiveCosts& c = problem_.costs_of(r);
      const double move = c.move - c.wait;
      const double rotate = c.rotate - c.wait;
      for (std::size_t t = 1; t <= horizon_; ++t) {
        const z3::expr stay = same(occ_[r][t - 1], occ_[r][t], fmt::format("stay_{}_{}", r, t));
        move >= 0.0 ? soft(stay, move) : soft(!stay, -move);
        if (spaces_.of(r).headings() > 1) {
          const z3::expr keep = same(hd_[r][t - 1], hd_[r][t], fmt::format("keep_{}_{}", r, t));
          rotate >= 0.0 ? soft(keep, rotate) : soft(!keep, -rotate);
        }
      }
    }
  }

  const ClusterProblem& problem_;
  z3::context& ctx_;
  z3::optimize& opt_;
  const SolveLimits& limits_;
  detail::RobotSpaces spaces_;
  std::vector<double> gains_;
  std::size_t robots_;
  std::size_t horizon_;
  double scale_ = 1.0;
  std::vector<std::vector<std::vector<int>>> layers_;
  std::vector<std::vector<std::vector<z3::expr>>> b_;
  std::vector<std::vector<std::map<int, z3::expr>>> occ_;
  std::vector<std::vector<std::map<int, z3::expr>>> held_;
  std::vector<std::vector<std::map<int, z3::expr>>> hd_;
  std::int64_t variables_ = 0;
  std::int64_t constraints_ = 0;
  std::int64_t made_ = 0;
};

/// Z3's own `timeout` is checked only at its safe points, and a solve has
/// run minutes past it (docs/solver-notes.md, pitfall 1). While it lives,
/// this watch interrupts the context from another thread when the
/// deadline passes or the caller's stop_when says so (polled every
/// kPollEvery), which stops Z3 at its next interruption point; that too
/// can come late (16 turtlebots at L = 14 ran 36 s past a 10 s deadline),
/// which is why every solve also has a deterministic budget, rlimit, that
/// Z3 does keep (the same solve under the default budget stopped after 5 s).
class InterruptWatch {
 public:
  static constexpr std::chrono::milliseconds kPollEvery{5};

  InterruptWatch(z3::context& ctx, const SolveLimits& limits) {
    if (!limits.deadline && !limits.stop_when) {
      return;
    }
    thread_ = std::jthread([&ctx, deadline = limits.deadline,
                            stop_when = limits.stop_when](const std::stop_token& finished) {
      std::mutex mutex;
      std::condition_variable_any wake;
      std::unique_lock lock(mutex);
      while (!finished.stop_requested()) {
        auto until = deadline.value_or(std::chrono::steady_clock::time_point::max());
        if (stop_when) {
          until = std::min(until, std::chrono::steady_clock::now() + kPollEvery);
        }
        wake.wait_until(lock, finished, until, [] { return false; });
        if (finished.stop_requested()) {
          return;
        }
        if ((deadline && std::chrono::steady_clock::now() >= *deadline) ||
            (stop_when && stop_when())) {
          ctx.interrupt();
          return;
        }
      }
    });
  }

 private:
  std::jthread thread_;  ///< asked to stop and joined when the solve returns
};

/// Which limit stopped Z3: its own reason for `unknown` is only
/// "canceled" or "unknown", whichever limit it was.
std::string why_stopped(const SolveLimits& limits, const std::string& z3_reason) {
  if (limits.stop.stop_requested()) {
    return "a stop was requested";
  }
  if (limits.deadline && std::chrono::steady_clock::now() >= *limits.deadline) {
    return "its deadline passed";
  }
  if (limits.stop_when && limits.stop_when()) {
    return "the caller's stop condition held";
  }
  if (limits.resource_limit) {
    return fmt::format("its resource limit of {} rlimit units ran out (Z3: {})",
                       *limits.resource_limit, z3_reason);
  }
  return z3_reason;
}

/// Z3's memory bound is one global parameter of the process.
void set_z3_memory_limit(std::size_t mib) {
  static std::mutex guard;
  const std::lock_guard lock(guard);
  z3::set_param("memory_max_size", fmt::format("{}", mib).c_str());
}

/// A limit stopped Z3 before it had a model: instead of the all-wait plan
/// (which, under a budget too small for any model, would hold the robots
/// still for good), the plan is branch and bound's first dive, the greedy
/// plan it reaches in about robots x L nodes whatever its limits, at least
/// as good as waiting. The message says so; the status stays feasible (or
/// optimal, should that dive also close the search).
void take_greedy_plan(const ClusterProblem& problem, PlanResult& result) {
  SolveLimits first_dive;
  first_dive.resource_limit = 1;
  PlanResult greedy = BranchAndBoundPlanner().solve(problem, first_dive);
  if (greedy.plan.empty() || greedy.stats.fell_back) {
    return;
  }
  result.plan = std::move(greedy.plan);
  result.status = greedy.status == PlanStatus::optimal ? PlanStatus::optimal : PlanStatus::feasible;
  result.message += result.message.empty() ? "" : "; ";
  result.message += "the plan is branch and bound's greedy first dive";
}

}  // namespace

Z3Planner::Z3Planner(Z3PlannerOptions options) : options_(std::move(options)) {
  // Z3 itself would print a warning and solve with maxres instead.
  constexpr std::array<std::string_view, 4> kEngines{"wmax", "maxres", "pd-maxres", "sortmax"};
  if (std::find(kEngines.begin(), kEngines.end(), options_.maxsat_engine) == kEngines.end()) {
    throw Error(fmt::format("Z3 MaxSAT engine '{}': must be one of {}", options_.maxsat_engine,
                            fmt::join(kEngines, ", ")));
  }
  // Below what a fresh context needs, Z3 crashes instead of reporting.
  if (options_.memory_limit_mib != 0 && options_.memory_limit_mib < kMinZ3MemoryMib) {
    throw Error(fmt::format("Z3 memory limit {} MiB: must be 0 (none) or at least {} MiB",
                            options_.memory_limit_mib, kMinZ3MemoryMib));
  }
  set_z3_memory_limit(options_.memory_limit_mib);
}

PlanResult Z3Planner::solve(const ClusterProblem& problem, const SolveLimits& limits) const {
  const auto started = std::chrono::steady_clock::now();
  check_cluster_problem(problem);
  PlanResult result;
  try {
    z3::context ctx;
    z3::optimize opt(ctx);
    z3::params params(ctx);
    params.set("maxsat_engine", ctx.str_symbol(options_.maxsat_engine.c_str()));
    if (limits.deadline) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(*limits.deadline - started).count();
      params.set("timeout", static_cast<unsigned>(std::clamp<std::int64_t>(left, 1, 1 << 30)));
    }
    if (limits.resource_limit) {
      params.set("rlimit", static_cast<unsigned>(
                               std::min<std::uint64_t>(*limits.resource_limit, 0xffffffffU)));
    }
    opt.set(params);
    const Encoding encoding(problem, ctx, opt, limits);
    result.stats.variables = encoding.variables();
    result.stats.constraints = encoding.constraints();
    // Z3 polls for interruption only at safe points: cancellation is
    // cooperative, as the deadline is.
    const std::stop_callback on_stop(limits.stop, [&ctx] { ctx.interrupt(); });
    z3::check_result answer = z3::unknown;
    if (!limits.expired()) {
      const InterruptWatch watch(ctx, limits);
      answer = opt.check();
    }
    if (answer == z3::unsat) {
      result.status = PlanStatus::infeasible;
      result.message = "Z3 found the constraints unsatisfiable";
    } else {
      result.status = answer == z3::sat ? PlanStatus::optimal : PlanStatus::feasible;
      if (answer == z3::unknown) {
        result.message = fmt::format("Z3 stopped before proving the optimum: {}",
                                     why_stopped(limits, Z3_optimize_get_reason_unknown(ctx, opt)));
      }
      // After `unknown` Z3's model is its best so far, or nothing usable:
      // it is read and checked like any other, never trusted.
      std::optional<std::vector<std::vector<int>>> states;
      try {
        states = encoding.read(opt.get_model());
      } catch (const z3::exception&) {
        states.reset();
      }
      if (states) {
        result.plan = detail::trajectories_from_states(problem, encoding.spaces(), *states);
      }
    }
  } catch (const z3::exception& e) {
    result.status = PlanStatus::error;
    result.message = fmt::format("Z3 failed: {}", e.msg());
  } catch (const TooLarge& e) {
    result.status = PlanStatus::error;
    result.message = e.what();
  } catch (const TooLate& e) {
    result.status = PlanStatus::timeout;
    result.message = e.what();
  }
  if (result.plan.empty() &&
      (result.status == PlanStatus::feasible || result.status == PlanStatus::timeout)) {
    take_greedy_plan(problem, result);
  }
  if (result.status == PlanStatus::infeasible) {
    result.stats.solve_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  }
  detail::finish_result(problem, result, started);
  return result;
}

}  // namespace rhocop
