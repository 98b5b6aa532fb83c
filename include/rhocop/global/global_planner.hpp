#pragma once
/// @file
/// The global planner (Section IV): one horizon's plan for every robot,
/// from the global view.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "rhocop/core/limits.hpp"
#include "rhocop/global/utility.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/planning/coverage_planner.hpp"
#include "rhocop/team/robot_team.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// The guidance policy rhocop uses unless told otherwise (docs/experiments.md).
inline constexpr std::string_view kDefaultGuidance = "shares";

/// The global planner's parameters. The defaults are the paper's Table VII
/// except where measurement chose better (docs/experiments.md): shares
/// guidance, whose terminal values carry the team-level plan, and with
/// them horizons of one step (L_min 1 rather than 2, rho 1 rather than 4:
/// every step replanned from what the robots have just seen covered
/// faster than any longer horizon); `preset_paper()` gives exactly the
/// paper's choices.
struct GlobalPlannerParams {
  int lmin = 1;             ///< L_min, the shortest horizon (Table VII: 2)
  int rho_cluster = 1;      ///< rho, threshold on the largest cluster (Table VII: 4)
  double rho_active = 1.5;  ///< rho of IV-A4, for the number of active robots (Table VII: 1.5)
  /// -M of Eq. 9a (Table VII: 5), kept for the record and the paper
  /// preset only: no plan reads it, because obstacle and unexplored cells
  /// are forbidden in the cluster problem instead (M -> infinity, see
  /// cell_utilities()).
  double M = 5.0;
  UtilityWeights weights;       ///< w_U, w_V, w_C of Eq. 10 (Table VII: MLM)
  double kappa = 0.5;           ///< threshold on kappa of Eq. 14 (Table VII: 0.5)
  bool drop_robots = true;      ///< IV-C1: drop dormant robots when kappa is low
  bool potential_field = true;  ///< IV-C2
  /// The GuidancePolicy (make_guidance): "paper", "frontier" or "shares".
  std::string guidance{kDefaultGuidance};
  double field_strength = 1.0;           ///< peak utility the field gives a covered cell
  PrimitiveCosts costs;                  ///< cost(gamma)
  std::string planner{kDefaultPlanner};  ///< the CoveragePlanner: "bnb" or "z3"
  /// Deterministic budget per cluster solve (nodes or rlimit): the mission
  /// is the same on every machine, whatever the load. Unset: the planner's
  /// own default_budget() (bnb 100,000 nodes, z3 2,000,000 rlimit units);
  /// effective_solve_budget() says which.
  std::optional<std::uint64_t> solve_budget;
  double solve_time_limit_s = 60.0;  ///< a safety net per cluster solve
  /// Plan every robot in one cluster over the whole map (the TOTAL scheme).
  bool single_cluster = false;
  /// When a horizon neither moved a robot to another cell nor covered
  /// anything, look one step further in the next, up to L_min + rho more: a
  /// myopic plan (nothing pays within L steps) gets the horizon it needs.
  /// rhocop's addition.
  bool stretch_when_stalled = true;
  int fixed_horizon = 0;  ///< > 0: every horizon has this length (TOTAL)
  /// Clusters of more robots are cut in two until none is (split_clusters);
  /// at most limits::kMaxClusterRobots. rhocop's addition (the paper preset: the limit).
  int max_cluster_robots = 16;
  /// Steps in which every active robot of a cluster waits are moved to the
  /// end of its plan, and the horizon ends after the last step in which some
  /// robot moves or turns: with waiting free, an optimal plan may wait first
  /// and move later, which only delays the next plan. rhocop's addition;
  /// the paper executes all L steps.
  bool skip_idle_steps = true;
  /// Each cluster's box is widened toward L around its robots as far as it
  /// stays disjoint from the others (grow_boxes): the paper's L_min boxes
  /// stop a lone robot after L_min steps of an L-step horizon. rhocop's
  /// addition; false in the paper preset.
  bool grow_boxes = true;

  /// Throws Error naming the first impossible value.
  void check() const;
};

/// The largest value a weight, cost, threshold or strength of
/// GlobalPlannerParams may take: past it, sums of utilities lose the
/// precision the planners compare them with.
inline constexpr double kMaxParameter = 1e6;
/// The smallest cluster cap (GlobalPlannerParams::max_cluster_robots):
/// below it the cut boxes leave robots strips too narrow to pass each
/// other, and a dense team deadlocks (a cap of 2 stalled 16 robots on
/// room-32-32-4; 4 and 8 completed every map tried).
inline constexpr int kMinClusterCap = 4;

/// The budget each cluster solve of `params` gets: its solve_budget, or
/// the default_budget() of the planner it names. Throws Error for a
/// planner no one registered.
[[nodiscard]] std::uint64_t effective_solve_budget(const GlobalPlannerParams& params);

/// The paper's configuration: Table VII, MLM weights, its potential field.
[[nodiscard]] GlobalPlannerParams preset_paper();

/// One cluster of one horizon, as the record lists it.
struct ClusterAssignment {
  std::vector<int> robots;   ///< sorted robot ids
  GridRect box;              ///< disjoint from the other clusters' boxes
  std::vector<int> active;   ///< planned for
  std::vector<int> dormant;  ///< held still, obstacles to the others
  PlanStatus status = PlanStatus::optimal;
  bool fell_back = false;  ///< the cluster's plan is all-wait after a failure
};

/// A request of the asynchronous schedule (docs/teams.md): plan only the
/// robots that asked, in ticks, around the others' committed plans.
struct PlanRequest {
  /// The robots to plan, sorted ids, none of them failed.
  std::vector<int> asking;
  /// held[t - 1]: the cells the robots not asking hold during tick t of
  /// the new plans (t = 1, 2, ...), their committed plans running on; past
  /// the last entry, the cells of the last (each parked where its plan
  /// ends). No asking robot's cell may be in any.
  std::vector<std::vector<Cell>> held;
  /// Steps the plans should last at least, 0 for no minimum. A planner
  /// that takes d ticks to answer is asked d ticks before plans end, so a
  /// plan shorter than d leaves its robots waiting for the next: the
  /// asynchronous schedule asks for at least its latency. 0 to
  /// limits::kMaxHorizon.
  int min_steps = 0;
};

/// A horizon's plan for every robot; for a PlanRequest, for the robots that
/// asked.
struct HorizonPlan {
  int length = 0;                           ///< L(tau)
  std::vector<ClusterAssignment> clusters;  ///< partition the operational robots
  std::vector<int> dropped;                 ///< R-bar, sorted; only grows
  /// Per robot, length + 1 states. For a PlanRequest, states tick by tick:
  /// each asking robot's up to its last change of state (one tick for a
  /// robot that only waits), so plans end robot by robot;
  /// the other robots' are empty.
  std::vector<Trajectory> trajectories;
  std::vector<int> failed;  ///< robots broken down, sorted; only grows
  /// Cluster solves a limit stopped: their plans are the best safe plan the
  /// planner had in hand (all-wait when it had none).
  int fallbacks = 0;
  /// The work the operational robots could reach when the horizon was
  /// planned: visible free cells and known-free cells on the frontier
  /// (next to unexplored ones), through known-free cells that no dropped or
  /// failed robot holds. 0 means nothing is left that the view knows of:
  /// an external loop's mission is done.
  std::int64_t reachable_work = 0;

  /// True while reachable_work says the robots have something to do.
  [[nodiscard]] bool work_left() const noexcept { return reachable_work > 0; }
};

/// The robots not where `plan` has them after `step` of its steps (0 ..
/// plan.length): states[r] is robot r's state now, compared cell and
/// heading with plan.trajectories[r][step]. The plan is collision-free only
/// in lockstep; when a robot lags or strays, hold every robot where it is
/// (each robot on its own cell is safe) and call GlobalPlanner::plan from
/// the states they are in (docs/integration.md). Throws Error for a step
/// outside the plan or another number of robots.
[[nodiscard]] std::vector<int> robots_off_plan(const HorizonPlan& plan, int step,
                                               std::span<const RobotState> states);

/// When a horizon's planning must end. Each cluster solve stops at the
/// first of these (and its own budget, GlobalPlannerParams::solve_budget
/// and solve_time_limit_s) with the best plan it has: the horizon plan is
/// still whole and safe, its cut solves counted in HorizonPlan::fallbacks.
struct HorizonLimits {
  HorizonLimits() = default;
  /// Only a stop token, as plan() took before.
  HorizonLimits(std::stop_token token) : stop(std::move(token)) {}  // NOLINT: implicit on purpose

  /// The wall-clock time by which the horizon's solves stop (best effort,
  /// as SolveLimits::deadline).
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// A termination condition of the caller's, polled by the solves from
  /// their threads (SolveLimits::stop_when).
  std::function<bool()> stop_when;
  /// Cooperative cancellation from another thread.
  std::stop_token stop;

  /// A deadline `seconds` from now.
  static HorizonLimits within(double seconds);
};

/// The global planner. It keeps what the paper's planner carries from one
/// horizon to the next: the horizon index, the dropped robots and kappa.
class GlobalPlanner {
 public:
  /// Throws Error for impossible parameters or an unknown planner.
  GlobalPlanner(GlobalPlannerParams params, MotionModelKind motion, std::uint64_t seed,
                int threads = 0);
  /// A planner for a team of robot types (docs/teams.md): robot r moves by
  /// its type's motion model (a team may mix them) at its type's costs, or
  /// params.costs for a type without; plan() takes exactly the team's
  /// robots. Throws Error as the other, and for a team check_team() refuses.
  GlobalPlanner(GlobalPlannerParams params, const RobotTeam& team, std::uint64_t seed,
                int threads = 0);
  ~GlobalPlanner();
  GlobalPlanner(const GlobalPlanner&) = delete;
  GlobalPlanner& operator=(const GlobalPlanner&) = delete;
  /// A planner moves with its state; the one moved from can only be
  /// destroyed or assigned to (plan() throws Error).
  GlobalPlanner(GlobalPlanner&&) noexcept;
  GlobalPlanner& operator=(GlobalPlanner&&) noexcept;

  /// Plans the next horizon from `view` for robots in `states`, given how
  /// many cells the previous horizon covered (for kappa, Eq. 14; the first
  /// call's value is not read: nobody is dropped before a horizon ran). Robots
  /// only ever enter cells `view` knows to be free. The robots in `failed`
  /// have broken down: they are static obstacles from now on, like dropped
  /// robots, and in no cluster (a dropped robot stays dropped). `limits`
  /// (a deadline, a condition of the caller's, a stop token) cut the
  /// cluster solves short: each returns the best plan in hand.
  ///
  /// The state's rules (docs/integration.md): a robot's id is its position
  /// in `states`, and a planner plans for one team: after the first plan,
  /// another number of robots is an Error. A robot once in `failed` stays
  /// failed (listing it again is harmless, leaving it out changes nothing).
  /// plan() is not to be called from two threads at once on one planner;
  /// it solves clusters on its own threads.
  /// Throws Error, naming the robot, when a state is outside `view`, a
  /// working robot's cell is not one `view` knows as free, a heading is
  /// not valid or two robots share a cell, for a failed robot that is
  /// not one of `states`, and for a negative `newly_covered_last`.
  [[nodiscard]] HorizonPlan plan(const GlobalView& view, std::span<const RobotState> states,
                                 std::int64_t newly_covered_last, std::span<const int> failed = {},
                                 const HorizonLimits& limits = {});

  /// The asynchronous schedule's planning (docs/teams.md): plans only the
  /// robots of `request.asking`, in ticks (each primitive taking its robot
  /// type's ticks, the robot holding its cells all the while), keeping
  /// clear of `request.held`. `states` holds every robot's state: an asking
  /// robot's where its new plan starts, any other's where its committed
  /// plan ends (the guidance shares out the work from there). Clusters,
  /// boxes and roles are formed among the asking robots only, each
  /// cluster planning L steps (IV-A2) of its own slowest robot, and nobody
  /// is dropped (an idle robot waits a tick and asks again). No plan ends
  /// in a cell another robot holds later. The horizon grows, as with
  /// stretch_when_stalled, for a robot whose plans left it in its cell.
  /// Throws Error as plan() does, and for
  /// a request that asks for no robot, a robot twice, out of order, a
  /// failed or dropped one, or holds an asking robot's cell or a cell
  /// outside `view`.
  [[nodiscard]] HorizonPlan plan_requested(const GlobalView& view,
                                           std::span<const RobotState> states,
                                           const PlanRequest& request,
                                           std::span<const int> failed = {},
                                           const HorizonLimits& limits = {});

  [[nodiscard]] const GlobalPlannerParams& params() const noexcept { return params_; }
  /// The budget each cluster solve gets: params().solve_budget, or the
  /// default_budget() of the planner it made.
  [[nodiscard]] std::uint64_t solve_budget() const;

  /// What the planner carries from one horizon to the next, as JSON text
  /// (`rhocop-planner-state/1`): the horizon index, the team's size, the
  /// dropped and failed robots, the stall counts, the random generator's
  /// state and the guidance policy's (GuidancePolicy::save_state). A
  /// planner restored from it on a new process plans what this one would
  /// have planned next, given the same inputs.
  [[nodiscard]] std::string save_state() const;
  /// Resumes from what save_state() wrote, on a planner made with the same
  /// parameters and motion models (the seed and thread count may differ:
  /// the generator's state is restored, and threads never change a plan).
  /// Throws Error, naming what does not fit, for text that is not such a
  /// state or one saved with other guidance or motion, and then leaves the
  /// planner as it was.
  void restore_state(std::string_view state);

 private:
  struct Impl;
  /// plan() and plan_requested(): a synchronous horizon without a request.
  HorizonPlan plan_horizon(const GlobalView& view, std::span<const RobotState> states,
                           std::int64_t newly_covered_last, std::span<const int> failed,
                           const HorizonLimits& limits, const PlanRequest* request);
  GlobalPlannerParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rhocop
