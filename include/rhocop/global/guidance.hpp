#pragma once
/// @file
/// The guidance seam: what each robot's horizon should value beyond the
/// cells it can cover now (Section IV-C2 and rhocop's far-sighted policy),
/// the way CoveragePlanner is the seam for one cluster's solve.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/global/utility.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/planning/cluster_problem.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// What a guidance policy is told of a horizon.
struct GuidanceContext {
  const GlobalView& view;                     ///< the global view (Eq. 7)
  std::span<const RobotState> states;         ///< every robot's state, by id
  std::span<const std::uint8_t> operational;  ///< 1: neither dropped nor failed
  /// Cells of dropped and failed robots, indexed (y, x): obstacles for good.
  const GridArray<std::uint8_t>& blocked;
  int horizon = 1;  ///< L of this horizon
  /// Every robot's motion model, by id (a heterogeneous team mixes them).
  std::span<const MotionModelKind> motions;
  double field_strength = 1.0;  ///< peak utility a field gives a covered cell
  /// The dearest primitive's cost beyond waiting: what a guided step must
  /// pay for (a policy raises its fields where the costs would outweigh them).
  double step_cost = 0.2;
  /// Eq. 10's weights, for a policy that shapes cell values the same way.
  UtilityWeights weights{};
  /// Per robot, by id, the ticks its primitives take when plans are timed
  /// (an asynchronous plan request of a mixed team); empty when every
  /// robot's step takes one tick, as in synchronous horizons.
  std::span<const PrimitiveDurations> durations{};
};

/// What a guidance policy decided for a horizon.
struct GuidanceDecision {
  /// Per robot: the first cell of the path it is led along, if any. A
  /// cluster with such a robot keeps one active, and a turtlebot its plan
  /// leaves idle turns toward that cell.
  std::vector<std::optional<Cell>> first_step;
  /// Plan every operational robot: no dormant robots (IV-A4) and so none to
  /// drop (IV-C1). Far-sighted policies give every robot work of its own.
  bool all_active = false;
};

/// A guidance policy. The global planner calls guide() once per horizon, in
/// order, then value_last_states() for each cluster problem it builds; a
/// policy may remember what it decided from one horizon to the next (the
/// planner owns one policy per mission).
class GuidancePolicy {
 public:
  GuidancePolicy() = default;
  GuidancePolicy(const GuidancePolicy&) = delete;
  GuidancePolicy& operator=(const GuidancePolicy&) = delete;
  virtual ~GuidancePolicy() = default;

  /// A short name: "paper", "frontier", "shares".
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;

  /// Adds the policy's field to `utility` (Eq. 9-10 on entry, indexed (y, x))
  /// and decides this horizon's guidance.
  [[nodiscard]] virtual GuidanceDecision guide(const GuidanceContext& context,
                                               GridArray<double>& utility) = 0;

  /// Sets terminal values (ClusterProblem::terminal) on `problem`, whose
  /// robot j is robot `robots[j]`, for the horizon guide() has just decided
  /// from the same `context`. It is called for several problems at once,
  /// from the threads that solve them, so it must not change the policy.
  /// The default leaves the problem without terminal values.
  virtual void value_last_states(const GuidanceContext& context, std::span<const int> robots,
                                 ClusterProblem& problem) const {
    static_cast<void>(context);
    static_cast<void>(robots);
    static_cast<void>(problem);
  }

  /// Whether value_last_states() sets terminal values: they draw each
  /// robot on past its horizon's end. For a policy that does not, the
  /// planner's livelock repair sets its own, toward the nearest work
  /// (docs/algorithm.md, step 3): a field alone can pay for going round.
  [[nodiscard]] virtual bool sets_terminal_values() const noexcept { return false; }

  /// What the policy carries from one horizon to the next, as text that
  /// restore_state() reads back (GlobalPlanner::save_state). The default
  /// carries nothing: "".
  [[nodiscard]] virtual std::string save_state() const { return {}; }
  /// Resumes from what save_state() wrote. Throws Error for text it cannot
  /// read, leaving the policy as it was; the default accepts only "".
  virtual void restore_state(std::string_view state);
};

/// Makes a new policy for each mission (or GlobalPlanner) that names it: a
/// policy may keep state from one horizon to the next.
using GuidanceFactory = std::function<std::unique_ptr<GuidancePolicy>()>;

/// Makes the policy `factory` builds available under `name` to
/// make_guidance(), and so to every GlobalPlanner, mission, bench and
/// configuration file of this program (GlobalPlannerParams::guidance).
/// value_last_states() is called from several threads at once, one cluster
/// each. Thread-safe. Throws Error for an empty factory, a name already
/// taken (paper, frontier and shares are rhocop's), or a name that is not
/// 1-64 letters, digits, '-' and '_'.
void register_guidance(std::string name, GuidanceFactory factory);

/// The names make_guidance() accepts: paper, frontier, shares, then those
/// registered.
[[nodiscard]] std::vector<std::string_view> guidance_names();

/// A new policy called `name`; throws Error for an unknown name.
[[nodiscard]] std::unique_ptr<GuidancePolicy> make_guidance(std::string_view name);

}  // namespace rhocop
