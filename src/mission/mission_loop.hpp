#pragma once
// What both of run_mission's loops (the synchronous horizons and the
// asynchronous schedule) do after each horizon: the stall rule and the
// progress callback. Internal to run_mission.

#include <chrono>
#include <cstdint>
#include <limits>

#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/recorder.hpp"

namespace rhocop::detail {

/// Horizons since the last progress: a new cell covered, a cell of the
/// map learnt, or the team nearer the work than it has been since then
/// (distance_to_work), so that a long journey to the last work is not
/// taken for a stall, nor a long search of unknown cells that all turn out
/// to be obstacles (shelves seen edge-on by a narrow sensor). Every cell
/// is learnt at most once, so a mission still ends.
class StallWatch {
 public:
  /// Counts the horizon the recorder just closed, which began with
  /// `covered_before` cells covered.
  void after_horizon(const MissionRecorder& recorder, std::int64_t covered_before) {
    if (recorder.covered_cells() > covered_before) {
      stalled_ = 0;
      nearest_to_work_ = std::numeric_limits<std::int64_t>::max();
    } else if (recorder.newly_learnt() > 0) {
      stalled_ = 0;
    } else if (const std::int64_t d = recorder.distance_to_work(); d < nearest_to_work_) {
      stalled_ = 0;
      nearest_to_work_ = d;
    } else {
      ++stalled_;
    }
  }
  [[nodiscard]] int stalled() const noexcept { return stalled_; }

 private:
  int stalled_ = 0;
  std::int64_t nearest_to_work_ = std::numeric_limits<std::int64_t>::max();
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
