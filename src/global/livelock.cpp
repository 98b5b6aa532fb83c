#include "global/livelock.hpp"

#include <algorithm>

namespace rhocop {

LivelockTargets livelock_targets(const GlobalView& view) {
  LivelockTargets targets;
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      const Cell c{x, y};
      if (view.known_free(c) && view.status(c) == CoverageStatus::visible) {
        targets.first.push_back(c);
      } else if (view.status(c) == CoverageStatus::unexplored &&
                 std::ranges::any_of(kHeadings, [&](Heading h) {
                   return view.contains(step(c, h)) && view.known_free(step(c, h));
                 })) {
        targets.otherwise.push_back(c);
      }
    }
  }
  return targets;
}

LivelockRepair livelock_repair(int without_progress, int stalled, const GlobalPlannerParams& params,
                               bool policy_sets_terminal_values) {
  LivelockRepair repair;
  repair.livelocked = without_progress >= kLivelockAfter;
  repair.grow_lone_box = repair.livelocked && !params.grow_boxes;
  const int livelock_stretch = without_progress - kLivelockAfter + 1;
  const bool stretched_out =
      repair.grow_lone_box && livelock_stretch > params.lmin + params.rho_cluster + kLivelockAfter;
  repair.value_ends = repair.livelocked && (params.grow_boxes || stretched_out) &&
                      params.potential_field && !policy_sets_terminal_values;
  repair.stretch =
      repair.grow_lone_box && !stretched_out ? std::max(stalled, livelock_stretch) : stalled;
  return repair;
}

}  // namespace rhocop
