#pragma once
// The asynchronous schedule of a team mission (docs/teams.md): robots ask
// for plans as theirs run out, and the planner plans them around the
// others' committed plans while those keep moving. Internal to run_mission.

#include <functional>
#include <span>
#include <string>

#include "rhocop/global/global_planner.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/recorder.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"

namespace rhocop::detail {

/// How a mission on the asynchronous schedule ended.
struct AsyncOutcome {
  std::string stop_reason;
  bool interrupted = false;
};

/// What robot `r` reports of the states it passed through.
using ReportOf = std::function<LocalView(std::size_t r, const Trajectory& states)>;

/// Runs the mission of `team` tick by tick from the recorder's starts,
/// `view` holding what the robots know there. At each request the
/// planner's answer comes params.plan_latency_ticks later; robots sense
/// whenever their state changes. Robot r breaks down at the first request
/// it would make for horizon fail_at[r] or later: it finishes the plan it
/// is following and stands there for good, asking for no more. Stops when
/// every reachable free cell is covered (the makespan's end), when every
/// robot has broken down, at params.max_horizons plans, after
/// params.stall_horizons without progress, or on params.stop.
[[nodiscard]] AsyncOutcome run_async_schedule(const RobotTeam& team, const MissionParams& params,
                                              std::span<const int> fail_at, GlobalPlanner& planner,
                                              MissionRecorder& recorder, GlobalView& view,
                                              const ReportOf& report);

}  // namespace rhocop::detail
