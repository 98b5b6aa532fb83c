#include "rhocop/global/global_planner.hpp"

#include <fmt/format.h>
#if RHOCOP_STD_THREADS
#include <atomic>
#include <thread>
#else
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#endif

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/global/clustering.hpp"

namespace rhocop {

void GlobalPlannerParams::check() const {
  const auto fail = [](const std::string& what) { throw Error(what); };
  if (lmin < 1 || lmin > limits::kMaxHorizon) {
    fail(fmt::format("L_min {}: must be in 1..{}", lmin, limits::kMaxHorizon));
  }
  if (rho_cluster < 1 || lmin + rho_cluster > limits::kMaxHorizon) {
    fail(fmt::format("rho {}: must be at least 1, with L_min + rho at most {}", rho_cluster,
                     limits::kMaxHorizon));
  }
  if (!(rho_active > 0.0) || !std::isfinite(rho_active)) {
    fail(fmt::format("rho_active {}: must be a positive number", rho_active));
  }
  if (!(M >= 0.0) || !std::isfinite(M)) {
    fail(fmt::format("M {}: must be a number >= 0", M));
  }
  for (const auto& [w, name] :
       {std::pair{weights.unexplored, "w_U"}, std::pair{weights.visible, "w_V"},
        std::pair{weights.covered, "w_C"}}) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      fail(fmt::format("weight {} {}: must be a number >= 0", name, w));
    }
  }
  if (!(kappa >= 0.0) || !std::isfinite(kappa)) {
    fail(fmt::format("kappa {}: must be a number >= 0", kappa));
  }
  if (!(field_strength >= 0.0) || !std::isfinite(field_strength)) {
    fail(fmt::format("field strength {}: must be a number >= 0", field_strength));
  }
  if (max_cluster_robots < 1 || max_cluster_robots > limits::kMaxClusterRobots) {
    fail(fmt::format("largest cluster {}: must be in 1..{} robots", max_cluster_robots,
                     limits::kMaxClusterRobots));
  }
  if (fixed_horizon < 0 || fixed_horizon > limits::kMaxHorizon) {
    fail(fmt::format("horizon {}: must be in 1..{}", fixed_horizon, limits::kMaxHorizon));
  }
  if (!(solve_time_limit_s > 0.0) || !std::isfinite(solve_time_limit_s)) {
    fail(fmt::format("solve time limit {} s: must be positive", solve_time_limit_s));
  }
  static_cast<void>(MotionModel(MotionModelKind::grid, costs));
}

GlobalPlannerParams preset_paper() {
  GlobalPlannerParams p;
  p.lmin = 2;
  p.guidance = Guidance::paper;
  p.skip_idle_steps = false;
  p.max_cluster_robots = limits::kMaxClusterRobots;
  return p;
}

namespace {

/// Runs `task(0) .. task(count - 1)` on `threads` threads (0: every core):
/// a TBB arena. The ThreadSanitizer build (RHOCOP_STD_THREADS) uses plain
/// std::threads instead, since Debian's TBB is not instrumented and TSan
/// cannot see its synchronisation; what the solves share is the same.
class SolvePool {
 public:
  explicit SolvePool(int threads)
#if RHOCOP_STD_THREADS
      : threads_(threads > 0 ? static_cast<unsigned>(threads)
                             : std::max(1U, std::thread::hardware_concurrency())){}
#else
      : arena_(threads > 0 ? threads : tbb::task_arena::automatic) {
  }
#endif

        template <typename Task>
        void run(std::size_t count, const Task& task) {
#if RHOCOP_STD_THREADS
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i = next++; i < count; i = next++) {
        task(i);
      }
    };
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::min<std::size_t>(threads_, count); ++t) {
      pool.emplace_back(work);
    }
    work();
#else
    arena_.execute([&] { tbb::parallel_for(std::size_t{0}, count, task); });
#endif
  }

 private:
#if RHOCOP_STD_THREADS
  unsigned threads_;
#else
  tbb::task_arena arena_;
#endif
};

}  // namespace

struct GlobalPlanner::Impl {
  Impl(const GlobalPlannerParams& params, MotionModelKind motion_kind, std::uint64_t seed,
       int threads)
      : motion(motion_kind), rng(seed), planner(make_planner(params.planner)), solves(threads) {}

  MotionModelKind motion;
  Rng rng;
  std::unique_ptr<CoveragePlanner> planner;
  SolvePool solves;
  int horizon_index = 0;
  int operational_last = 0;
  int stalled = 0;         ///< consecutive horizons in which nothing moved or was covered
  bool last_moved = true;  ///< some robot changed cell in the last plan
  std::vector<std::optional<Cell>> targets;  ///< each robot's guidance target last horizon
  std::vector<bool> dropped;
};

GlobalPlanner::GlobalPlanner(GlobalPlannerParams params, MotionModelKind motion, std::uint64_t seed,
                             int threads)
    : params_(std::move(params)) {
  params_.check();
  if (threads < 0) {
    throw Error(fmt::format("threads {}: must be at least 1 (or 0 for all cores)", threads));
  }
  impl_ = std::make_unique<Impl>(params_, motion, seed, threads);
}

GlobalPlanner::~GlobalPlanner() = default;

namespace {

/// Cells worth reaching: visible free cells and known-free cells next to
/// unexplored ones, the frontier of the exploration.
bool worth_reaching(const GlobalView& view, Cell c) {
  if (!view.known_free(c)) {
    return false;
  }
  if (view.status(c) == CoverageStatus::visible) {
    return true;
  }
  for (Heading h : kHeadings) {
    const Cell n = step(c, h);
    if (view.contains(n) && view.status(n) == CoverageStatus::unexplored) {
      return true;
    }
  }
  return false;
}

/// How many cells worth reaching the robots at `sources` can reach through
/// known-free cells that `blocked` does not mark.
std::int64_t reachable_worth(const GlobalView& view, std::span<const Cell> sources,
                             const GridArray<std::uint8_t>& blocked) {
  GridArray<std::uint8_t> seen = blocked;
  std::deque<Cell> todo;
  for (const Cell& s : sources) {
    if (seen(s.y, s.x) == 0) {
      seen(s.y, s.x) = 1;
      todo.push_back(s);
    }
  }
  std::int64_t count = 0;
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    count += worth_reaching(view, c) ? 1 : 0;
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      if (view.known_free(n) && seen(n.y, n.x) == 0) {
        seen(n.y, n.x) = 1;
        todo.push_back(n);
      }
    }
  }
  return count;
}

/// IV-A4: of a cluster's robots, N = ceil(rho_active nu / L) are active,
/// nu being the cells of the box worth something; those with most such
/// cells in their (2 L_min + 1)-square first, ties to the lower id.
ClusterAssignment assign_roles(const BoxedCluster& c, const GlobalView& view,
                               const GridArray<double>& utility, std::span<const Cell> positions,
                               const std::vector<std::optional<Cell>>& first_step, int lmin,
                               double rho_active, int length, bool all_active) {
  const auto worth_in = [&](const GridRect& area) {
    std::int64_t count = 0;
    for (int y = area.y0; y <= area.y1; ++y) {
      for (int x = area.x0; x <= area.x1; ++x) {
        count += view.known_free({x, y}) && utility(y, x) > 0.0 ? 1 : 0;
      }
    }
    return count;
  };
  const auto nu = static_cast<double>(worth_in(c.box));
  auto wanted = static_cast<std::size_t>(
      std::min<double>(static_cast<double>(c.robots.size()), std::ceil(rho_active * nu / length)));
  // With nothing worth covering in the box (robots that see only walls and
  // unexplored cells), the paper's count is zero and nobody would ever move
  // to look around; a guided robot stays active to turn toward its path.
  const bool any_guided = std::any_of(c.robots.begin(), c.robots.end(), [&](int r) {
    return first_step[static_cast<std::size_t>(r)].has_value();
  });
  wanted = std::max<std::size_t>(wanted, any_guided ? 1 : 0);
  std::vector<std::tuple<std::int64_t, bool, int>> ranked;
  for (int r : c.robots) {
    ranked.emplace_back(
        -worth_in(square_around(positions[static_cast<std::size_t>(r)], lmin).intersected(c.box)),
        !first_step[static_cast<std::size_t>(r)].has_value(), r);
  }
  std::sort(ranked.begin(), ranked.end());
  ClusterAssignment a;
  a.robots = c.robots;
  a.box = c.box;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    (i < wanted || all_active ? a.active : a.dormant).push_back(std::get<2>(ranked[i]));
  }
  std::sort(a.active.begin(), a.active.end());
  std::sort(a.dormant.begin(), a.dormant.end());
  return a;
}

/// IV-C1: the first of `candidates` whose cell, held still for good, cuts
/// no other operational robot off from a cell still worth reaching; none
/// when every candidate would, or when only one robot is left (`gone`:
/// robots already dropped or failed).
std::optional<int> safe_to_drop(const GlobalView& view, std::span<const Cell> positions,
                                const std::vector<bool>& gone,
                                const GridArray<std::uint8_t>& dropped_cells,
                                std::span<const int> candidates) {
  const std::size_t n = positions.size();
  if (std::count(gone.begin(), gone.end(), false) <= 1) {
    return std::nullopt;
  }
  GridArray<std::uint8_t> blocked = dropped_cells;
  const auto sources_without = [&](int skip) {
    std::vector<Cell> out;
    for (std::size_t r = 0; r < n; ++r) {
      if (!gone[r] && static_cast<int>(r) != skip) {
        out.push_back(positions[r]);
      }
    }
    return out;
  };
  const std::int64_t before = reachable_worth(view, sources_without(-1), blocked);
  for (int candidate : candidates) {
    const Cell at = positions[static_cast<std::size_t>(candidate)];
    blocked(at.y, at.x) = 1;
    if (reachable_worth(view, sources_without(candidate), blocked) == before) {
      return candidate;
    }
    blocked(at.y, at.x) = 0;
  }
  return std::nullopt;
}

/// A turtlebot whose guidance path starts behind or beside it can find no
/// plan that pays within a short horizon, since turning earns nothing: an
/// active robot the plan leaves in its cell turns toward its path instead.
/// Turning in place holds only its own cell, so the plan stays safe.
void turn_idle_toward_paths(HorizonPlan& plan, const std::vector<std::optional<Cell>>& first_step) {
  for (const ClusterAssignment& a : plan.clusters) {
    for (int r : a.active) {
      Trajectory& tr = plan.trajectories[static_cast<std::size_t>(r)];
      const bool idle = std::all_of(tr.begin(), tr.end(),
                                    [&](const RobotState& x) { return x.cell == tr[0].cell; });
      if (!idle || !first_step[static_cast<std::size_t>(r)]) {
        continue;
      }
      const Cell next = *first_step[static_cast<std::size_t>(r)];
      Heading want = tr[0].heading;
      for (Heading h : kHeadings) {
        want = step(tr[0].cell, h) == next ? h : want;
      }
      RobotState at = tr[0];
      for (std::size_t t = 1; t < tr.size(); ++t) {
        if (at.heading != want) {
          at.heading = turn_left(at.heading) == want ? want : turn_right(at.heading);
        }
        tr[t] = at;
      }
    }
  }
}

/// A step in which every active robot of a cluster keeps its state can be
/// dropped from the cluster's plan, the last state held one step longer:
/// the robots pass through the same states in the same order, so no two
/// share or swap cells that did not before, and dormant robots stand
/// still anyway.
void move_idle_steps_to_end(HorizonPlan& plan) {
  for (const ClusterAssignment& a : plan.clusters) {
    if (a.active.empty()) {
      continue;
    }
    auto idle_at = [&](std::size_t t) {
      return std::all_of(a.active.begin(), a.active.end(), [&](int r) {
        const Trajectory& tr = plan.trajectories[static_cast<std::size_t>(r)];
        return tr[t] == tr[t - 1];
      });
    };
    const std::size_t states = plan.trajectories[static_cast<std::size_t>(a.active[0])].size();
    std::size_t kept = 1;  // slices [0, kept) are the compacted plan
    for (std::size_t t = 1; t < states; ++t) {
      if (idle_at(t)) {
        continue;
      }
      for (int r : a.active) {
        Trajectory& tr = plan.trajectories[static_cast<std::size_t>(r)];
        tr[kept] = tr[t];
      }
      ++kept;
    }
    for (int r : a.active) {
      Trajectory& tr = plan.trajectories[static_cast<std::size_t>(r)];
      std::fill(tr.begin() + static_cast<std::ptrdiff_t>(kept), tr.end(), tr[kept - 1]);
    }
  }
}

/// Steps at the end of a horizon in which no robot does anything only delay
/// the next plan: the horizon ends after the last step that changes some
/// robot's state (a plan with no such step keeps its length, so that the
/// stall rule can see it).
void trim_idle_tail(HorizonPlan& plan) {
  int last = 0;
  for (const Trajectory& tr : plan.trajectories) {
    for (int t = plan.length; t > last; --t) {
      if (tr[static_cast<std::size_t>(t)] != tr[static_cast<std::size_t>(t) - 1]) {
        last = t;
        break;
      }
    }
  }
  if (last == 0 || last == plan.length) {
    return;
  }
  plan.length = last;
  for (Trajectory& tr : plan.trajectories) {
    tr.resize(static_cast<std::size_t>(last) + 1);
  }
}

}  // namespace

HorizonPlan GlobalPlanner::plan(const GlobalView& view, std::span<const RobotState> states,
                                std::int64_t newly_covered_last, std::span<const int> failed,
                                const std::stop_token& stop) {
  Impl& s = *impl_;
  const GridRect map{0, 0, view.width() - 1, view.height() - 1};
  const std::size_t n = states.size();
  if (s.dropped.size() != n) {
    s.dropped.assign(n, false);
    s.operational_last = static_cast<int>(n);
  }
  std::vector<Cell> positions;
  positions.reserve(n);
  for (const RobotState& st : states) {
    positions.push_back(st.cell);
  }
  // A failed robot that was dropped before stays dropped: it was still anyway.
  std::vector<bool> broken(n, false);
  for (const int r : failed) {
    if (r < 0 || static_cast<std::size_t>(r) >= n) {
      throw Error(fmt::format("failed robot {}: there are {} robots", r, n));
    }
    broken[static_cast<std::size_t>(r)] = !s.dropped[static_cast<std::size_t>(r)];
  }
  std::vector<std::uint8_t> operational(n);
  std::vector<bool> gone(n, false);  // dropped or failed
  // Dropped and failed robots are obstacles for good: no path leads through
  // them and no cluster may use their cells.
  GridArray<std::uint8_t> dropped_cells =
      GridArray<std::uint8_t>::Zero(view.height(), view.width());
  for (std::size_t r = 0; r < n; ++r) {
    gone[r] = s.dropped[r] || broken[r];
    operational[r] = gone[r] ? 0 : 1;
    if (gone[r]) {
      dropped_cells(positions[r].y, positions[r].x) = 1;
    }
  }

  // IV-A1 and IV-A3: clusters and their disjoint boxes.
  std::vector<BoxedCluster> clusters;
  if (params_.single_cluster) {
    BoxedCluster all{{}, map};
    for (std::size_t r = 0; r < n; ++r) {
      if (operational[r] != 0) {
        all.robots.push_back(static_cast<int>(r));
      }
    }
    clusters.push_back(std::move(all));
  } else {
    clusters =
        split_clusters(bound_clusters(Clusterer(params_.lmin).cluster(positions, operational),
                                      positions, params_.lmin, map),
                       positions, params_.max_cluster_robots);
  }

  // IV-A2: the horizon length from the largest cluster.
  std::size_t largest = 0;
  for (const BoxedCluster& c : clusters) {
    largest = std::max(largest, c.robots.size());
  }
  s.stalled = s.horizon_index > 0 && newly_covered_last == 0 && !s.last_moved ? s.stalled + 1 : 0;
  int length = params_.fixed_horizon;
  if (length == 0) {
    length = HorizonEstimator(params_.lmin, params_.rho_cluster)
                 .horizon(s.horizon_index, static_cast<int>(largest));
    if (params_.stretch_when_stalled) {
      length = std::min(length + std::min(s.stalled, params_.lmin + params_.rho_cluster),
                        limits::kMaxHorizon);
    }
  }

  // Eq. 9-10, then the potential field of IV-C2.
  GridArray<double> utility = cell_utilities(view, params_.weights);
  std::vector<std::optional<Cell>> first_step(n);  // where a guided robot heads next
  if (params_.potential_field) {
    // Frontier guidance leads every robot along a path whose values rise
    // toward its target; the paper's circular fields around isolated cells
    // would pay for wandering within them, so only the paper uses them.
    if (params_.guidance == Guidance::paper) {
      add_isolated_cell_fields(view, utility, length, params_.field_strength);
    }
    const GuidanceTarget target =
        params_.guidance == Guidance::paper ? GuidanceTarget::visible : GuidanceTarget::frontier;
    std::vector<std::uint8_t> guided(n, 0);
    for (std::size_t r = 0; r < n; ++r) {
      guided[r] = operational[r] != 0 &&
                  (params_.guidance == Guidance::frontier || is_surrounded(view, positions[r]));
    }
    auto paths = assign_guidance(view, positions, guided, target, dropped_cells, s.targets,
                                 params_.guidance == Guidance::frontier);
    if (target == GuidanceTarget::visible) {
      // A robot that sees only walls has no visible cell to head for; the
      // paper's planner would leave it there for good. It looks for the
      // nearest unexplored cell instead.
      std::vector<std::uint8_t> lost(n, 0);
      for (std::size_t r = 0; r < n; ++r) {
        lost[r] = guided[r] != 0 && !paths[r];
      }
      if (std::find(lost.begin(), lost.end(), 1) != lost.end()) {
        auto found = assign_guidance(view, positions, lost, GuidanceTarget::frontier, dropped_cells,
                                     s.targets, false);
        for (std::size_t r = 0; r < n; ++r) {
          if (lost[r] != 0) {
            paths[r] = std::move(found[r]);
          }
        }
      }
    }
    s.targets.assign(n, std::nullopt);
    for (std::size_t r = 0; r < n; ++r) {
      if (paths[r]) {
        add_path_field(view, utility, *paths[r], length, params_.field_strength);
        const Cell goal = paths[r]->back();
        if (params_.guidance == Guidance::frontier && view.known_free(goal)) {
          // The target itself pays at least as well as the way there, so a
          // cell of low utility (a dead end, say) is still worth the move.
          utility(goal.y, goal.x) = std::max(utility(goal.y, goal.x), 2.0 * params_.field_strength);
        }
        first_step[r] = paths[r]->front();
        s.targets[r] = paths[r]->back();
      }
    }
  }

  // IV-A4: active and dormant robots; IV-C1: dropping.
  HorizonPlan plan;
  plan.length = length;
  const double kappa_last =
      s.operational_last > 0 ? static_cast<double>(newly_covered_last) / s.operational_last : 0.0;
  const bool drop = params_.drop_robots && !params_.single_cluster && s.horizon_index > 0 &&
                    kappa_last < params_.kappa;
  for (const BoxedCluster& c : clusters) {
    plan.clusters.push_back(assign_roles(c, view, utility, positions, first_step, params_.lmin,
                                         params_.rho_active, length, params_.single_cluster));
  }
  if (drop) {
    std::vector<int> candidates;
    for (const ClusterAssignment& a : plan.clusters) {
      candidates.insert(candidates.end(), a.dormant.begin(), a.dormant.end());
    }
    std::sort(candidates.begin(), candidates.end());
    s.rng.shuffle(std::span<int>(candidates));
    if (const auto drop_now = safe_to_drop(view, positions, gone, dropped_cells, candidates)) {
      s.dropped[static_cast<std::size_t>(*drop_now)] = true;
      dropped_cells(positions[static_cast<std::size_t>(*drop_now)].y,
                    positions[static_cast<std::size_t>(*drop_now)].x) = 1;
      for (ClusterAssignment& a : plan.clusters) {
        std::erase(a.robots, *drop_now);
        std::erase(a.dormant, *drop_now);
      }
      std::erase_if(plan.clusters, [](const ClusterAssignment& a) { return a.robots.empty(); });
    }
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (s.dropped[r]) {
      plan.dropped.push_back(static_cast<int>(r));
    } else if (broken[r]) {
      plan.failed.push_back(static_cast<int>(r));
    }
  }

  // Section IV-B: one cluster problem per cluster with active robots.
  GridArray<std::uint8_t> still = dropped_cells;
  for (const ClusterAssignment& a : plan.clusters) {
    for (int r : a.dormant) {
      still(positions[static_cast<std::size_t>(r)].y, positions[static_cast<std::size_t>(r)].x) = 1;
    }
  }
  std::vector<std::size_t> planned;
  std::vector<ClusterProblem> problems;
  for (std::size_t k = 0; k < plan.clusters.size(); ++k) {
    const ClusterAssignment& a = plan.clusters[k];
    if (a.active.empty()) {
      continue;
    }
    ClusterProblem p =
        ClusterProblem::empty_over(s.motion, length, view.width(), view.height(), a.box);
    p.costs = params_.costs;
    for (int y = a.box.y0; y <= a.box.y1; ++y) {
      for (int x = a.box.x0; x <= a.box.x1; ++x) {
        if (view.known_free({x, y}) && still(y, x) == 0) {
          p.set_utility({x, y}, utility(y, x));
        } else {
          p.forbid({x, y});
        }
      }
    }
    for (int r : a.active) {
      p.starts.push_back(states[static_cast<std::size_t>(r)]);
    }
    planned.push_back(k);
    problems.push_back(std::move(p));
  }
  std::vector<PlanResult> results(problems.size());
  s.solves.run(problems.size(), [&](std::size_t i) {
    SolveLimits limits = SolveLimits::within(params_.solve_time_limit_s);
    limits.resource_limit = params_.solve_budget;
    limits.stop = stop;
    results[i] = s.planner->solve(problems[i], limits);
  });

  plan.trajectories.reserve(n);
  for (std::size_t r = 0; r < n; ++r) {
    plan.trajectories.emplace_back(static_cast<std::size_t>(length) + 1, states[r]);
  }
  for (std::size_t i = 0; i < problems.size(); ++i) {
    ClusterAssignment& a = plan.clusters[planned[i]];
    const PlanResult& result = results[i];
    a.status = result.status;
    a.fell_back = result.stats.fell_back;
    plan.fallbacks += result.status == PlanStatus::optimal ? 0 : 1;
    if (!result.plan.empty()) {
      for (std::size_t j = 0; j < a.active.size(); ++j) {
        plan.trajectories[static_cast<std::size_t>(a.active[j])] = result.plan[j];
      }
    }
  }
  if (s.motion == MotionModelKind::turtlebot) {
    turn_idle_toward_paths(plan, first_step);
  }
  if (params_.skip_idle_steps) {
    move_idle_steps_to_end(plan);
    trim_idle_tail(plan);
  }
  s.last_moved =
      std::any_of(plan.trajectories.begin(), plan.trajectories.end(),
                  [](const Trajectory& tr) { return tr.back().cell != tr.front().cell; });
  s.operational_last = static_cast<int>(n - plan.dropped.size() - plan.failed.size());
  ++s.horizon_index;
  return plan;
}

}  // namespace rhocop
