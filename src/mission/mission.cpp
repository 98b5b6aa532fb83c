#include "rhocop/mission/mission.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <unordered_set>
#include <utility>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/logging.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"

namespace rhocop {

std::string_view mission_mode_name(MissionMode mode) noexcept {
  switch (mode) {
    case MissionMode::rhocop: return "rhocop";
    case MissionMode::ideal: return "ideal";
    case MissionMode::solo: return "solo";
    case MissionMode::total: break;
  }
  return "total";
}

std::optional<MissionMode> parse_mission_mode(std::string_view name) noexcept {
  for (MissionMode m :
       {MissionMode::rhocop, MissionMode::ideal, MissionMode::solo, MissionMode::total}) {
    if (mission_mode_name(m) == name) {
      return m;
    }
  }
  return std::nullopt;
}

std::vector<RobotState> place_robots(const WorkspaceGrid& grid, int count, std::uint64_t seed,
                                     Heading heading) {
  if (count < 1 || count > limits::kMaxRobots) {
    throw Error(fmt::format("{} robots: must be in 1..{}", count, limits::kMaxRobots));
  }
  const FreeComponents components = free_components(grid);
  const auto largest = components.largest();
  std::vector<Cell> cells;
  if (largest) {
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (components.label(y, x) == *largest) {
          cells.push_back({x, y});
        }
      }
    }
  }
  if (static_cast<std::size_t>(count) > cells.size()) {
    throw Error(fmt::format("{} robots do not fit on the {} cells of the largest free region",
                            count, cells.size()));
  }
  Rng rng(seed);
  // A partial shuffle picks `count` distinct cells.
  std::vector<RobotState> robots;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng.below(cells.size() - i));
    std::swap(cells[i], cells[j]);
    robots.push_back({cells[i], heading});
  }
  return robots;
}

namespace {

bool partial_observability(MissionMode mode) {
  return mode == MissionMode::rhocop || mode == MissionMode::solo;
}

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

/// Merges `local` into `view` (Eq. 7), appending to `learnt` the cells
/// `view` did not know before and now does, with their state. A cell the
/// global view does not know holds no fact yet, so it takes the local
/// view's knowledge: only the local view's window needs looking at.
void merge_noting(GlobalView& view, const LocalView& local, std::vector<KnownCell>& learnt) {
  const GridRect& w = local.window();
  for (int y = w.y0; y <= w.y1; ++y) {
    for (int x = w.x0; x <= w.x1; ++x) {
      const Knowledge k = local.knowledge({x, y});
      if (k != Knowledge::unknown && view.knowledge({x, y}) == Knowledge::unknown) {
        learnt.push_back({{x, y}, k == Knowledge::obstacle});
      }
    }
  }
  view.merge(local);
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

/// The stall rule's measure of progress toward the work: the steps, summed
/// over the working robots, from each to the nearest free cell not yet
/// covered, through free cells of the true map (a search from every such
/// cell at once, ending when each working robot is reached). A robot with
/// no such cell in reach adds nothing.
std::int64_t distance_to_work(const WorkspaceGrid& truth, const GridArray<std::uint8_t>& covered,
                              std::span<const RobotState> states, std::span<const int> failed) {
  const auto w = static_cast<std::size_t>(truth.width());
  const auto index = [w](Cell c) {
    return static_cast<std::size_t>(c.y) * w + static_cast<std::size_t>(c.x);
  };
  std::vector<std::int32_t> steps(w * static_cast<std::size_t>(truth.height()), -1);
  std::vector<Cell> layer;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      if (covered(y, x) == 0 && truth.is_free({x, y})) {
        steps[index({x, y})] = 0;
        layer.push_back({x, y});
      }
    }
  }
  const std::vector<Cell> working = split_by_failure(states, failed).first;
  const auto all_reached = [&] {
    return std::all_of(working.begin(), working.end(),
                       [&](const Cell& c) { return steps[index(c)] >= 0; });
  };
  for (std::int32_t d = 1; !layer.empty() && !all_reached(); ++d) {
    std::vector<Cell> next;
    for (const Cell& c : layer) {
      for (const Heading h : kHeadings) {
        const Cell n = step(c, h);
        if (truth.is_free(n) && steps[index(n)] < 0) {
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

}  // namespace

double MissionBehaviour::share(std::int64_t part) const noexcept {
  const std::int64_t all = robot_steps();
  return all > 0 ? static_cast<double>(part) / static_cast<double>(all) : 0.0;
}

double MissionBehaviour::forward_onto_covered_share() const noexcept {
  return forward_steps > 0
             ? static_cast<double>(forward_onto_covered) / static_cast<double>(forward_steps)
             : 0.0;
}

MissionBehaviour measure_behaviour(const MissionRecord& record) {
  MissionBehaviour b;
  std::unordered_set<Cell> covered;
  for (const Trajectory& tr : record.trajectories) {
    covered.insert(tr.front().cell);
  }
  std::int64_t covered_before = static_cast<std::int64_t>(covered.size());
  for (const HorizonRecord& h : record.horizons) {
    b.horizons_without_gain += h.covered_cells <= covered_before ? 1 : 0;
    covered_before = h.covered_cells;
  }
  std::unordered_set<int> dropped;
  for (const HorizonRecord& h : record.horizons) {
    dropped.insert(h.dropped.begin(), h.dropped.end());
    b.dropped_robot_steps += static_cast<std::int64_t>(h.dropped.size()) * h.length;
  }
  b.dropped_robots = static_cast<int>(dropped.size());
  const std::size_t steps = record.trajectories.empty() ? 0 : record.trajectories[0].size();
  std::vector<Cell> entered;
  for (std::size_t t = 1; t < steps; ++t) {
    entered.clear();
    for (const Trajectory& tr : record.trajectories) {
      const RobotState& from = tr[t - 1];
      const RobotState& to = tr[t];
      if (to.cell != from.cell) {
        ++b.forward_steps;
        b.forward_onto_covered += covered.contains(to.cell) ? 1 : 0;
        entered.push_back(to.cell);
      } else if (record.motion == MotionModelKind::turtlebot && to.heading != from.heading) {
        ++b.rotate_steps;
      } else {
        ++b.wait_steps;
      }
    }
    covered.insert(entered.begin(), entered.end());
  }
  return b;
}

MissionRecord run_mission(const WorkspaceGrid& truth, std::string source,
                          std::vector<RobotState> starts, const MissionParams& params) {
  check_starts_on(truth, starts);
  if (params.mode == MissionMode::solo && starts.size() != 1) {
    throw Error(fmt::format("solo mode has one robot, not {}", starts.size()));
  }
  if (params.max_horizons < 1 || params.stall_horizons < 1) {
    throw Error("max horizons and stall horizons must be at least 1");
  }
  if (!params.eta.valid()) {
    throw Error(fmt::format("eta_min {} and eta_max {}: need 0 <= eta_min < eta_max <= 1",
                            params.eta.eta_min, params.eta.eta_max));
  }
  const std::size_t n = starts.size();
  // fail_at[r]: the first horizon in which robot r stands still for good.
  std::vector<int> fail_at(n, std::numeric_limits<int>::max());
  for (const RobotFailure& f : params.failures) {
    if (f.robot < 0 || static_cast<std::size_t>(f.robot) >= n) {
      throw Error(
          fmt::format("failure of robot {}: there are {} robots (0..{})", f.robot, n, n - 1));
    }
    if (f.horizon < 0) {
      throw Error(fmt::format("failure of robot {} at horizon {}: horizons count from 0", f.robot,
                              f.horizon));
    }
    if (fail_at[static_cast<std::size_t>(f.robot)] != std::numeric_limits<int>::max()) {
      throw Error(fmt::format("robot {} is given more than one failure", f.robot));
    }
    fail_at[static_cast<std::size_t>(f.robot)] = f.horizon;
  }
  const bool grid_model = params.motion == MotionModelKind::grid;
  for (RobotState& s : starts) {
    if (grid_model) {
      s.heading = Heading::north;  // the grid model has no heading
    }
  }
  MissionRecord record;
  record.mode = params.mode;
  record.motion = params.motion;
  record.seed = params.seed;
  record.map_width = truth.width();
  record.map_height = truth.height();
  record.map_source = std::move(source);
  record.planner = params.planner;
  if (params.mode == MissionMode::total) {
    record.planner.single_cluster = true;
    if (record.planner.fixed_horizon == 0) {
      record.planner.fixed_horizon = record.planner.lmin;
    }
  }
  record.sensor = params.sensor.value_or(default_range_finder(params.motion));
  record.starts = starts;
  record.failures = params.failures;
  const RangeFinder sensor(record.sensor);
  if (record.sensor.range < 1) {
    // Under full observability the sensor would not matter, but the run
    // format (docs/run-record.md) has no record with a range below 1.
    throw Error(
        "sensor range 0: must be at least 1 (a robot that sees only its own cell never learns "
        "of a free cell to move to, and a run record's range is positive)");
  }
  GlobalPlanner planner(record.planner, params.motion, params.seed, params.threads);

  const auto log = logger();
  log->info("mission {}: {} robots, {} mode, {} motion, {} x {} map", record.map_source, n,
            mission_mode_name(params.mode), motion_model_name(params.motion), truth.width(),
            truth.height());
  const auto started = std::chrono::steady_clock::now();
  std::vector<Cell> start_cells;
  start_cells.reserve(n);
  for (const RobotState& s : starts) {
    start_cells.push_back(s.cell);
  }
  std::int64_t reachable =
      static_cast<std::int64_t>(reachable_free_cells(truth, start_cells).size());

  // What the planner knows before the first horizon: everything (full
  // observability) or what the robots sense from their starts.
  GlobalView view = partial_observability(params.mode) ? GlobalView(truth.width(), truth.height())
                                                       : GlobalView::fully_observed(truth);
  if (!partial_observability(params.mode)) {
    for (int y = 0; y < truth.height(); ++y) {
      for (int x = 0; x < truth.width(); ++x) {
        record.initial_known.push_back({{x, y}, !truth.is_free({x, y})});
      }
    }
  }
  for (std::size_t r = 0; r < n; ++r) {
    const RobotState& s = starts[r];
    if (fail_at[r] == 0) {
      continue;  // broken from the start: it never reports
    }
    if (partial_observability(params.mode)) {
      merge_noting(view, sense_along(truth, std::span<const RobotState>(&s, 1), sensor, params.eta),
                   record.initial_known);
    } else {
      LocalView at_start(truth.width(), truth.height(), params.eta);
      at_start.mark_covered(s.cell);
      view.merge(at_start);
    }
  }

  GridArray<std::uint8_t> covered = GridArray<std::uint8_t>::Zero(truth.height(), truth.width());
  std::int64_t covered_count = 0;
  for (const Cell& c : start_cells) {
    covered_count += covered(c.y, c.x) == 0 ? 1 : 0;
    covered(c.y, c.x) = 1;
  }
  record.trajectories.reserve(n);
  for (const RobotState& s : starts) {
    record.trajectories.push_back({s});
  }
  std::vector<RobotState> states = starts;
  std::int64_t newly_covered = covered_count;
  // Horizons since the last progress: a new cell covered, or the team
  // nearer the work than it has been since then (distance_to_work), so
  // that a long journey to the last work is not taken for a stall.
  int stalled = 0;
  std::int64_t nearest_to_work = std::numeric_limits<std::int64_t>::max();
  std::vector<int> failed_recorded;  // the last horizon's `failed`
  while (true) {
    const int k = static_cast<int>(record.horizons.size());
    if (covered_count >= reachable) {
      record.stop_reason = "complete: every reachable free cell is covered";
      break;
    }
    if (failed_recorded.size() == n) {
      record.stop_reason = "stopped: every robot has broken down";
      break;
    }
    if (static_cast<int>(record.horizons.size()) >= params.max_horizons) {
      record.stop_reason = fmt::format("stopped at the limit of {} horizons", params.max_horizons);
      break;
    }
    if (stalled >= params.stall_horizons) {
      record.stop_reason =
          fmt::format("stopped: in {} horizons no new cell covered and the team no nearer the work",
                      params.stall_horizons);
      break;
    }
    if (params.stop.stop_requested()) {
      record.stop_reason = "interrupted";
      record.interrupted = true;
      break;
    }
    std::vector<int> failed;  // broken down by now, the planner told by missing reports
    for (std::size_t r = 0; r < n; ++r) {
      if (fail_at[r] <= k) {
        failed.push_back(static_cast<int>(r));
      }
    }
    const auto plan_started = std::chrono::steady_clock::now();
    HorizonPlan plan = planner.plan(view, states, newly_covered, failed, params.stop);
    if (params.stop.stop_requested()) {
      record.stop_reason = "interrupted";  // the plan of this horizon is never executed
      record.interrupted = true;
      break;
    }
    HorizonRecord h;
    h.planning_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_started).count();
    h.index = static_cast<int>(record.horizons.size());
    h.length = plan.length;
    h.dropped = plan.dropped;
    h.failed = plan.failed;
    h.fallbacks = plan.fallbacks;

    // The robots execute their plans and sense in every state (III-A).
    newly_covered = 0;
    for (std::size_t r = 0; r < n; ++r) {
      const Trajectory& tr = plan.trajectories[r];
      // A robot that breaks down at the end of this horizon never reports it.
      const bool reports = fail_at[r] != k + 1;
      if (reports && partial_observability(params.mode)) {
        merge_noting(view, sense_along(truth, std::span<const RobotState>(tr), sensor, params.eta),
                     h.discovered);
      } else if (reports) {
        LocalView local(truth.width(), truth.height(), params.eta);
        for (const RobotState& s : tr) {
          local.mark_covered(s.cell);
        }
        view.merge(local);
      }
      for (std::size_t t = 1; t < tr.size(); ++t) {
        const Cell c = tr[t].cell;
        if (covered(c.y, c.x) == 0) {
          covered(c.y, c.x) = 1;
          ++newly_covered;
        }
        record.trajectories[r].push_back(tr[t]);
      }
      states[r] = tr.back();
    }
    covered_count += newly_covered;
    if (h.failed != failed_recorded) {
      failed_recorded = h.failed;
      reachable =
          still_reachable(truth, start_cells, states, failed_recorded, covered, covered_count);
    }
    h.covered_cells = covered_count;
    h.clusters = std::move(plan.clusters);
    if (log->should_log(spdlog::level::info)) {
      log->info("horizon {}: L = {}, {} clusters, {} / {} cells covered, planned in {:.3f} s{}",
                h.index, h.length, h.clusters.size(), covered_count, reachable, h.planning_time_s,
                h.fallbacks > 0 ? fmt::format(", {} clusters not proven optimal", h.fallbacks)
                                : std::string());
    }
    record.horizons.push_back(std::move(h));
    if (newly_covered > 0) {
      stalled = 0;
      nearest_to_work = std::numeric_limits<std::int64_t>::max();
    } else if (const std::int64_t d = distance_to_work(truth, covered, states, failed_recorded);
               d < nearest_to_work) {
      stalled = 0;
      nearest_to_work = d;
    } else {
      ++stalled;
    }
    if (params.on_horizon) {
      params.on_horizon(
          {static_cast<int>(record.horizons.size()), covered_count, reachable,
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()});
    }
  }

  log->info("mission {}: {} horizons, {}", record.map_source, record.horizons.size(),
            record.stop_reason);
  MissionMetrics& m = record.metrics;
  m.iterations = static_cast<int>(record.horizons.size());
  for (const HorizonRecord& h : record.horizons) {
    m.planning_time_s += h.planning_time_s;
    m.total_horizon_length += h.length;
  }
  m.behaviour = measure_behaviour(record);
  m.total_path_length = m.behaviour.rotate_steps + m.behaviour.forward_steps;
  m.avg_path_length = static_cast<double>(m.total_path_length) / static_cast<double>(n);
  m.covered_cells = covered_count;
  m.reachable_free_cells = reachable;
  m.coverage_ratio = static_cast<double>(covered_count) / static_cast<double>(reachable);
  m.complete = covered_count >= reachable && !record.interrupted;
  return record;
}

MissionRecord run_mission(const LoadedWorkspace& workspace, std::vector<RobotState> starts,
                          const MissionParams& params) {
  MissionRecord record = run_mission(workspace.grid, workspace.source, std::move(starts), params);
  record.map_cell_size_m = workspace.coarsened_to_m;
  record.map_coarsening = workspace.coarsening;
  return record;
}

}  // namespace rhocop
