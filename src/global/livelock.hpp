#pragma once
/// @file
/// Livelocks (docs/algorithm.md, step 3): when a run of horizons without
/// progress makes one, and how a horizon repairs it.
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// Horizons in a row without progress (without_progress) that make a
/// livelock (docs/algorithm.md). In a livelock every robot of a cluster
/// is planned: dormant robots in an aisle held the active one behind them
/// for good. Where boxes are not grown (the paper's L_min boxes) a lone
/// robot's box also grows to the horizon (its work may lie just beyond
/// the box), and the horizon stretches one step a horizon as in a stall:
/// with horizons of L_min = 2 steps any two cells of a crowd's overlapping
/// path fields (IV-C2) pay as much as the two a robot's own path leads
/// to, and a cluster of 16 robots stepped back and forth on them. Where
/// boxes are grown and the guidance sets no terminal values (the paper's
/// fields, frontier paths), each robot's last state is valued by its
/// steps to the work instead (livelock_targets): a robot with a short
/// sensor circled a field's covered cells round the cell at its centre,
/// which lay one step beyond every horizon. Where boxes are not grown,
/// the last states are valued so only once the stretch has been at its
/// cap for another kLivelockAfter horizons: a stretched horizon's solves
/// may all run out of budget.
inline constexpr int kLivelockAfter = 4;

/// What a livelocked horizon's robots head for: the visible free cells,
/// the work itself (`first`); only for a robot with none in reach, the
/// unexplored cells next to known-free ones (`otherwise`), so that a robot
/// ends facing one, where its sensor sees it, rather than merely beside
/// it. A narrow sensor leaves whole aisles next to unknown shelves, and a
/// robot anywhere in one is already beside such a cell.
struct LivelockTargets {
  std::vector<Cell> first;
  std::vector<Cell> otherwise;
};

[[nodiscard]] LivelockTargets livelock_targets(const GlobalView& view);

/// How a horizon repairs a livelock (kLivelockAfter, docs/algorithm.md).
struct LivelockRepair {
  /// kLivelockAfter horizons without progress: every robot is planned.
  bool livelocked = false;
  /// Where boxes are not grown (the preset): a lone robot's box grows to
  /// the horizon, which stretches one step a horizon up to a cap.
  bool grow_lone_box = false;
  /// The last states are valued by their steps to the work
  /// (value_last_states_toward), and the fields that held the team plan
  /// none of the horizon.
  bool value_ends = false;
  /// Steps the horizon stretches: a stall's, or the preset's repair's.
  int stretch = 0;
};

/// The repair after `without_progress` horizons without progress and
/// `stalled` in which nothing moved. Where boxes are grown the last states
/// are valued at once; where they are not, only once the stretch has been
/// at its cap for another kLivelockAfter horizons (the horizon then
/// returns to its length). Never where the policy's own terminal values
/// are the repair, nor without the fields.
LivelockRepair livelock_repair(int without_progress, int stalled, const GlobalPlannerParams& params,
                               bool policy_sets_terminal_values);

}  // namespace rhocop
