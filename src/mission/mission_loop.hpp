#pragma once
// What both of run_mission's loops (the synchronous horizons and the
// asynchronous schedule) do after each horizon: the stall rule and the
// progress callback. Internal to run_mission.

#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/recorder.hpp"

namespace rhocop::detail {

/// Horizons since the last progress: a new cell covered, a cell of the
/// map learnt, a robot where it has not stood since either (a pose: cell
/// and heading), or the team nearer the work than it has been since either
/// (distance_to_work). So a long journey to the last work is not taken for
/// a stall, even one along an aisle whose nearest uncovered cells lie
/// behind its shelves, nor is a long search of unknown cells that all turn
/// out to be obstacles (shelves seen edge-on by a narrow sensor), nor the
/// journey back from one. A livelock steps between poses it has held. Each
/// cell is covered and learnt at most once, each robot holds each pose once
/// between those, and the team's distance only falls, so a mission still
/// ends.
class StallWatch {
 public:
  /// Counts the horizon the recorder just closed, which began with
  /// `covered_before` cells covered.
  void after_horizon(const MissionRecorder& recorder, std::int64_t covered_before) {
    if (recorder.covered_cells() > covered_before || recorder.newly_learnt() > 0) {
      stalled_ = 0;
      nearest_to_work_ = std::numeric_limits<std::int64_t>::max();
      poses_held_.clear();
      hold_poses(recorder);
    } else if (hold_poses(recorder)) {
      stalled_ = 0;
    } else if (const std::int64_t d = recorder.distance_to_work(); d < nearest_to_work_) {
      stalled_ = 0;
      nearest_to_work_ = d;
    } else {
      ++stalled_;
    }
  }
  [[nodiscard]] int stalled() const noexcept { return stalled_; }
  /// The stop reason once stalled() has reached `horizons`.
  [[nodiscard]] static std::string stop_reason(int horizons) {
    return fmt::format(
        "stopped: in {} horizons no new cell covered or learnt, no robot in a new pose and the "
        "team no nearer the work",
        horizons);
  }

 private:
  /// Notes where each robot stands; whether any pose is new.
  bool hold_poses(const MissionRecorder& recorder) {
    const auto width = static_cast<std::uint64_t>(recorder.covered().cols());
    const auto cells = width * static_cast<std::uint64_t>(recorder.covered().rows());
    bool moved_on = false;
    const std::vector<RobotState>& states = recorder.states();
    for (std::uint64_t r = 0; r < states.size(); ++r) {
      const Cell c = states[r].cell;
      const std::uint64_t cell =
          (static_cast<std::uint64_t>(c.y) * width) + static_cast<std::uint64_t>(c.x);
      const std::uint64_t pose =
          ((r * cells + cell) * kHeadings.size()) + static_cast<std::uint64_t>(states[r].heading);
      moved_on = poses_held_.insert(pose).second || moved_on;
    }
    return moved_on;
  }

  int stalled_ = 0;
  std::int64_t nearest_to_work_ = std::numeric_limits<std::int64_t>::max();
  std::unordered_set<std::uint64_t> poses_held_;  ///< (robot, cell, heading) since the last reset
};

/// Tells params.on_horizon, if set, where the mission stands.
inline void report_progress(const MissionParams& params, const MissionRecorder& recorder,
                            std::chrono::steady_clock::time_point started) {
  if (params.on_horizon) {
    params.on_horizon(
        {recorder.horizons(), recorder.covered_cells(), recorder.reachable_free_cells(),
         std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()});
  }
}

}  // namespace rhocop::detail
