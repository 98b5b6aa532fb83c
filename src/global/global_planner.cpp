#include "rhocop/global/global_planner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_map>

#include "global/horizon_problems.hpp"
#include "global/livelock.hpp"
#include "global/plan_shaping.hpp"
#include "global/robot_roles.hpp"
#include "global/solve_pool.hpp"
#include "global/terminal_values.hpp"
#include "global/work_in_reach.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/logging.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/global/clustering.hpp"
#include "rhocop/global/guidance.hpp"

namespace rhocop {

void GlobalPlannerParams::check() const {
  const auto fail = [](const std::string& what) { throw Error(what); };
  if (lmin < 1 || lmin > limits::kMaxHorizon) {
    fail(fmt::format("L_min {}: must be in 1..{}", lmin, limits::kMaxHorizon));
  }
  if (rho_cluster < 1) {
    fail(fmt::format("rho {}: must be at least 1", rho_cluster));
  }
  if (lmin + rho_cluster > limits::kMaxHorizon) {
    fail(fmt::format("L_min {} and rho {}: L_min + rho must be at most {}", lmin, rho_cluster,
                     limits::kMaxHorizon));
  }
  if (!(rho_active > 0.0) || rho_active > kMaxParameter) {
    fail(fmt::format("rho_active {}: must be above 0 and at most {}", rho_active, kMaxParameter));
  }
  if (!(M >= 0.0) || M > kMaxParameter) {
    fail(fmt::format("M {}: must be a number from 0 to {}", M, kMaxParameter));
  }
  for (const auto& [w, name] :
       {std::pair{weights.unexplored, "w_U"}, std::pair{weights.visible, "w_V"},
        std::pair{weights.covered, "w_C"}}) {
    if (!(w >= 0.0) || w > kMaxParameter) {
      fail(fmt::format("weight {} {}: must be a number from 0 to {}", name, w, kMaxParameter));
    }
  }
  if (!(kappa >= 0.0) || kappa > kMaxParameter) {
    fail(fmt::format("kappa {}: must be a number from 0 to {}", kappa, kMaxParameter));
  }
  if (!(field_strength > 0.0) || field_strength > kMaxParameter) {
    fail(fmt::format(
        "field strength {}: must be above 0 and at most {} (potential_field: false turns the "
        "field off)",
        field_strength, kMaxParameter));
  }
  for (const auto& [cost, name] : {std::pair{costs.move, "move"}, std::pair{costs.rotate, "rotate"},
                                   std::pair{costs.wait, "wait"}}) {
    if (!(cost >= 0.0) || cost > kMaxParameter) {
      fail(fmt::format("{} cost {}: must be a number from 0 to {}", name, cost, kMaxParameter));
    }
  }
  if (max_cluster_robots < kMinClusterCap || max_cluster_robots > limits::kMaxClusterRobots) {
    fail(fmt::format("largest cluster {}: must be in {}..{} robots", max_cluster_robots,
                     kMinClusterCap, limits::kMaxClusterRobots));
  }
  if (fixed_horizon < 0 || fixed_horizon > limits::kMaxHorizon) {
    fail(fmt::format("horizon {}: must be in 1..{}", fixed_horizon, limits::kMaxHorizon));
  }
  if (!(solve_time_limit_s > 0.0) || !std::isfinite(solve_time_limit_s)) {
    fail(fmt::format("solve time limit {} s: must be positive", solve_time_limit_s));
  }
  const auto policies = guidance_names();
  if (std::find(policies.begin(), policies.end(), guidance) == policies.end()) {
    fail(fmt::format("guidance '{}': expected {}", guidance, fmt::join(policies, ", ")));
  }
  const auto planners = planner_names();
  if (std::find(planners.begin(), planners.end(), planner) == planners.end()) {
    fail(fmt::format("planner '{}': expected {}", planner, fmt::join(planners, ", ")));
  }
  static_cast<void>(MotionModel(MotionModelKind::grid, costs));
}

GlobalPlannerParams preset_paper() {
  GlobalPlannerParams p;
  p.lmin = 2;
  p.rho_cluster = 4;
  p.guidance = "paper";
  p.skip_idle_steps = false;
  p.grow_boxes = false;
  p.max_cluster_robots = limits::kMaxClusterRobots;
  return p;
}

namespace {

/// The dearest primitive's cost beyond waiting, of any robot: `costs`, one
/// per robot, or every robot's `team_costs` when empty.
double dearest_step(const PrimitiveCosts& team_costs, std::span<const PrimitiveCosts> costs) {
  double dearest = 0.0;
  for (const PrimitiveCosts& c : costs.empty() ? std::span(&team_costs, 1) : costs) {
    dearest = std::max({dearest, c.move - c.wait, c.rotate - c.wait});
  }
  return dearest;
}

}  // namespace

struct GlobalPlanner::Impl {
  Impl(const GlobalPlannerParams& params, MotionModelKind motion_kind,
       std::vector<MotionModelKind> robot_motions, std::vector<PrimitiveCosts> robot_costs,
       std::vector<PrimitiveDurations> robot_durations, std::uint64_t seed, int threads)
      : motion(motion_kind),
        motions(std::move(robot_motions)),
        costs(std::move(robot_costs)),
        durations(std::move(robot_durations)),
        step_cost(dearest_step(params.costs, costs)),
        rng(seed),
        planner(make_planner(params.planner)),
        guidance(make_guidance(params.guidance)),
        solves(threads) {}

  /// Every robot's motion model, unless `motions` gives one per robot.
  MotionModelKind motion;
  std::vector<MotionModelKind> motions;
  /// Per robot its cost(gamma) when some type has its own; else empty.
  std::vector<PrimitiveCosts> costs;
  /// Per robot its type's durations when some primitive takes more than a
  /// tick; else empty. Plan requests are planned with them.
  std::vector<PrimitiveDurations> durations;
  double step_cost;  ///< the guidance's GuidanceContext::step_cost
  Rng rng;
  std::unique_ptr<CoveragePlanner> planner;
  std::unique_ptr<GuidancePolicy> guidance;
  SolvePool solves;
  int horizon_index = 0;
  int operational_last = 0;
  int stalled = 0;  ///< consecutive horizons in which nothing moved or was covered
  /// Consecutive horizons that covered no new cell and left the team no
  /// nearer the work than it has been since its last gain (kLivelockAfter).
  int without_progress = 0;
  std::int64_t nearest_to_work = std::numeric_limits<std::int64_t>::max();
  bool last_moved = true;     ///< some robot changed cell in the last plan
  std::vector<bool> dropped;  ///< by robot id; sized by the first plan
  std::vector<int> failed;    ///< every robot reported broken so far, sorted
  /// Per robot, its plans in a row (plan requests) that left it in its cell.
  std::vector<int> idle_plans;

  /// Checks a horizon's inputs and takes in the robots reported broken: a
  /// robot once broken stays broken, whether or not the caller lists it
  /// again. The state changes only once the inputs have passed the checks.
  void accept_inputs(const GlobalView& view, std::span<const RobotState> states,
                     std::int64_t newly_covered_last, std::span<const int> reported,
                     const PlanRequest* request);
  /// Dropping (IV-C1, Eq. 14): when the last horizon covered fewer than
  /// kappa new cells per operational robot, one dormant robot is dropped.
  void drop_when_slow(const GlobalView& view, std::span<const Cell> positions, TeamStock& team,
                      std::int64_t newly_covered_last, const GlobalPlannerParams& params,
                      HorizonPlan& plan);
  /// How many horizons in a row nothing has moved (stalled).
  void count_stall(std::int64_t newly_covered_last, const PlanRequest* request);
  /// How many horizons in a row covered nothing and brought the team no
  /// nearer the work (without_progress); `distance` gives the team's steps
  /// from the work now, asked only after a horizon without gain.
  void count_progress(std::int64_t newly_covered_last,
                      const std::function<std::int64_t()>& distance);
  /// The last stage of a plan request: each asking robot's plan ends at its
  /// last change of state.
  void end_requested_plans(const ClusterProblems& problems, const PlanRequest& request,
                           bool skip_idle_steps, HorizonPlan& plan);
  /// The last stage of a horizon for the whole team: idle steps moved to
  /// the end and cut off.
  void end_team_plan(bool skip_idle_steps, HorizonPlan& plan);
};

namespace {

void check_planner_arguments(const GlobalPlannerParams& params, int threads) {
  params.check();
  if (threads < 0) {
    throw Error(fmt::format("threads {}: must be at least 1 (or 0 for all cores)", threads));
  }
}

}  // namespace

GlobalPlanner::GlobalPlanner(GlobalPlannerParams params, MotionModelKind motion, std::uint64_t seed,
                             int threads)
    : params_(std::move(params)) {
  check_planner_arguments(params_, threads);
  impl_ = std::make_unique<Impl>(params_, motion, std::vector<MotionModelKind>{},
                                 std::vector<PrimitiveCosts>{}, std::vector<PrimitiveDurations>{},
                                 seed, threads);
}

GlobalPlanner::GlobalPlanner(GlobalPlannerParams params, const RobotTeam& team, std::uint64_t seed,
                             int threads)
    : params_(std::move(params)) {
  check_planner_arguments(params_, threads);
  check_team(team);
  std::vector<PrimitiveCosts> costs;
  if (std::any_of(team.types.begin(), team.types.end(),
                  [](const RobotType& t) { return t.costs.has_value(); })) {
    for (std::size_t r = 0; r < team.robots.size(); ++r) {
      costs.push_back(team.type_of(r).costs.value_or(params_.costs));
    }
  }
  std::vector<PrimitiveDurations> durations;
  if (std::any_of(team.types.begin(), team.types.end(),
                  [](const RobotType& t) { return t.durations != PrimitiveDurations{}; })) {
    for (std::size_t r = 0; r < team.robots.size(); ++r) {
      durations.push_back(team.type_of(r).durations);
    }
  }
  impl_ = std::make_unique<Impl>(params_, team.type_of(0).motion, team.motions(), std::move(costs),
                                 std::move(durations), seed, threads);
}

std::vector<int> robots_off_plan(const HorizonPlan& plan, int step,
                                 std::span<const RobotState> states) {
  if (step < 0 || step > plan.length) {
    throw Error(fmt::format("step {} of a plan of {} steps: must be 0 to {}", step, plan.length,
                            plan.length));
  }
  if (states.size() != plan.trajectories.size()) {
    throw Error(fmt::format("{} robot states for a plan of {} robots", states.size(),
                            plan.trajectories.size()));
  }
  std::vector<int> off;
  for (std::size_t r = 0; r < states.size(); ++r) {
    const Trajectory& t = plan.trajectories[r];
    if (static_cast<std::size_t>(step) >= t.size() ||
        !(t[static_cast<std::size_t>(step)] == states[r])) {
      off.push_back(static_cast<int>(r));
    }
  }
  return off;
}

HorizonLimits HorizonLimits::within(double seconds) {
  HorizonLimits limits;
  limits.deadline = SolveLimits::within(seconds).deadline;
  return limits;
}

namespace {

constexpr std::string_view kStateFormat = "rhocop-planner-state/1";

/// The state's "motion": the model's name, or one name per robot for a
/// team that mixes them.
nlohmann::json motion_json(MotionModelKind motion, const std::vector<MotionModelKind>& motions) {
  if (std::ranges::count(motions, motion) == static_cast<std::ptrdiff_t>(motions.size())) {
    return motion_model_name(motion);
  }
  nlohmann::json names = nlohmann::json::array();
  for (const MotionModelKind m : motions) {
    names.push_back(motion_model_name(m));
  }
  return names;
}

[[noreturn]] void refuse_state(const std::string& why) {
  throw Error(fmt::format("cannot restore the planner's state: {}", why));
}

}  // namespace

std::uint64_t GlobalPlanner::solve_budget() const {
  if (!impl_) {
    throw Error("solve_budget() on a GlobalPlanner that was moved from");
  }
  return params_.solve_budget.value_or(impl_->planner->default_budget());
}

std::string GlobalPlanner::save_state() const {
  if (!impl_) {
    throw Error("save_state() on a GlobalPlanner that was moved from");
  }
  const Impl& s = *impl_;
  std::vector<int> dropped;
  for (std::size_t r = 0; r < s.dropped.size(); ++r) {
    if (s.dropped[r]) {
      dropped.push_back(static_cast<int>(r));
    }
  }
  nlohmann::json j;
  j["format"] = kStateFormat;
  j["guidance"] = params_.guidance;
  j["motion"] = motion_json(s.motion, s.motions);
  j["horizon_index"] = s.horizon_index;
  j["robots"] = s.dropped.size();
  j["dropped"] = dropped;
  j["failed"] = s.failed;
  j["operational_last"] = s.operational_last;
  j["stalled"] = s.stalled;
  j["without_progress"] = s.without_progress;
  j["nearest_to_work"] = s.nearest_to_work;
  j["last_moved"] = s.last_moved;
  j["idle_plans"] = s.idle_plans;
  j["rng"] = s.rng.state();
  j["guidance_state"] = s.guidance->save_state();
  return j.dump();
}

void GlobalPlanner::restore_state(std::string_view state) {
  if (!impl_) {
    throw Error("restore_state() on a GlobalPlanner that was moved from");
  }
  Impl& s = *impl_;
  const nlohmann::json j = nlohmann::json::parse(state, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    refuse_state("it is not JSON text of one");
  }
  if (!j.contains("format") || j["format"] != kStateFormat) {
    refuse_state(fmt::format("its format is not {}", kStateFormat));
  }
  if (j.value("guidance", "") != params_.guidance) {
    refuse_state(fmt::format("it was saved with guidance '{}', this planner's is '{}'",
                             j.value("guidance", ""), params_.guidance));
  }
  if (const nlohmann::json motion = motion_json(s.motion, s.motions);
      !j.contains("motion") || j["motion"] != motion) {
    const auto describe = [](const nlohmann::json& m) {
      return m.is_string() ? m.get<std::string>() : m.dump();
    };
    refuse_state(fmt::format("it was saved for {} motion, this planner plans {}",
                             j.contains("motion") ? describe(j["motion"]) : "no",
                             describe(motion)));
  }
  const auto integer = [&](const char* key, int lo, int hi) {
    if (!j.contains(key) || !j[key].is_number_integer() || j[key].get<std::int64_t>() < lo ||
        j[key].get<std::int64_t>() > hi) {
      refuse_state(fmt::format("'{}' is missing or not an integer in {}..{}", key, lo, hi));
    }
    return j[key].get<int>();
  };
  const int robots = integer("robots", 0, limits::kMaxRobots);
  const int horizon_index = integer("horizon_index", 0, std::numeric_limits<int>::max());
  if ((horizon_index == 0) != (robots == 0)) {
    refuse_state("'robots' and 'horizon_index' disagree on whether a horizon was planned");
  }
  const auto ids = [&](const char* key) {
    std::vector<int> out;
    if (!j.contains(key) || !j[key].is_array()) {
      refuse_state(fmt::format("'{}' is missing or not a list", key));
    }
    for (const nlohmann::json& v : j[key]) {
      if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() >= robots ||
          (!out.empty() && v.get<int>() <= out.back())) {
        refuse_state(
            fmt::format("'{}' must list robot ids 0..{} in increasing order", key, robots - 1));
      }
      out.push_back(v.get<int>());
    }
    return out;
  };
  const std::vector<int> dropped = ids("dropped");
  const std::vector<int> failed = ids("failed");
  const int operational_last = integer("operational_last", 0, robots);
  const int stalled = integer("stalled", 0, std::numeric_limits<int>::max());
  // States saved before the count existed have none.
  const int without_progress = j.contains("without_progress")
                                   ? integer("without_progress", 0, std::numeric_limits<int>::max())
                                   : 0;
  std::int64_t nearest_to_work = std::numeric_limits<std::int64_t>::max();
  if (j.contains("nearest_to_work")) {
    if (!j["nearest_to_work"].is_number_integer() || j["nearest_to_work"].get<std::int64_t>() < 0) {
      refuse_state("'nearest_to_work' must be an integer >= 0");
    }
    nearest_to_work = j["nearest_to_work"].get<std::int64_t>();
  }
  if (!j.contains("last_moved") || !j["last_moved"].is_boolean()) {
    refuse_state("'last_moved' is missing or not true or false");
  }
  // States saved before plan requests existed have no idle_plans.
  const nlohmann::json idle_plans = j.value("idle_plans", nlohmann::json::array());
  if (!idle_plans.is_array() ||
      (!idle_plans.empty() && idle_plans.size() != static_cast<std::size_t>(robots)) ||
      !std::all_of(idle_plans.begin(), idle_plans.end(), [](const nlohmann::json& v) {
        return v.is_number_integer() && v.get<std::int64_t>() >= 0 &&
               v.get<std::int64_t>() <= std::numeric_limits<int>::max();
      })) {
    refuse_state("'idle_plans' must be empty or one count >= 0 per robot");
  }
  if (!j.contains("rng") || !j["rng"].is_array() || j["rng"].size() != 4 ||
      !std::all_of(j["rng"].begin(), j["rng"].end(),
                   [](const nlohmann::json& w) { return w.is_number_unsigned(); })) {
    refuse_state("'rng' must be four unsigned 64-bit words");
  }
  if (!j.contains("guidance_state") || !j["guidance_state"].is_string()) {
    refuse_state("'guidance_state' is missing or not a string");
  }
  s.guidance->restore_state(j["guidance_state"].get<std::string>());  // throws before any change
  s.horizon_index = horizon_index;
  s.dropped.assign(static_cast<std::size_t>(robots), false);
  for (const int r : dropped) {
    s.dropped[static_cast<std::size_t>(r)] = true;
  }
  s.failed = failed;
  s.operational_last = operational_last;
  s.stalled = stalled;
  s.without_progress = without_progress;
  s.nearest_to_work = nearest_to_work;
  s.last_moved = j["last_moved"].get<bool>();
  s.idle_plans = idle_plans.get<std::vector<int>>();
  s.rng = Rng::from_state(j["rng"].get<std::array<std::uint64_t, 4>>());
}

std::uint64_t effective_solve_budget(const GlobalPlannerParams& params) {
  return params.solve_budget ? *params.solve_budget
                             : make_planner(params.planner)->default_budget();
}

GlobalPlanner::~GlobalPlanner() = default;
GlobalPlanner::GlobalPlanner(GlobalPlanner&&) noexcept = default;
GlobalPlanner& GlobalPlanner::operator=(GlobalPlanner&&) noexcept = default;

namespace {

/// What plan() is given, checked in the caller's terms before anything is
/// indexed by it: robots inside the view, the working ones on cells it
/// knows as free (a failed robot's last report may never have come), valid
/// headings, two never on one cell.
void check_team(const GlobalView& view, std::span<const RobotState> states,
                std::span<const int> failed) {
  if (states.empty()) {
    throw Error("no robots to plan for");
  }
  if (std::ssize(states) > limits::kMaxRobots) {
    throw LimitError(
        fmt::format("{} robots: more than the limit of {}", states.size(), limits::kMaxRobots));
  }
  std::unordered_map<Cell, std::size_t> on;
  for (std::size_t r = 0; r < states.size(); ++r) {
    const Cell c = states[r].cell;
    if (!view.contains(c)) {
      throw Error(fmt::format("robot {} at ({}, {}) is outside the {} x {} view", r, c.x, c.y,
                              view.width(), view.height()));
    }
    const bool broken =
        std::find(failed.begin(), failed.end(), static_cast<int>(r)) != failed.end();
    if (!broken && !view.known_free(c)) {
      throw Error(fmt::format(
          "robot {} at ({}, {}) stands on a cell the view does not know as free: merge the "
          "robot's local view (which records its own cell) before planning",
          r, c.x, c.y));
    }
    const auto h = static_cast<int>(states[r].heading);
    if (h < 0 || h > 3) {
      throw Error(fmt::format("robot {} has no valid heading ({})", r, h));
    }
    if (const auto [it, fresh] = on.emplace(c, r); !fresh) {
      throw Error(fmt::format("robots {} and {} both stand at ({}, {})", it->second, r, c.x, c.y));
    }
  }
}

/// IV-A1 and IV-A3: clusters and their disjoint boxes, split above the
/// largest cluster (split_clusters: in a stall of `stalled` horizons, every
/// other one across the boxes' shorter sides, and the cuts moved on every
/// second); or one cluster over the whole map (TOTAL).
std::vector<BoxedCluster> form_clusters(const GlobalView& view, std::span<const Cell> positions,
                                        const std::vector<std::uint8_t>& planned,
                                        const GlobalPlannerParams& params, int stalled) {
  const GridRect map{0, 0, view.width() - 1, view.height() - 1};
  if (params.single_cluster) {
    BoxedCluster all{{}, map};
    for (std::size_t r = 0; r < positions.size(); ++r) {
      if (planned[r] != 0) {
        all.robots.push_back(static_cast<int>(r));
      }
    }
    if (all.robots.empty()) {
      return {};  // the whole team broken down: no cluster, as for the others
    }
    return {std::move(all)};
  }
  return split_clusters(bound_clusters(Clusterer(params.lmin).cluster(positions, planned),
                                       positions, params.lmin, map),
                        positions, params.max_cluster_robots, stalled % 2 == 1, stalled / 2);
}

/// IV-A2: the horizon length from the largest cluster, `stretch` steps
/// longer (the horizons in a row in which nothing moved or was covered,
/// or in a livelock those without progress), up to L_min + rho.
int horizon_length(const std::vector<BoxedCluster>& clusters, int horizon_index, int stretch,
                   const GlobalPlannerParams& params) {
  if (params.fixed_horizon > 0) {
    return params.fixed_horizon;
  }
  std::size_t largest = 0;
  for (const BoxedCluster& c : clusters) {
    largest = std::max(largest, c.robots.size());
  }
  int length = HorizonEstimator(params.lmin, params.rho_cluster)
                   .horizon(horizon_index, static_cast<int>(largest));
  if (params.stretch_when_stalled) {
    length =
        std::min(length + std::min(stretch, params.lmin + params.rho_cluster), limits::kMaxHorizon);
  }
  return length;
}

/// A plan request in the caller's terms: robots that exist, once each, in
/// order, none failed or dropped; held cells inside the view, none of them
/// an asking robot's; min_steps within the longest horizon.
void check_request(const PlanRequest& request, const GlobalView& view,
                   std::span<const RobotState> states, const std::vector<int>& failed,
                   const std::vector<bool>& dropped) {
  if (request.asking.empty()) {
    throw Error("a plan request asks for no robot");
  }
  if (request.min_steps < 0 || request.min_steps > limits::kMaxHorizon) {
    throw Error(fmt::format("a plan request's min_steps is {}, not 0 to {}", request.min_steps,
                            limits::kMaxHorizon));
  }
  std::unordered_map<Cell, int> asking;
  for (std::size_t i = 0; i < request.asking.size(); ++i) {
    const int r = request.asking[i];
    if (r < 0 || static_cast<std::size_t>(r) >= states.size()) {
      throw Error(fmt::format("plan request for robot {}: there are {} robots", r, states.size()));
    }
    if (i > 0 && r <= request.asking[i - 1]) {
      throw Error("a plan request lists its robots in increasing order, each once");
    }
    if (std::binary_search(failed.begin(), failed.end(), r) ||
        (!dropped.empty() && dropped[static_cast<std::size_t>(r)])) {
      throw Error(fmt::format("plan request for robot {}, which has failed or been dropped", r));
    }
    asking.emplace(states[static_cast<std::size_t>(r)].cell, r);
  }
  for (std::size_t t = 0; t < request.held.size(); ++t) {
    for (const Cell& c : request.held[t]) {
      if (!view.contains(c)) {
        throw Error(fmt::format("tick {}: held cell ({}, {}) is outside the {} x {} view", t + 1,
                                c.x, c.y, view.width(), view.height()));
      }
      if (const auto it = asking.find(c); it != asking.end()) {
        throw Error(
            fmt::format("tick {}: another robot holds ({}, {}), where robot {} starts its new plan",
                        t + 1, c.x, c.y, it->second));
      }
    }
  }
}

}  // namespace

HorizonPlan GlobalPlanner::plan(const GlobalView& view, std::span<const RobotState> states,
                                std::int64_t newly_covered_last, std::span<const int> failed,
                                const HorizonLimits& limits) {
  return plan_horizon(view, states, newly_covered_last, failed, limits, nullptr);
}

HorizonPlan GlobalPlanner::plan_requested(const GlobalView& view,
                                          std::span<const RobotState> states,
                                          const PlanRequest& request, std::span<const int> failed,
                                          const HorizonLimits& limits) {
  return plan_horizon(view, states, 0, failed, limits, &request);
}

namespace {

/// The cells of the operational robots.
std::vector<Cell> working_cells(std::span<const Cell> positions,
                                std::span<const std::uint8_t> operational) {
  std::vector<Cell> working;
  for (std::size_t r = 0; r < positions.size(); ++r) {
    if (operational[r] != 0) {
      working.push_back(positions[r]);
    }
  }
  return working;
}

/// The robots planned now: every operational robot, or those that asked.
std::vector<std::uint8_t> robots_planned(std::span<const std::uint8_t> operational,
                                         const PlanRequest* request) {
  if (request == nullptr) {
    return {operational.begin(), operational.end()};
  }
  std::vector<std::uint8_t> planned(operational.size(), 0);
  for (const int r : request->asking) {
    planned[static_cast<std::size_t>(r)] = 1;
  }
  return planned;
}

/// The plan's lists of the robots set aside: dropped (Eq. 14) and failed.
void list_set_aside(const std::vector<bool>& dropped, const std::vector<bool>& broken,
                    HorizonPlan& plan) {
  for (std::size_t r = 0; r < dropped.size(); ++r) {
    if (dropped[r]) {
      plan.dropped.push_back(static_cast<int>(r));
    } else if (broken[r]) {
      plan.failed.push_back(static_cast<int>(r));
    }
  }
}

}  // namespace

void GlobalPlanner::Impl::drop_when_slow(const GlobalView& view, std::span<const Cell> positions,
                                         TeamStock& team, std::int64_t newly_covered_last,
                                         const GlobalPlannerParams& params, HorizonPlan& plan) {
  const double kappa_last =
      operational_last > 0 ? static_cast<double>(newly_covered_last) / operational_last : 0.0;
  if (!params.drop_robots || params.single_cluster || horizon_index == 0 ||
      kappa_last >= params.kappa) {
    return;
  }
  const auto before = std::count(dropped.begin(), dropped.end(), true);
  drop_one_dormant(view, positions, plan, team, rng, dropped);
  if (std::count(dropped.begin(), dropped.end(), true) != before) {
    logger()->debug("horizon {}: kappa {:.3f} below {}: a dormant robot dropped (IV-C1)",
                    horizon_index, kappa_last, params.kappa);
  }
}

void GlobalPlanner::Impl::accept_inputs(const GlobalView& view, std::span<const RobotState> states,
                                        std::int64_t newly_covered_last,
                                        std::span<const int> reported, const PlanRequest* request) {
  const std::size_t n = states.size();
  if (newly_covered_last < 0) {
    throw Error(fmt::format(
        "newly covered cells {}: the cells the last horizon covered first cannot be negative",
        newly_covered_last));
  }
  if (horizon_index > 0 && dropped.size() != n) {
    throw Error(fmt::format(
        "a GlobalPlanner plans for one team: robot ids are positions in `states`, and it has "
        "planned for {} robots, not {} (make a new planner for another team)",
        dropped.size(), n));
  }
  std::vector<int> all_failed = failed;
  for (const int r : reported) {
    if (r < 0 || static_cast<std::size_t>(r) >= n) {
      throw Error(fmt::format("failed robot {}: there are {} robots", r, n));
    }
    if (!std::binary_search(all_failed.begin(), all_failed.end(), r)) {
      all_failed.insert(std::upper_bound(all_failed.begin(), all_failed.end(), r), r);
    }
  }
  if (!motions.empty() && motions.size() != n) {
    throw Error(fmt::format("{} robot states for a team of {} robots", n, motions.size()));
  }
  check_team(view, states, all_failed);
  if (request != nullptr) {
    check_request(*request, view, states, all_failed, dropped);
  }
  failed = std::move(all_failed);
  if (horizon_index == 0) {
    dropped.assign(n, false);
    operational_last = static_cast<int>(n);
  }
  if (request != nullptr && idle_plans.size() != n) {
    idle_plans.assign(n, 0);
  }
}

void GlobalPlanner::Impl::count_progress(std::int64_t newly_covered_last,
                                         const std::function<std::int64_t()>& distance) {
  if (horizon_index == 0 || newly_covered_last > 0) {
    without_progress = 0;
    nearest_to_work = std::numeric_limits<std::int64_t>::max();
    return;
  }
  if (const std::int64_t d = distance(); d < nearest_to_work) {
    without_progress = 0;
    nearest_to_work = d;
  } else {
    ++without_progress;
  }
}

void GlobalPlanner::Impl::count_stall(std::int64_t newly_covered_last, const PlanRequest* request) {
  if (request == nullptr) {
    stalled = horizon_index > 0 && newly_covered_last == 0 && !last_moved ? stalled + 1 : 0;
    return;
  }
  // As a horizon stalls only while no robot moves, a request stalls only
  // while none of the robots asking moves.
  stalled = std::numeric_limits<int>::max();
  for (const int r : request->asking) {
    stalled = std::min(stalled, idle_plans[static_cast<std::size_t>(r)]);
  }
}

void GlobalPlanner::Impl::end_requested_plans(const ClusterProblems& problems,
                                              const PlanRequest& request, bool skip_idle_steps,
                                              HorizonPlan& plan) {
  for (const int r : request.asking) {
    const Trajectory& tr = plan.trajectories[static_cast<std::size_t>(r)];
    int& idle = idle_plans[static_cast<std::size_t>(r)];
    const bool moved = std::any_of(tr.begin(), tr.end(),
                                   [&](const RobotState& x) { return x.cell != tr[0].cell; });
    idle = moved ? 0 : idle + 1;
  }
  if (skip_idle_steps) {
    move_idle_ticks_to_end_where_safe(problems, plan);
  }
  end_plans_robot_by_robot(plan, request, skip_idle_steps);
}

void GlobalPlanner::Impl::end_team_plan(bool skip_idle_steps, HorizonPlan& plan) {
  if (skip_idle_steps) {
    move_idle_steps_to_end(plan);
    trim_idle_tail(plan);
  }
  last_moved = std::any_of(plan.trajectories.begin(), plan.trajectories.end(),
                           [](const Trajectory& tr) { return tr.back().cell != tr.front().cell; });
  operational_last =
      static_cast<int>(plan.trajectories.size() - plan.dropped.size() - plan.failed.size());
}

HorizonPlan GlobalPlanner::plan_horizon(const GlobalView& view, std::span<const RobotState> states,
                                        std::int64_t newly_covered_last,
                                        std::span<const int> failed, const HorizonLimits& limits,
                                        const PlanRequest* request) {
  if (!impl_) {
    throw Error("plan() on a GlobalPlanner that was moved from");
  }
  Impl& s = *impl_;
  const std::size_t n = states.size();
  s.accept_inputs(view, states, newly_covered_last, failed, request);
  failed = s.failed;
  std::vector<Cell> positions;
  positions.reserve(n);
  for (const RobotState& st : states) {
    positions.push_back(st.cell);
  }
  TeamStock team = take_stock(view, positions, s.dropped, failed);
  const std::vector<std::uint8_t> planned = robots_planned(team.operational, request);
  s.count_stall(newly_covered_last, request);
  const std::vector<Cell> working = working_cells(positions, team.operational);
  s.count_progress(newly_covered_last,
                   [&] { return distance_to_work(view, working, team.blocked); });
  // While nothing moves, the boxes are cut the other way every other
  // horizon, and the cuts move on: a cut may be what holds the team still.
  std::vector<BoxedCluster> clusters = form_clusters(view, positions, planned, params_, s.stalled);
  const LivelockRepair repair =
      livelock_repair(s.without_progress, s.stalled, params_, s.guidance->sets_terminal_values());
  const int length = std::max(horizon_length(clusters, s.horizon_index, repair.stretch, params_),
                              request != nullptr ? request->min_steps : 0);
  if (!params_.single_cluster && (params_.grow_boxes || repair.grow_lone_box)) {
    // Where boxes are not grown by default, only a lone robot's is, in a
    // livelock: a crowd's larger box may take its solve past the budget.
    grow_boxes(clusters, positions, length, {0, 0, view.width() - 1, view.height() - 1},
               params_.grow_boxes ? std::numeric_limits<std::size_t>::max() : 1);
  }

  // Eq. 9-10, then the guidance of IV-C2 or rhocop's far-sighted policy.
  GridArray<double> utility = cell_utilities(view, params_.weights);
  const std::vector<MotionModelKind> motions =
      s.motions.empty() ? std::vector<MotionModelKind>(n, s.motion) : s.motions;
  // A plan request is planned in ticks: L steps of its slowest robot.
  const std::span<const PrimitiveDurations> durations =
      request != nullptr ? std::span<const PrimitiveDurations>(s.durations)
                         : std::span<const PrimitiveDurations>();
  const GuidanceContext context{view,
                                states,
                                team.operational,
                                team.blocked,
                                length,
                                motions,
                                params_.field_strength,
                                s.step_cost,
                                params_.weights,
                                durations};
  GuidanceDecision guidance;
  // Fields that have held the team in a livelock (the preset's through its
  // whole repair) plan none of it: the last states' steps to the work plan
  // the horizon alone. A path field outweighs the terminal values' half a
  // step a step, and the two may lead opposite ways.
  const bool fields = params_.potential_field && !repair.value_ends;
  if (fields) {
    guidance = s.guidance->guide(context, utility);
  }
  guidance.first_step.resize(n);

  HorizonPlan plan;
  plan.length =
      request != nullptr
          ? std::min(length * slowest_primitive(durations, request->asking), limits::kMaxHorizon)
          : length;
  plan.reachable_work = reachable_worth(view, working, team.blocked);
  // In a livelock every robot is planned: a dormant robot is a static
  // obstacle, and one in an aisle holds the active robots behind it.
  const bool all_active = params_.single_cluster || guidance.all_active || repair.livelocked;
  for (const BoxedCluster& c : clusters) {
    plan.clusters.push_back(assign_roles(c, view, utility, positions, guidance.first_step,
                                         params_.lmin, params_.rho_active, length, all_active));
  }
  if (request == nullptr) {  // a request never drops a robot
    s.drop_when_slow(view, positions, team, newly_covered_last, params_, plan);
  }
  list_set_aside(s.dropped, team.broken, plan);

  ClusterProblems problems = build_problems(view, states, plan, team.blocked, utility, motions,
                                            s.costs, durations, request, length, params_);
  // Without the field no policy has decided this horizon (guide() was not
  // called), so none values the problems' last states either.
  if (fields) {
    s.solves.run(problems.problems.size(), [&](std::size_t i) {
      s.guidance->value_last_states(context, plan.clusters[problems.cluster[i]].active,
                                    problems.problems[i]);
    });
  }
  if (repair.value_ends) {
    const LivelockTargets work = livelock_targets(view);
    s.solves.run(problems.problems.size(), [&](std::size_t i) {
      value_last_states_toward(context, work.first, work.otherwise,
                               plan.clusters[problems.cluster[i]].active, problems.problems[i]);
    });
  }
  solve_problems(problems, plan, states, *s.planner, s.solves, params_, limits);
  turn_idle_toward_paths(plan, guidance.first_step, motions, durations);
  if (request != nullptr) {
    s.end_requested_plans(problems, *request, params_.skip_idle_steps, plan);
  } else {
    s.end_team_plan(params_.skip_idle_steps, plan);
  }
  ++s.horizon_index;
  return plan;
}

}  // namespace rhocop
