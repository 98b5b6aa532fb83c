#include "mission/async_schedule.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>

#include "mission/mission_loop.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/logging.hpp"
#include "rhocop/team/timed_plan.hpp"

namespace rhocop::detail {
namespace {

/// One robot's committed plan: its state at every tick from 0 to `end`,
/// parked in the last one after, and the primitives of its latest plan.
struct Committed {
  TimedTrajectory states;
  std::vector<TimedPrimitive> primitives;
  MotionModel model;

  [[nodiscard]] std::int64_t end() const { return static_cast<std::int64_t>(states.size()) - 1; }
  [[nodiscard]] const RobotState& at(std::int64_t tick) const {
    return states[static_cast<std::size_t>(std::min(tick, end()))];
  }
  /// Its states from tick `from` to tick `to`, parked past its end.
  [[nodiscard]] Trajectory between(std::int64_t from, std::int64_t to) const {
    Trajectory out;
    for (std::int64_t t = from; t <= to; ++t) {
      out.push_back(at(t));
    }
    return out;
  }
};

/// The team in the mission's clock: every robot's committed plan, the
/// cells covered, and what the robots sense as they go.
class Clock {
 public:
  Clock(const RobotTeam& team, MissionRecorder& recorder, GlobalView& view, const ReportOf& report)
      : team_(team),
        recorder_(recorder),
        view_(view),
        report_(report),
        covered_(recorder.covered()),
        covered_count_(recorder.covered_cells()) {
    for (std::size_t r = 0; r < recorder.states().size(); ++r) {
      robots_.push_back({{recorder.states()[r]}, {}, MotionModel(team.type_of(r).motion)});
    }
  }

  [[nodiscard]] std::int64_t now() const noexcept { return now_; }
  [[nodiscard]] const std::vector<Committed>& robots() const noexcept { return robots_; }
  [[nodiscard]] bool complete() const noexcept {
    return covered_count_ >= recorder_.reachable_free_cells();
  }

  /// Runs the committed plans on to tick `to`: each robot whose state
  /// changes senses from its new state (III-A). Returns the tick at which
  /// the last reachable free cell was covered, if that came first.
  std::optional<std::int64_t> advance(std::int64_t to) {
    for (std::int64_t t = now_ + 1; t <= to; ++t) {
      now_ = t;
      for (std::size_t r = 0; r < robots_.size(); ++r) {
        const RobotState& s = robots_[r].at(t);
        if (s == robots_[r].at(t - 1)) {
          continue;
        }
        recorder_.merge(view_, report_(r, Trajectory{s}));
        if (covered_(s.cell.y, s.cell.x) == 0) {
          covered_(s.cell.y, s.cell.x) = 1;
          ++covered_count_;
        }
      }
      if (complete()) {
        return t;
      }
    }
    return std::nullopt;
  }

  /// The cells the robots other than `asking` hold in each tick after
  /// `start`, until every one of them is parked (PlanRequest::held).
  [[nodiscard]] std::vector<std::vector<Cell>> held_after(std::int64_t start,
                                                          const std::vector<int>& asking) const {
    std::vector<std::size_t> others;
    std::int64_t last = start;
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      if (!std::binary_search(asking.begin(), asking.end(), static_cast<int>(r))) {
        others.push_back(r);
        last = std::max(last, robots_[r].end());
      }
    }
    std::vector<std::vector<Cell>> held;
    for (std::int64_t t = start + 1; t <= last + 1; ++t) {
      std::vector<Cell>& cells = held.emplace_back();
      for (const std::size_t r : others) {
        const Committed& c = robots_[r];
        const SweptCells held_now = held_during(c.model, c.primitives, c.states, t);
        for (const Cell& cell : held_now.span()) {
          cells.push_back(cell);
        }
      }
    }
    return held;
  }

  /// Robot r follows `plan` (tick by tick, its first state where it
  /// stands) from tick `start`, having waited there since its last plan ended.
  void commit(std::size_t r, std::int64_t start, const Trajectory& plan) {
    Committed& c = robots_[r];
    if (c.end() > start || plan.empty() || plan.front() != c.states.back()) {
      throw Error(
          fmt::format("robot {}'s new plan does not start where and when its last ends", r));
    }
    c.states.resize(static_cast<std::size_t>(start) + 1, c.states.back());
    std::vector<std::string> problems;
    c.primitives = timed_primitives(team_.type_of(r), r, plan, problems);
    if (!problems.empty()) {
      throw Error(fmt::format("the planner's plan breaks the clock: {}", problems.front()));
    }
    for (TimedPrimitive& p : c.primitives) {
      p.begin += start;
      p.end += start;
    }
    c.states.insert(c.states.end(), plan.begin() + 1, plan.end());
  }

 private:
  const RobotTeam& team_;
  MissionRecorder& recorder_;
  GlobalView& view_;
  const ReportOf& report_;
  std::vector<Committed> robots_;
  GridArray<std::uint8_t> covered_;
  std::int64_t covered_count_ = 0;
  std::int64_t now_ = 0;
};

}  // namespace

AsyncOutcome run_async_schedule(const RobotTeam& team, const MissionParams& params,
                                std::span<const int> fail_at, GlobalPlanner& planner,
                                MissionRecorder& recorder, GlobalView& view,
                                const ReportOf& report) {
  const std::int64_t latency = params.plan_latency_ticks;
  const auto started = std::chrono::steady_clock::now();
  Clock clock(team, recorder, view, report);
  AsyncOutcome out;
  std::int64_t planner_free = 0;
  std::int64_t interval_start = 0;  // the open horizon's first tick
  bool open = false;
  StallWatch stall;
  std::vector<int> failed;  // broken down by now, sorted: they ask for no plan again
  const auto broken = [&](std::size_t r) {
    return std::binary_search(failed.begin(), failed.end(), static_cast<int>(r));
  };
  // Ends the open horizon at tick `at` with what every robot did.
  const auto close_horizon = [&](std::int64_t at) {
    std::vector<Trajectory> executed;
    for (const Committed& c : clock.robots()) {
      executed.push_back(c.between(interval_start, at));
    }
    const std::int64_t covered_before = recorder.covered_cells();
    recorder.end_horizon(executed);
    open = false;
    stall.after_horizon(recorder, covered_before);
    report_progress(params, recorder, started);
  };
  const auto finish_at = [&](std::int64_t at, std::string why) {
    if (open && at > interval_start) {
      close_horizon(at);
    }
    out.stop_reason = std::move(why);
  };
  const std::string complete = "complete: every reachable free cell is covered";
  while (true) {
    if (clock.complete()) {
      finish_at(clock.now(), complete);
      break;
    }
    if (recorder.horizons() >= params.max_horizons) {
      finish_at(clock.now(),
                fmt::format("stopped at the limit of {} horizons", params.max_horizons));
      break;
    }
    if (stall.stalled() >= params.stall_horizons) {
      finish_at(clock.now(), StallWatch::stop_reason(params.stall_horizons));
      break;
    }
    if (params.stop.stop_requested()) {
      finish_at(clock.now(), "interrupted");
      out.interrupted = true;
      break;
    }
    // The next request: the robots whose plans end first ask `latency`
    // ticks before, once the planner is free.
    std::int64_t first_end = std::numeric_limits<std::int64_t>::max();
    for (std::size_t r = 0; r < clock.robots().size(); ++r) {
      if (!broken(r)) {
        first_end = std::min(first_end, clock.robots()[r].end());
      }
    }
    const std::int64_t asked = std::max(planner_free, first_end - latency);
    if (const auto done = clock.advance(asked)) {
      finish_at(*done, complete);
      break;
    }
    const std::int64_t start = asked + latency;
    PlanRequest request;
    std::vector<RobotState> states;
    for (std::size_t r = 0; r < clock.robots().size(); ++r) {
      const Committed& c = clock.robots()[r];
      if (c.end() <= start && !broken(r)) {
        if (fail_at[r] <= recorder.horizons()) {
          failed.insert(std::upper_bound(failed.begin(), failed.end(), static_cast<int>(r)),
                        static_cast<int>(r));
        } else {
          request.asking.push_back(static_cast<int>(r));
        }
      }
      states.push_back(c.states.back());
    }
    if (request.asking.empty()) {
      if (failed.size() < clock.robots().size()) {
        continue;  // the robots that would have asked have broken down
      }
      // The last robot has broken down, every plan has run out by `start`
      // (a robot breaks down only once its plan ends), and nothing moves
      // after. A last horizon of one tick lists the whole team failed, as
      // the synchronous schedule's does, so the record says who broke down.
      if (const auto done = clock.advance(start)) {
        finish_at(*done, complete);
        break;
      }
      if (open) {
        close_horizon(start);
      }
      interval_start = start;
      HorizonPlan last;
      last.length = 1;
      last.failed = failed;
      last.trajectories.resize(clock.robots().size());
      recorder.begin_horizon(last, 0.0, start);
      open = true;
      finish_at(start + 1, "stopped: every robot has broken down");
      break;
    }
    request.held = clock.held_after(start, request.asking);
    // Plans as long as the planner takes to answer: the next is asked for
    // that long before they end, and arrives as they do.
    request.min_steps = static_cast<int>(std::min<std::int64_t>(latency, limits::kMaxHorizon));
    const auto plan_started = std::chrono::steady_clock::now();
    const HorizonPlan plan = planner.plan_requested(view, states, request, failed, params.stop);
    const double planning_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_started).count();
    if (params.stop.stop_requested()) {
      finish_at(clock.now(), "interrupted");  // the plan is never executed
      out.interrupted = true;
      break;
    }
    if (const auto done = clock.advance(start)) {
      finish_at(*done, complete);  // the plan is never executed
      break;
    }
    if (open) {
      close_horizon(start);
      interval_start = start;
    }
    recorder.begin_horizon(plan, planning_time_s, start);
    open = true;
    for (const int r : request.asking) {
      clock.commit(static_cast<std::size_t>(r), start,
                   plan.trajectories[static_cast<std::size_t>(r)]);
    }
    planner_free = start;
    logger()->debug("tick {}: planned {} robots from tick {} ({} ticks at most)", asked,
                    request.asking.size(), start, plan.length);
  }
  return out;
}

}  // namespace rhocop::detail
