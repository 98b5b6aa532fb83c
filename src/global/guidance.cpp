#include "rhocop/global/guidance.hpp"

#include <fmt/format.h>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/registry.hpp"
#include "global/nearest_robots.hpp"
#include "global/terminal_values.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/logging.hpp"
#include "rhocop/global/utility.hpp"
#include "rhocop/global/work_shares.hpp"

namespace rhocop {

void GuidancePolicy::restore_state(std::string_view state) {
  if (!state.empty()) {
    throw Error(
        fmt::format("guidance '{}' carries no state from one horizon to the next, so it "
                    "cannot resume from {} characters of one",
                    name(), state.size()));
  }
}

namespace {

/// Parses a policy's saved state, naming the policy when it is not JSON
/// of the kind `valid` accepts.
nlohmann::json parse_state(std::string_view policy, std::string_view text,
                           const std::function<bool(const nlohmann::json&)>& valid) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !valid(j)) {
    throw Error(
        fmt::format("guidance '{}' cannot resume from this state: it is not one that "
                    "guidance saved",
                    policy));
  }
  return j;
}

/// Per robot the target it was led to last horizon (the hysteresis of
/// assign_guidance), as [x, y] or null.
std::string save_targets(const std::vector<std::optional<Cell>>& targets) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& t : targets) {
    j.push_back(t ? nlohmann::json::array({t->x, t->y}) : nlohmann::json());
  }
  return j.dump();
}

std::vector<std::optional<Cell>> restore_targets(std::string_view policy, std::string_view text) {
  if (text.empty()) {
    return {};
  }
  const nlohmann::json j = parse_state(policy, text, [](const nlohmann::json& v) {
    return v.is_array() && std::all_of(v.begin(), v.end(), [](const nlohmann::json& t) {
             return t.is_null() || (t.is_array() && t.size() == 2 && t[0].is_number_integer() &&
                                    t[1].is_number_integer());
           });
  });
  std::vector<std::optional<Cell>> out;
  for (const nlohmann::json& t : j) {
    out.push_back(t.is_null() ? std::nullopt
                              : std::optional<Cell>(Cell{t[0].get<int>(), t[1].get<int>()}));
  }
  return out;
}

/// A guided step must pay for the primitives it takes whatever costs the
/// user set: a field is at least this many times the dearest primitive
/// beyond waiting (a turtlebot turns, then moves, for a cell), which at
/// the default costs leaves it as it is.
constexpr double kPayingMultiple = 2.5;

/// What a step of travel toward work is worth at the end of a horizon,
/// against the utilities of Eq. 10 and the move cost, at least;
/// terminal_step_value() raises it with the costs.
constexpr double kStepValue = 0.5;

double paying_strength(const GuidanceContext& ctx) {
  return std::max(ctx.field_strength, kPayingMultiple * ctx.step_cost);
}

/// Paths from assign_guidance() into the decision and the utilities: the
/// path field of IV-C2 along each path, and each robot's target remembered
/// for the next horizon's hysteresis.
GuidanceDecision follow_paths(const GuidanceContext& ctx, GridArray<double>& utility,
                              std::vector<std::optional<std::vector<Cell>>>& paths,
                              std::vector<std::optional<Cell>>& targets, bool reward_target) {
  const std::size_t n = ctx.states.size();
  GuidanceDecision d;
  d.first_step.assign(n, std::nullopt);
  targets.assign(n, std::nullopt);
  for (std::size_t r = 0; r < n; ++r) {
    if (!paths[r]) {
      continue;
    }
    add_path_field(ctx.view, utility, *paths[r], ctx.horizon, paying_strength(ctx));
    const Cell goal = paths[r]->back();
    if (reward_target && ctx.view.known_free(goal)) {
      // The target itself pays at least as well as the way there, so a
      // cell of low utility (a dead end, say) is still worth the move.
      utility(goal.y, goal.x) = std::max(utility(goal.y, goal.x), 2.0 * paying_strength(ctx));
    }
    d.first_step[r] = paths[r]->front();
    targets[r] = goal;
  }
  return d;
}

std::vector<Cell> positions_of(std::span<const RobotState> states) {
  std::vector<Cell> out;
  out.reserve(states.size());
  for (const RobotState& s : states) {
    out.push_back(s.cell);
  }
  return out;
}

/// The paper's fields (IV-C2): a circular field around each isolated
/// visible cell, and a path toward the nearest visible cell for each
/// surrounded robot. A robot that sees only walls has no visible cell to
/// head for and would stay there for good; it heads for the nearest
/// unexplored cell instead (rhocop's repair).
class PaperGuidance final : public GuidancePolicy {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "paper"; }

  GuidanceDecision guide(const GuidanceContext& ctx, GridArray<double>& utility) override {
    const std::size_t n = ctx.states.size();
    const std::vector<Cell> positions = positions_of(ctx.states);
    add_isolated_cell_fields(ctx.view, utility, ctx.horizon, paying_strength(ctx));
    std::vector<std::uint8_t> guided(n, 0);
    for (std::size_t r = 0; r < n; ++r) {
      guided[r] = ctx.operational[r] != 0 && is_surrounded(ctx.view, positions[r]);
    }
    auto paths = assign_guidance(ctx.view, positions, guided, GuidanceTarget::visible, ctx.blocked,
                                 targets_, false);
    std::vector<std::uint8_t> lost(n, 0);
    for (std::size_t r = 0; r < n; ++r) {
      lost[r] = guided[r] != 0 && !paths[r];
    }
    if (std::find(lost.begin(), lost.end(), 1) != lost.end()) {
      auto found = assign_guidance(ctx.view, positions, lost, GuidanceTarget::frontier, ctx.blocked,
                                   targets_, false);
      for (std::size_t r = 0; r < n; ++r) {
        if (lost[r] != 0) {
          paths[r] = std::move(found[r]);
        }
      }
    }
    return follow_paths(ctx, utility, paths, targets_, false);
  }

  [[nodiscard]] std::string save_state() const override { return save_targets(targets_); }
  void restore_state(std::string_view state) override { targets_ = restore_targets(name(), state); }

 private:
  std::vector<std::optional<Cell>> targets_;
};

/// Every operational robot is led along a path to a target of its own, a
/// visible cell or an unexplored cell at the edge of the known floor,
/// shared out nearest pair first with hysteresis (assign_guidance). No
/// circular fields: they pay for wandering inside them.
class FrontierGuidance final : public GuidancePolicy {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "frontier"; }

  GuidanceDecision guide(const GuidanceContext& ctx, GridArray<double>& utility) override {
    const std::vector<Cell> positions = positions_of(ctx.states);
    auto paths = assign_guidance(ctx.view, positions, ctx.operational, GuidanceTarget::frontier,
                                 ctx.blocked, targets_, true);
    return follow_paths(ctx, utility, paths, targets_, true);
  }

  [[nodiscard]] std::string save_state() const override { return save_targets(targets_); }
  void restore_state(std::string_view state) override { targets_ = restore_targets(name(), state); }

 private:
  std::vector<std::optional<Cell>> targets_;
};

/// rhocop's far-sighted policy: the remaining work is shared among the
/// operational robots in balanced, connected shares by turn-aware travel
/// (partition_work, balanced as DARP balances its areas, the biases
/// carried from horizon to horizon so that shares stay put), and each
/// robot's horizon ends, through its terminal values, as near the
/// uncovered cells of its own share as it can: the exact local optimum
/// then serves a team-level plan. Every robot is planned for; none is
/// dropped.
class SharesGuidance final : public GuidancePolicy {
 public:
  /// Balancing rounds per horizon, warm-started from the last horizon.
  static constexpr int kRounds = 2;
  /// Work cells per robot below which shares are no longer balanced; and
  /// the ticks of work a share must have left when a robot without work
  /// would arrive, for that robot to go and help.
  static constexpr double kMinShare = 4.0;
  /// The largest bias, in widths of a robot's share of the map (the side
  /// of a square of its area over the operational robots): a head start
  /// of more than a few shares no longer balances neighbours but hands
  /// whole regions to robots far away.
  static constexpr double kBiasLimitShares = 4.0;
  /// What covering a visible cell is worth, plus kShaping times Eq. 10.
  static constexpr double kCellValue = 2.0;
  static constexpr double kShaping = 0.25;
  /// How many steps nearer a cell at the edge of the work (edge_cells)
  /// counts in a robot's terminal value than the rest of its share: one,
  /// so that of two cells as near, or a step apart, the robot takes the
  /// one that leaves no strip behind, and never walks far for it.
  static constexpr int kEdgeSlack = 1;
  /// A cell of a robot's share that another robot reaches within this
  /// many steps, and at least kLeftToOthersLead steps sooner, is left to
  /// that robot (mark_cells_left_to_others).
  static constexpr int kLeftToOthersSteps = 8;
  static constexpr int kLeftToOthersLead = 2;

  [[nodiscard]] std::string_view name() const noexcept override { return "shares"; }

  GuidanceDecision guide(const GuidanceContext& ctx, GridArray<double>& utility) override {
    const std::size_t n = ctx.states.size();
    // Every cell to cover is worth a step and more; Eq. 10's neighbour
    // counts only break ties between them. Eq. 10 counts a neighbour
    // beyond the map or a known obstacle as nothing, so a cell by a wall
    // is worth less than one in the open, and sweeps leave the strips and
    // corners along walls behind for a long trip back at the end; here
    // such a neighbour counts as a covered one: sweeps follow the boundary.
    // The ties matter where a plan can choose between cells (grid robots,
    // timed plans of several steps); a turtlebot's one-step plan enters at
    // most one cell, and its choices are the terminal values'
    // (docs/experiments.md, twenty-eighth session).
    const double cell_value = kCellValue * terminal_step_value(ctx) / kStepValue;
    for (int y = 0; y < ctx.view.height(); ++y) {
      for (int x = 0; x < ctx.view.width(); ++x) {
        if (ctx.view.known_free({x, y}) && ctx.view.status({x, y}) == CoverageStatus::visible) {
          const double boundary = ctx.weights.covered * boundary_neighbours(ctx.view, {x, y});
          utility(y, x) = cell_value + kShaping * (utility(y, x) + boundary);
        }
      }
    }
    bias_.resize(n, 0.0);
    const auto robots = std::count(ctx.operational.begin(), ctx.operational.end(), 1);
    const double area = static_cast<double>(ctx.view.width()) * ctx.view.height();
    const double limit =
        kBiasLimitShares *
        std::sqrt(area / static_cast<double>(std::max<decltype(robots)>(robots, 1)));
    // One robot's share is all the work it can reach: nothing to balance.
    const int rounds = robots > 1 ? kRounds : 0;
    WorkShares shares;
    // The way to the work of robots whose shares hold none: the same in
    // every round, so searched once, when a share first comes out empty.
    std::vector<int> to_work;
    const std::vector<double> pace = pace_of(ctx);
    for (int round = 0; round <= rounds; ++round) {
      shares = partition_work(ctx.view, ctx.states, ctx.operational, ctx.blocked, ctx.motions,
                              bias_, pace);
      if (round < rounds) {
        if (to_work.empty() && any_share_empty(shares, ctx.operational)) {
          to_work = steps_from_work(ctx.view, ctx.states, ctx.blocked);
        }
        balance_biases(shares, ctx.operational, to_work, pace, bias_, limit, kMinShare);
      }
    }
    // Helpers are sent in rounds until one sends nobody (each sends one at
    // least, so there are no more rounds than robots): each helper halves
    // what its share will have left, so kMinShare ends the rounds long
    // before that bound. A cap of a few rounds left a crowd standing, the
    // robots that set out first taking the rounds every horizon
    // (docs/experiments.md, thirty-second session).
    helping_ = assign_helpers(ctx.view, ctx.states, ctx.operational, ctx.blocked, shares, pace,
                              kMinShare, static_cast<int>(robots));
    const std::vector<double> loads = trace_loads(shares, ctx.operational, pace);
    share_cells_ = std::move(shares.cells);
    owner_ = std::move(shares.owner);
    edge_cells_.assign(n, {});
    for (std::size_t r = 0; r < n; ++r) {
      edge_cells_[r] = edge_cells(ctx.view, share_cells_[r]);
    }
    share_idle_robots_out(ctx, pace);
    mark_cells_left_to_others(ctx);
    trace_shares(ctx, loads);
    GuidanceDecision d;
    d.first_step.assign(n, std::nullopt);
    d.all_active = true;
    return d;
  }

  [[nodiscard]] bool sets_terminal_values() const noexcept override { return true; }

  void value_last_states(const GuidanceContext& ctx, std::span<const int> robots,
                         ClusterProblem& problem) const override {
    problem.enable_terminal_values();
    const std::vector<Cell> stranded = stranded_work(ctx, robots, problem.box);
    const double step = terminal_step_value(ctx);
    for (std::size_t j = 0; j < robots.size(); ++j) {
      const auto r = static_cast<std::size_t>(robots[j]);
      // A robot without work of its own heads for the share it helps, or
      // failing that for its second share, or for work stranded in its box.
      const auto& second = idle_cells_[r].empty() ? stranded : idle_cells_[r];
      const auto& help =
          helping_[r] >= 0 ? share_cells_[static_cast<std::size_t>(helping_[r])] : second;
      // Its own share less the cells left to others, unless that is all.
      const bool own_share = !share_cells_[r].empty();
      const bool some_left = left_count_[r] > 0 && left_count_[r] < share_cells_[r].size();
      std::pair<std::vector<Cell>, std::vector<Cell>> kept;
      if (some_left) {
        kept = cells_to_head_for(r);
      }
      const auto& own = some_left ? kept.first : share_cells_[r];
      const auto& own_edge = some_left ? kept.second : edge_cells_[r];
      const auto& targets = own_share ? own : help;
      if (targets.empty()) {
        continue;  // nothing to head for: indifferent where it ends
      }
      // Only the states the robot can reach within the horizon can be its
      // last: the rest of a large cluster's box is valued as the worst.
      const GridRect reach =
          square_around(problem.starts[j].cell, problem.horizon).intersected(problem.box);
      // Its own share's cells at the edge of the work count a step nearer
      // (edge_cells): the share is covered from its edge inward. A robot
      // heading for others' work has no edge cells of its own.
      set_terminal_steps(problem, j,
                         steps_to_targets(ctx.view, ctx.blocked, ctx.motions[r], targets, own_edge,
                                          kEdgeSlack, reach),
                         reach, step);
    }
  }

  // The biases are all that lasts from one horizon to the next: the shares
  // are partitioned afresh in every guide().
  [[nodiscard]] std::string save_state() const override { return nlohmann::json(bias_).dump(); }
  void restore_state(std::string_view state) override {
    if (state.empty()) {
      bias_.clear();
      return;
    }
    bias_ = parse_state(name(), state, [](const nlohmann::json& v) {
              return v.is_array() && std::all_of(v.begin(), v.end(), [](const nlohmann::json& b) {
                       return b.is_number();
                     });
            }).get<std::vector<double>>();
  }

 private:
  static bool any_share_empty(const WorkShares& shares, std::span<const std::uint8_t> operational) {
    for (std::size_t r = 0; r < shares.cells.size(); ++r) {
      if (operational[r] != 0 && shares.cells[r].empty()) {
        return true;
      }
    }
    return false;
  }

  // Each robot's ticks per cell of travel, its forward move's (a
  // turtlebot's turns are the fewer of its steps); empty when untimed.
  static std::vector<double> pace_of(const GuidanceContext& ctx) {
    std::vector<double> pace;
    pace.reserve(ctx.durations.size());
    for (const PrimitiveDurations& d : ctx.durations) {
      pace.push_back(d.forward);
    }
    return pace;
  }

  // Each operational robot's load (share_load), for the trace log only:
  // empty when the log is not at trace.
  [[nodiscard]] static std::vector<double> trace_loads(const WorkShares& shares,
                                                       std::span<const std::uint8_t> operational,
                                                       std::span<const double> pace) {
    std::vector<double> loads;
    if (!logger()->should_log(spdlog::level::trace)) {
      return loads;
    }
    loads.reserve(shares.cells.size());
    for (std::size_t r = 0; r < shares.cells.size(); ++r) {
      loads.push_back(operational[r] != 0 ? share_load(shares, r, pace) : 0.0);
    }
    return loads;
  }

  // Logs, at trace, what this horizon's guidance decided for each
  // operational robot: its share, its load and bias, the cells left to
  // others, and for a robot without work the share it helps or its second
  // share. `loads`: trace_loads, empty when the log is not at trace.
  void trace_shares(const GuidanceContext& ctx, std::span<const double> loads) const {
    if (loads.empty()) {
      return;
    }
    const auto log = logger();
    for (std::size_t r = 0; r < ctx.states.size(); ++r) {
      if (ctx.operational[r] == 0) {
        continue;
      }
      const Cell at = ctx.states[r].cell;
      std::string without;
      if (share_cells_[r].empty()) {
        without = helping_[r] >= 0
                      ? fmt::format(", helps robot {}", helping_[r])
                      : fmt::format(", second share {} work cells", idle_cells_[r].size());
      }
      log->trace(
          "shares: robot {} at ({}, {}): {} work cells ({} left to others), load {:.1f}, "
          "bias {:.2f}{}",
          r, at.x, at.y, share_cells_[r].size(), left_count_[r], loads[r], bias_[r], without);
    }
  }

  // Robots whose share is empty (their way to the work runs through other
  // shares) share all the work out again among themselves, unbalanced:
  // the share's owner may be boxed out of a cell that an idle robot's box
  // holds, and without it both would wait, while sending every idle robot
  // to the nearest work would crowd them into the last few cells. `pace`:
  // each robot's ticks a step, as in the balanced partition.
  void share_idle_robots_out(const GuidanceContext& ctx, std::span<const double> pace) {
    const std::size_t n = ctx.states.size();
    std::vector<std::uint8_t> idle(n, 0);
    bool any = false;
    for (std::size_t r = 0; r < n; ++r) {
      idle[r] = ctx.operational[r] != 0 && share_cells_[r].empty() ? 1 : 0;
      any = any || idle[r] != 0;
    }
    idle_cells_.assign(n, {});
    idle_owner_ = GridArray<std::int32_t>::Constant(ctx.view.height(), ctx.view.width(), -1);
    if (any) {
      const std::vector<double> unbiased(n, 0.0);
      WorkShares second =
          partition_work(ctx.view, ctx.states, idle, ctx.blocked, ctx.motions, unbiased, pace);
      idle_cells_ = std::move(second.cells);
      idle_owner_ = std::move(second.owner);
    }
  }

  // The work inside `box` that no robot of the cluster holds in its share
  // or second share: their holders are boxed out of it (boxes split a
  // large cluster through its median robot), so the cluster's robots that
  // have nothing else to head for take it on.
  [[nodiscard]] std::vector<Cell> stranded_work(const GuidanceContext& ctx,
                                                std::span<const int> robots,
                                                const GridRect& box) const {
    const auto member = [&](std::int32_t r) {
      return r >= 0 && std::find(robots.begin(), robots.end(), r) != robots.end();
    };
    std::vector<Cell> cells;
    for (int y = box.y0; y <= box.y1; ++y) {
      for (int x = box.x0; x <= box.x1; ++x) {
        if (is_work(ctx.view, {x, y}) && owner_(y, x) >= 0 && !member(owner_(y, x)) &&
            !member(idle_owner_(y, x))) {
          cells.push_back({x, y});
        }
      }
    }
    return cells;
  }

  /// Marks the cells of each robot's share that another robot reaches
  /// within kLeftToOthersSteps and at least kLeftToOthersLead steps sooner
  /// (NearestRobots), and counts them by share. That robot covers them
  /// first (covering a visible cell pays whoever covers it), so heading for
  /// them only trails it: a robot behind another in a corridor, whose share
  /// the biases made the corridor ahead of both, would follow it step for
  /// step to the corridor's end, past work of its own beside it. Only the
  /// cells near some robot are looked at.
  void mark_cells_left_to_others(const GuidanceContext& ctx) {
    const NearestRobots nearest(ctx.view, ctx.states, ctx.operational, ctx.blocked, ctx.motions,
                                kLeftToOthersSteps + kLeftToOthersLead);
    left_ = GridArray<std::uint8_t>::Zero(ctx.view.height(), ctx.view.width());
    left_count_.assign(ctx.states.size(), 0);
    for (std::size_t o = 0; o < ctx.states.size(); ++o) {
      const std::optional<GridRect> window = nearest.window_of(o);
      if (!window) {
        continue;
      }
      for (int y = window->y0; y <= window->y1; ++y) {
        for (int x = window->x0; x <= window->x1; ++x) {
          const std::int32_t r = owner_(y, x);
          if (r < 0 || left_(y, x) != 0 || !is_work(ctx.view, {x, y})) {
            continue;
          }
          const std::int32_t others = nearest.others({x, y}, r);
          if (others <= kLeftToOthersSteps &&
              nearest.own({x, y}, static_cast<std::size_t>(r)) >= others + kLeftToOthersLead) {
            left_(y, x) = 1;
            ++left_count_[static_cast<std::size_t>(r)];
          }
        }
      }
    }
  }

  /// Robot r's share and its share's edge cells, less the cells left to
  /// others (mark_cells_left_to_others).
  [[nodiscard]] std::pair<std::vector<Cell>, std::vector<Cell>> cells_to_head_for(
      std::size_t r) const {
    const auto kept = [&](const Cell& c) { return left_(c.y, c.x) == 0; };
    std::pair<std::vector<Cell>, std::vector<Cell>> out;
    std::copy_if(share_cells_[r].begin(), share_cells_[r].end(), std::back_inserter(out.first),
                 kept);
    std::copy_if(edge_cells_[r].begin(), edge_cells_[r].end(), std::back_inserter(out.second),
                 kept);
    return out;
  }

  std::vector<double> bias_;
  std::vector<std::vector<Cell>> share_cells_;
  std::vector<std::vector<Cell>> edge_cells_;  ///< per robot, its share's edge_cells
  std::vector<std::vector<Cell>> idle_cells_;  ///< the idle robots' second shares
  std::vector<std::int32_t> helping_;          ///< the share each idle robot helps, -1 none
  GridArray<std::int32_t> owner_;              ///< each cell's share, -1 for none
  GridArray<std::int32_t> idle_owner_;         ///< each cell's second share, -1 for none
  GridArray<std::uint8_t> left_;               ///< cells left to others, this horizon
  std::vector<std::size_t> left_count_;        ///< per share, its cells left to others
};

detail::Registry<GuidancePolicy>& policies() {
  static detail::Registry<GuidancePolicy> registry(
      "guidance", {{"paper", [] { return std::make_unique<PaperGuidance>(); }},
                   {"frontier", [] { return std::make_unique<FrontierGuidance>(); }},
                   {"shares", [] { return std::make_unique<SharesGuidance>(); }}});
  return registry;
}

}  // namespace

double terminal_step_value(const GuidanceContext& context) noexcept {
  return std::max(kStepValue, kPayingMultiple * context.step_cost);
}

void set_terminal_steps(ClusterProblem& problem, std::size_t robot,
                        const GridArray<std::int32_t>& steps, const GridRect& reach, double step) {
  const std::int32_t farthest = steps.maxCoeff();
  GridArray<double>& table = problem.terminal[robot];
  table.setConstant(-step * (farthest + 1));
  const Eigen::Index row0 = reach.y0 - problem.box.y0;
  const Eigen::Index col0 = Eigen::Index{reach.x0 - problem.box.x0} * problem.state_headings(robot);
  for (Eigen::Index row = 0; row < steps.rows(); ++row) {
    for (Eigen::Index col = 0; col < steps.cols(); ++col) {
      const std::int32_t d = steps(row, col) >= 0 ? steps(row, col) : farthest + 1;
      table(row0 + row, col0 + col) = -step * d;
    }
  }
}

void value_last_states_toward(const GuidanceContext& context, std::span<const Cell> targets,
                              std::span<const Cell> fallback, std::span<const int> robots,
                              ClusterProblem& problem) {
  if (targets.empty() && fallback.empty()) {
    return;
  }
  problem.enable_terminal_values();
  const double step = terminal_step_value(context);
  for (std::size_t j = 0; j < robots.size(); ++j) {
    const GridRect reach =
        square_around(problem.starts[j].cell, problem.horizon).intersected(problem.box);
    const MotionModelKind motion = context.motions[static_cast<std::size_t>(robots[j])];
    GridArray<std::int32_t> steps =
        steps_to_targets(context.view, context.blocked, motion, targets, reach);
    if (steps.maxCoeff() < 0) {
      steps = steps_to_targets(context.view, context.blocked, motion, fallback, reach);
    }
    if (steps.maxCoeff() >= 0) {
      set_terminal_steps(problem, j, steps, reach, step);
    }
  }
}

void register_guidance(std::string name, GuidanceFactory factory) {
  policies().add(std::move(name), std::move(factory));
}

std::vector<std::string_view> guidance_names() {
  return policies().names();
}

std::unique_ptr<GuidancePolicy> make_guidance(std::string_view name) {
  return policies().make(name);
}

}  // namespace rhocop
