#include "rhocop/mission/mission.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <unordered_set>
#include <utility>

#include "core/enum_names.hpp"
#include "mission/async_schedule.hpp"
#include "mission/mission_loop.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/logging.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/mission/recorder.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"

namespace rhocop {

namespace {
constexpr detail::EnumNames kMissionModes{std::array{
    std::pair{MissionMode::rhocop, std::string_view{"rhocop"}},
    std::pair{MissionMode::ideal, std::string_view{"ideal"}},
    std::pair{MissionMode::solo, std::string_view{"solo"}},
    std::pair{MissionMode::total, std::string_view{"total"}},
}};
constexpr detail::EnumNames kTeamSchedules{std::array{
    std::pair{TeamSchedule::sync, std::string_view{"sync"}},
    std::pair{TeamSchedule::async, std::string_view{"async"}},
}};
}  // namespace

std::string_view mission_mode_name(MissionMode mode) noexcept {
  return kMissionModes.name(mode);
}

std::optional<MissionMode> parse_mission_mode(std::string_view name) noexcept {
  return kMissionModes.parse(name);
}

std::vector<std::string_view> mission_mode_names() {
  return kMissionModes.names();
}

std::string_view team_schedule_name(TeamSchedule schedule) noexcept {
  return kTeamSchedules.name(schedule);
}

std::optional<TeamSchedule> parse_team_schedule(std::string_view name) noexcept {
  return kTeamSchedules.parse(name);
}

std::vector<std::string_view> team_schedule_names() {
  return kTeamSchedules.names();
}

void team_up_for_schedule(MissionParams& params, std::span<const RobotState> starts) {
  if (params.team || (params.schedule == TeamSchedule::sync && params.plan_latency_ticks == 0)) {
    return;
  }
  params.team = team_of_one_type(starts, params.motion, params.sensor);
  params.sensor.reset();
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
    throw Error(fmt::format("{} {} not fit on the {} {} of the largest free region", count,
                            count == 1 ? "robot does" : "robots do", cells.size(),
                            cells.size() == 1 ? "cell" : "cells"));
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
    for (std::size_t r = 0; r < record.trajectories.size(); ++r) {
      const Trajectory& tr = record.trajectories[r];
      const RobotState& from = tr[t - 1];
      const RobotState& to = tr[t];
      if (to.cell != from.cell) {
        ++b.forward_steps;
        b.forward_onto_covered += covered.contains(to.cell) ? 1 : 0;
        entered.push_back(to.cell);
      } else if (record.motion_of(r) == MotionModelKind::turtlebot && to.heading != from.heading) {
        ++b.rotate_steps;
      } else {
        ++b.wait_steps;
      }
    }
    covered.insert(entered.begin(), entered.end());
  }
  return b;
}

namespace {

/// The failures asked for, as the first horizon in which each robot stands
/// still for good (never: int max). Throws Error for robots that do not
/// exist, negative horizons and a robot given two failures.
std::vector<int> failure_horizons(std::span<const RobotFailure> failures, std::size_t n) {
  std::vector<int> fail_at(n, std::numeric_limits<int>::max());
  for (const RobotFailure& f : failures) {
    if (f.robot < 0 || static_cast<std::size_t>(f.robot) >= n) {
      throw Error(fmt::format("failure of robot {}: no such robot in a team of {} (ids from 0)",
                              f.robot, n));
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
  return fail_at;
}

/// The checks of a team that check_team_on() passed, and the sensor its
/// record states: the farthest reach of the types' range finders, all
/// round, which bounds what any robot sees.
RangeFinderParams team_sensor(const RobotTeam& team, const MissionParams& params) {
  if (params.sensor_model || params.sensor) {
    throw Error("a team's robots sense with their types' range finders: give no other sensor");
  }
  if (const MotionModelKind motion = team.type_of(0).motion;
      team.one_motion_model() && motion != params.motion) {
    throw Error(fmt::format("the team's robots move by the {} model but the mission's is {}",
                            motion_model_name(motion), motion_model_name(params.motion)));
  }
  int reach = 1;
  for (const RobotType& type : team.types) {
    reach = std::max(reach, type.range_finder().range);
  }
  if (params.plan_latency_ticks < 0 || params.plan_latency_ticks > 1'000'000) {
    throw Error(
        fmt::format("planning latency {} ticks: must be 0 to 1000000", params.plan_latency_ticks));
  }
  return {reach, 360.0};
}

/// The record's header: what the mission is, before any horizon.
MissionRecord mission_header(const WorkspaceGrid& truth, std::string source,
                             std::vector<RobotState> starts, const MissionParams& params) {
  MissionRecord record;
  record.mode = params.mode;
  record.motion = params.motion;
  record.seed = params.seed;
  record.map_source = std::move(source);
  record.planner = params.planner;
  if (params.mode == MissionMode::total) {
    record.planner.single_cluster = true;
    if (record.planner.fixed_horizon == 0) {
      record.planner.fixed_horizon = record.planner.lmin;
    }
  }
  record.sensor = params.sensor.value_or(default_range_finder(params.motion));
  if (params.sensor_model) {
    const int reach = params.sensor_model->reach();
    if (reach < 1 || reach > limits::kMaxSensorRange) {
      throw Error(fmt::format("sensor '{}' has a reach of {}: must be 1 to {}",
                              params.sensor_model->name(), reach, limits::kMaxSensorRange));
    }
    record.sensor = {reach, 360.0};
  }
  if (record.sensor.range < 1) {
    // Under full observability the sensor would not matter, but the run
    // format (docs/run-record.md) has no record with a range below 1.
    throw Error(
        "sensor range 0: must be at least 1 (a robot that sees only its own cell never learns "
        "of a free cell to move to, and a run record's range is positive)");
  }
  if (params.team) {
    check_team_on(*params.team, truth);
    record.sensor = team_sensor(*params.team, params);
    record.team = params.team;
    record.plan_latency_ticks = params.plan_latency_ticks;
    record.schedule = params.schedule;
    if (starts != params.team->starts()) {
      throw Error("a team mission starts where the team's robots start: pass the team's starts");
    }
  } else {
    check_sensor_fits_motion(params.motion, record.sensor);  // a team checks each type's
  }
  record.motion = record.team ? record.team->type_of(0).motion : params.motion;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    if (record.motion_of(r) == MotionModelKind::grid) {
      starts[r].heading = Heading::north;  // the grid model has no heading
      if (record.team) {
        record.team->robots[r].start.heading = Heading::north;
      }
    }
  }
  record.starts = std::move(starts);
  record.failures = params.failures;
  record.map_width = truth.width();
  record.map_height = truth.height();
  return record;
}

/// rhocop's range finder as a SensorModel, for a mission without one of
/// the caller's.
class RangeFinderModel final : public SensorModel {
 public:
  explicit RangeFinderModel(const RangeFinderParams& params) : finder_(params) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "range finder"; }
  [[nodiscard]] int reach() const noexcept override { return finder_.reach(); }
  void observe(const WorkspaceGrid& truth, const RobotState& pose,
               std::vector<CellObservation>& out) const override {
    finder_.observe(truth, pose, out);
  }

 private:
  RangeFinder finder_;
};

/// A caller's sensor, its promises checked: every observation on the map
/// and within reach, so that the record stays one the validator accepts.
class CheckedSensor {
 public:
  explicit CheckedSensor(const SensorModel& sensor) : sensor_(sensor) {}
  [[nodiscard]] int reach() const noexcept { return sensor_.reach(); }
  void observe(const WorkspaceGrid& truth, const RobotState& pose,
               std::vector<CellObservation>& out) const {
    const std::size_t first = out.size();
    sensor_.observe(truth, pose, out);
    const double reach = sensor_.reach();
    for (std::size_t i = first; i < out.size(); ++i) {
      const Cell c = out[i].cell;
      const double dx = c.x - pose.cell.x;
      const double dy = c.y - pose.cell.y;
      if (!truth.contains(c) || dx * dx + dy * dy > reach * reach) {
        throw Error(fmt::format(
            "sensor '{}' observed ({}, {}) from ({}, {}): off the {} x {} map or beyond its reach "
            "of {}",
            sensor_.name(), c.x, c.y, pose.cell.x, pose.cell.y, truth.width(), truth.height(),
            sensor_.reach()));
      }
    }
  }

 private:
  const SensorModel& sensor_;
};

/// What robot `r` reports of a horizon it ran along `trajectory`: under
/// partial observability what it sensed (III-A), under full the cells it
/// covered.
LocalView report_of(const WorkspaceGrid& truth, const Trajectory& trajectory,
                    const CheckedSensor& sensor, const MissionParams& params) {
  if (partial_observability(params.mode)) {
    return sense_along(truth, std::span<const RobotState>(trajectory), sensor, params.eta);
  }
  LocalView local(truth.width(), truth.height(), params.eta);
  for (const RobotState& s : trajectory) {
    local.mark_covered(s.cell);
  }
  return local;
}

}  // namespace

MissionRecord run_mission(const WorkspaceGrid& truth, std::string source,
                          std::vector<RobotState> starts, const MissionParams& params) {
  if (params.mode == MissionMode::solo && starts.size() != 1) {
    throw Error(fmt::format("solo mode has one robot, not {}", starts.size()));
  }
  if (params.max_horizons < 1 || params.stall_horizons < 1) {
    throw Error("max horizons and stall horizons must be at least 1");
  }
  if (!params.team && params.plan_latency_ticks != 0) {
    throw Error(
        "a planning latency in ticks needs a team (MissionParams::team; "
        "team_up_for_schedule makes one of placed robots)");
  }
  if (params.schedule == TeamSchedule::async && !params.team) {
    throw Error(
        "the asynchronous schedule needs a team (MissionParams::team; "
        "team_up_for_schedule makes one of placed robots)");
  }
  if (!params.eta.valid()) {
    throw Error(fmt::format("eta_min {} and eta_max {}: need 0 <= eta_min < eta_max <= 1",
                            params.eta.eta_min, params.eta.eta_max));
  }
  MissionRecord head = mission_header(truth, std::move(source), std::move(starts), params);
  GlobalPlanner planner =
      head.team ? GlobalPlanner(head.planner, *head.team, params.seed, params.threads)
                : GlobalPlanner(head.planner, head.motion, params.seed, params.threads);
  head.planner.solve_budget = planner.solve_budget();  // the record says which budget ran
  MissionRecorder recorder(truth, std::move(head));
  const MissionRecord& header = recorder.header();
  const std::size_t n = header.starts.size();
  const std::vector<int> fail_at = failure_horizons(params.failures, n);
  // Each robot's sensor: the caller's, the record's range finder, or its
  // type's range finder.
  std::vector<std::shared_ptr<const SensorModel>> models;
  if (header.team) {
    for (const RobotType& type : header.team->types) {
      models.push_back(std::make_shared<const RangeFinderModel>(type.range_finder()));
    }
  } else {
    models.push_back(params.sensor_model ? params.sensor_model
                                         : std::make_shared<const RangeFinderModel>(header.sensor));
  }
  std::vector<CheckedSensor> sensors;
  for (std::size_t r = 0; r < n; ++r) {
    sensors.emplace_back(
        *models[header.team ? static_cast<std::size_t>(header.team->robots[r].type) : 0]);
  }

  const auto log = logger();
  log->info("mission {}: {} robots, {} mode, {} motion, {} x {} map", header.map_source, n,
            mission_mode_name(params.mode), header.motion_name(), truth.width(), truth.height());
  const auto started = std::chrono::steady_clock::now();

  // What the planner knows before the first horizon: everything (full
  // observability) or what the robots sense from their starts.
  GlobalView view = partial_observability(params.mode) ? GlobalView(truth.width(), truth.height())
                                                       : GlobalView::fully_observed(truth);
  if (!partial_observability(params.mode)) {
    recorder.note_known(view);
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (fail_at[r] != 0) {  // broken from the start, it never reports
      recorder.merge(view, report_of(truth, Trajectory{header.starts[r]}, sensors[r], params));
    }
  }

  if (header.team && header.schedule == TeamSchedule::async) {
    detail::AsyncOutcome outcome =
        detail::run_async_schedule(*header.team, params, fail_at, planner, recorder, view,
                                   [&](std::size_t r, const Trajectory& states) {
                                     return report_of(truth, states, sensors[r], params);
                                   });
    log->info("mission {}: {} horizons, {}", header.map_source, recorder.horizons(),
              outcome.stop_reason);
    return std::move(recorder).finish(std::move(outcome.stop_reason), outcome.interrupted);
  }

  detail::StallWatch stall;
  int failed_now = 0;  // robots the last plan knew as failed
  std::string stop_reason;
  bool interrupted = false;
  while (true) {
    const int k = recorder.horizons();
    if (recorder.complete()) {
      stop_reason = "complete: every reachable free cell is covered";
      break;
    }
    if (static_cast<std::size_t>(failed_now) == n) {
      stop_reason = "stopped: every robot has broken down";
      break;
    }
    if (k >= params.max_horizons) {
      stop_reason = fmt::format("stopped at the limit of {} horizons", params.max_horizons);
      break;
    }
    if (stall.stalled() >= params.stall_horizons) {
      stop_reason = detail::StallWatch::stop_reason(params.stall_horizons);
      break;
    }
    if (params.stop.stop_requested()) {
      stop_reason = "interrupted";
      interrupted = true;
      break;
    }
    std::vector<int> failed;  // broken down by now, the planner told by missing reports
    for (std::size_t r = 0; r < n; ++r) {
      if (fail_at[r] <= k) {
        failed.push_back(static_cast<int>(r));
      }
    }
    const auto plan_started = std::chrono::steady_clock::now();
    const HorizonPlan plan =
        planner.plan(view, recorder.states(), recorder.newly_covered(), failed, params.stop);
    if (params.stop.stop_requested()) {
      stop_reason = "interrupted";  // the plan of this horizon is never executed
      interrupted = true;
      break;
    }
    recorder.begin_horizon(
        plan,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_started).count());
    // The robots execute their plans and sense in every state (III-A); a
    // robot that breaks down at the end of this horizon never reports it.
    for (std::size_t r = 0; r < n; ++r) {
      if (fail_at[r] != k + 1) {
        recorder.merge(view, report_of(truth, plan.trajectories[r], sensors[r], params));
      }
    }
    const std::int64_t covered_before = recorder.covered_cells();
    recorder.end_horizon(plan.trajectories);
    failed_now = static_cast<int>(plan.failed.size());
    if (log->should_log(spdlog::level::info)) {
      log->info("horizon {}: L = {}, {} clusters, {} / {} cells covered, planned in {:.3f} s{}", k,
                plan.length, plan.clusters.size(), recorder.covered_cells(),
                recorder.reachable_free_cells(), recorder.header().horizons.back().planning_time_s,
                plan.fallbacks > 0 ? fmt::format(", {} clusters not proven optimal", plan.fallbacks)
                                   : std::string());
    }
    stall.after_horizon(recorder, covered_before);
    detail::report_progress(params, recorder, started);
  }
  log->info("mission {}: {} horizons, {}", header.map_source, recorder.horizons(), stop_reason);
  return std::move(recorder).finish(std::move(stop_reason), interrupted);
}

MissionRecord run_mission(const LoadedWorkspace& workspace, std::vector<RobotState> starts,
                          const MissionParams& params) {
  MissionRecord record = run_mission(workspace.grid, workspace.source, std::move(starts), params);
  record.map_cell_size_m = workspace.coarsened_to_m;
  record.map_coarsening = workspace.coarsening;
  return record;
}

}  // namespace rhocop
