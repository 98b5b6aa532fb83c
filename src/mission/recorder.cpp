#include "rhocop/mission/recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_set>
#include <utility>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"

namespace rhocop {
namespace {

void check_starts_on(const WorkspaceGrid& truth, const std::vector<RobotState>& starts) {
  if (starts.empty()) {
    throw Error("a mission needs at least one robot");
  }
  if (starts.size() > static_cast<std::size_t>(limits::kMaxRobots)) {
    throw Error(fmt::format("{} robots exceed the limit of {}", starts.size(), limits::kMaxRobots));
  }
  std::unordered_set<Cell> taken;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const Cell c = starts[r].cell;
    const auto state = truth.state(c);
    if (!state) {
      throw Error(fmt::format("robot {} starts at ({}, {}), outside the {} x {} map", r, c.x, c.y,
                              truth.width(), truth.height()));
    }
    if (*state != CellState::free) {
      throw Error(fmt::format("robot {} starts at ({}, {}), {} cell", r, c.x, c.y,
                              *state == CellState::obstacle ? "an obstacle" : "an unknown"));
    }
    if (!taken.insert(c).second) {
      throw Error(
          fmt::format("robot {} starts at ({}, {}), where another robot starts", r, c.x, c.y));
    }
  }
}

/// The cells of the working robots, then those of the failed ones.
std::pair<std::vector<Cell>, std::vector<Cell>> split_by_failure(std::span<const RobotState> states,
                                                                 std::span<const int> failed) {
  std::pair<std::vector<Cell>, std::vector<Cell>> out;
  for (std::size_t r = 0; r < states.size(); ++r) {
    const bool broken =
        std::find(failed.begin(), failed.end(), static_cast<int>(r)) != failed.end();
    (broken ? out.second : out.first).push_back(states[r].cell);
  }
  return out;
}

/// Once robots have failed, what complete coverage asks for (the run
/// format's rule): the cells covered so far and every free cell 4-connected
/// to a working robot without passing a failed robot's cell. With no robot
/// working, the free cells 4-connected to a start, as if none had failed:
/// a team that broke down has not completed its mission.
std::int64_t still_reachable(const WorkspaceGrid& truth, const std::vector<Cell>& starts,
                             std::span<const RobotState> states, std::span<const int> failed,
                             const GridArray<std::uint8_t>& covered, std::int64_t covered_count) {
  const auto [working, blocked] = split_by_failure(states, failed);
  if (working.empty()) {
    return static_cast<std::int64_t>(reachable_free_cells(truth, starts).size());
  }
  std::int64_t count = covered_count;
  for (const Cell& c : reachable_free_cells(truth, working, blocked)) {
    count += covered(c.y, c.x) == 0 ? 1 : 0;
  }
  return count;
}

}  // namespace

MissionRecorder::MissionRecorder(const WorkspaceGrid& truth, MissionRecord header)
    : truth_(truth), record_(std::move(header)) {
  check_starts_on(truth, record_.starts);
  if (!record_.planner.solve_budget) {
    record_.planner.solve_budget = effective_solve_budget(record_.planner);
  }
  record_.map_width = truth.width();
  record_.map_height = truth.height();
  record_.initial_known.clear();
  record_.horizons.clear();
  record_.trajectories.clear();
  record_.metrics = {};
  record_.stop_reason.clear();
  record_.interrupted = false;
  states_ = record_.starts;
  covered_ = GridArray<std::uint8_t>::Zero(truth.height(), truth.width());
  for (const RobotState& s : states_) {
    start_cells_.push_back(s.cell);
    record_.trajectories.push_back({s});
    covered_(s.cell.y, s.cell.x) = 1;
  }
  covered_count_ = static_cast<std::int64_t>(start_cells_.size());
  newly_covered_ = covered_count_;
  reachable_ = static_cast<std::int64_t>(rhocop::reachable_free_cells(truth, start_cells_).size());
}

void MissionRecorder::merge(GlobalView& view, const LocalView& local) {
  // A cell the global view does not know holds no fact yet, so it takes
  // the local view's knowledge: only the local view's window needs looking at.
  std::vector<KnownCell>& learnt =
      record_.horizons.empty() ? record_.initial_known : record_.horizons.back().discovered;
  const std::size_t before = learnt.size();
  const GridRect& w = local.window();
  for (int y = w.y0; y <= w.y1; ++y) {
    for (int x = w.x0; x <= w.x1; ++x) {
      const Knowledge k = local.knowledge({x, y});
      if (k != Knowledge::unknown && view.knowledge({x, y}) == Knowledge::unknown) {
        learnt.push_back({{x, y}, k == Knowledge::obstacle});
      }
    }
  }
  try {
    view.merge(local);
  } catch (...) {
    learnt.resize(before);
    throw;
  }
}

void MissionRecorder::note_known(const GlobalView& view) {
  if (!record_.horizons.empty()) {
    throw Error(
        "note_known() after the first horizon: what the planner knows at the start "
        "is noted before it plans");
  }
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      if (const Knowledge k = view.knowledge({x, y}); k != Knowledge::unknown) {
        record_.initial_known.push_back({{x, y}, k == Knowledge::obstacle});
      }
    }
  }
}

void MissionRecorder::begin_horizon(const HorizonPlan& plan, double planning_time_s,
                                    std::optional<std::int64_t> plan_start_tick) {
  if (open_) {
    throw Error(fmt::format("horizon {} is still open: end_horizon() it before the next begins",
                            record_.horizons.size() - 1));
  }
  const bool async = record_.team && record_.schedule == TeamSchedule::async;
  if (async != plan_start_tick.has_value()) {
    throw Error(async ? "a horizon of the asynchronous schedule needs the tick its plans start"
                      : "only the asynchronous schedule's horizons have a plan start tick");
  }
  if (plan.trajectories.size() != states_.size()) {
    throw Error(fmt::format("a plan for {} robots in a record of {}", plan.trajectories.size(),
                            states_.size()));
  }
  HorizonRecord h;
  h.index = static_cast<int>(record_.horizons.size());
  h.length = plan.length;
  h.clusters = plan.clusters;
  h.dropped = plan.dropped;
  h.failed = plan.failed;
  h.planning_time_s = planning_time_s;
  h.fallbacks = plan.fallbacks;
  if (async) {
    h.plan_start_tick = *plan_start_tick;
    std::vector<bool> placed(states_.size(), false);
    for (const ClusterAssignment& c : plan.clusters) {
      for (const int r : c.robots) {
        placed[static_cast<std::size_t>(r)] = true;
      }
    }
    for (const int r : plan.dropped) {
      placed[static_cast<std::size_t>(r)] = true;
    }
    for (const int r : plan.failed) {
      placed[static_cast<std::size_t>(r)] = true;
    }
    for (std::size_t r = 0; r < placed.size(); ++r) {
      if (!placed[r]) {
        h.continuing.push_back(static_cast<int>(r));
      }
    }
  }
  record_.horizons.push_back(std::move(h));
  open_ = true;
}

void MissionRecorder::end_horizon(std::span<const Trajectory> executed) {
  if (!open_) {
    throw Error("end_horizon() with no horizon open: begin_horizon() with its plan first");
  }
  HorizonRecord& h = record_.horizons.back();
  if (executed.size() != states_.size()) {
    throw Error(fmt::format("horizon {} executed by {} robots in a record of {}", h.index,
                            executed.size(), states_.size()));
  }
  if (record_.team && record_.schedule == TeamSchedule::async && !executed.empty()) {
    if (executed.front().size() < 2) {
      throw Error(fmt::format("horizon {} executed for no tick", h.index));
    }
    h.length = static_cast<int>(executed.front().size()) - 1;
  }
  for (std::size_t r = 0; r < executed.size(); ++r) {
    if (executed[r].size() != static_cast<std::size_t>(h.length) + 1) {
      throw Error(fmt::format("robot {} executed {} states of a horizon of {} steps ({} states)", r,
                              executed[r].size(), h.length, h.length + 1));
    }
    if (executed[r].front() != states_[r]) {
      throw Error(fmt::format("robot {} begins horizon {} at ({}, {}) but stood at ({}, {})", r,
                              h.index, executed[r].front().cell.x, executed[r].front().cell.y,
                              states_[r].cell.x, states_[r].cell.y));
    }
    for (const RobotState& s : executed[r]) {
      if (!truth_.state(s.cell)) {
        throw Error(fmt::format("robot {} executed a state at ({}, {}), outside the {} x {} map", r,
                                s.cell.x, s.cell.y, truth_.width(), truth_.height()));
      }
    }
  }
  newly_covered_ = 0;
  for (std::size_t r = 0; r < executed.size(); ++r) {
    const Trajectory& tr = executed[r];
    for (std::size_t t = 1; t < tr.size(); ++t) {
      const Cell c = tr[t].cell;
      if (covered_(c.y, c.x) == 0) {
        covered_(c.y, c.x) = 1;
        ++newly_covered_;
      }
      record_.trajectories[r].push_back(tr[t]);
    }
    states_[r] = tr.back();
  }
  covered_count_ += newly_covered_;
  if (h.failed != failed_) {
    failed_ = h.failed;
    reachable_ = still_reachable(truth_, start_cells_, states_, failed_, covered_, covered_count_);
  }
  h.covered_cells = covered_count_;
  open_ = false;
}

std::int64_t MissionRecorder::distance_to_work() const {
  const auto w = static_cast<std::size_t>(truth_.width());
  const auto index = [w](Cell c) {
    return static_cast<std::size_t>(c.y) * w + static_cast<std::size_t>(c.x);
  };
  std::vector<std::int32_t> steps(w * static_cast<std::size_t>(truth_.height()), -1);
  std::vector<Cell> layer;
  for (int y = 0; y < truth_.height(); ++y) {
    for (int x = 0; x < truth_.width(); ++x) {
      if (covered_(y, x) == 0 && truth_.is_free({x, y})) {
        steps[index({x, y})] = 0;
        layer.push_back({x, y});
      }
    }
  }
  const std::vector<Cell> working = split_by_failure(states_, failed_).first;
  const auto all_reached = [&] {
    return std::all_of(working.begin(), working.end(),
                       [&](const Cell& c) { return steps[index(c)] >= 0; });
  };
  for (std::int32_t d = 1; !layer.empty() && !all_reached(); ++d) {
    std::vector<Cell> next;
    for (const Cell& c : layer) {
      for (const Heading h : kHeadings) {
        const Cell n = step(c, h);
        if (truth_.is_free(n) && steps[index(n)] < 0) {
          steps[index(n)] = d;
          next.push_back(n);
        }
      }
    }
    layer = std::move(next);
  }
  std::int64_t total = 0;
  for (const Cell& c : working) {
    total += std::max(0, steps[index(c)]);
  }
  return total;
}

void MissionRecorder::run_clock() {
  if (record_.schedule == TeamSchedule::async) {
    // A step is a tick; the planner plans for plan_latency_ticks a horizon.
    record_.clock = run_tick_by_tick(*record_.team, record_.trajectories,
                                     static_cast<std::int64_t>(record_.plan_latency_ticks) *
                                         static_cast<std::int64_t>(record_.horizons.size()));
    finish_team_metrics();
    return;
  }
  // The planner plans before every horizon while every robot waits.
  std::vector<int> pauses;
  for (const HorizonRecord& h : record_.horizons) {
    pauses.push_back(record_.plan_latency_ticks);
    pauses.insert(pauses.end(), static_cast<std::size_t>(h.length - 1), 0);
  }
  record_.clock = run_synchronously(*record_.team, record_.trajectories, pauses);
  finish_team_metrics();
}

void MissionRecorder::finish_team_metrics() {
  MissionMetrics& m = record_.metrics;
  m.makespan_ticks = record_.clock.step_ends.empty() ? 0 : record_.clock.step_ends.back();
  if (m.makespan_ticks > 0) {
    const auto robot_ticks =
        static_cast<double>(m.makespan_ticks) * static_cast<double>(record_.team->robots.size());
    m.robot_idle_share = 1.0 - static_cast<double>(record_.clock.moving) / robot_ticks;
    m.planner_busy_share =
        static_cast<double>(record_.clock.paused) / static_cast<double>(m.makespan_ticks);
  }
}

MissionRecord MissionRecorder::finish(std::string stop_reason, bool interrupted) && {
  if (open_) {
    record_.horizons.pop_back();  // its plan never ran
    open_ = false;
  }
  record_.stop_reason = std::move(stop_reason);
  record_.interrupted = interrupted;
  MissionMetrics& m = record_.metrics;
  m = {};
  m.iterations = static_cast<int>(record_.horizons.size());
  for (const HorizonRecord& h : record_.horizons) {
    m.planning_time_s += h.planning_time_s;
    m.total_horizon_length += h.length;
  }
  m.behaviour = measure_behaviour(record_);
  m.total_path_length = m.behaviour.rotate_steps + m.behaviour.forward_steps;
  m.avg_path_length =
      static_cast<double>(m.total_path_length) / static_cast<double>(states_.size());
  m.covered_cells = covered_count_;
  m.reachable_free_cells = reachable_;
  m.coverage_ratio = static_cast<double>(covered_count_) / static_cast<double>(reachable_);
  m.complete = complete() && !interrupted;
  if (record_.team) {
    run_clock();
  }
  return std::move(record_);
}

}  // namespace rhocop
