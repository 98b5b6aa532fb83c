// Cluster solves per backend: robots x horizon x window side, on problems
// like those of docs/solver-notes (random utilities 0..9, 10 % forbidden
// cells, robots started in a 5 x 5 patch so that they interact). Each
// iteration solves one of three seeded problems under a 5 s limit; the
// counters give the share proven optimal and the mean objective.

#include <benchmark/benchmark.h>

#include <rhocop/rhocop.hpp>

#include <string>
#include <vector>

namespace {

using namespace rhocop;

ClusterProblem interacting_cluster(int robots, int horizon, int side, std::uint64_t seed) {
  Rng rng(seed * 7919 + static_cast<std::uint64_t>(robots * 100 + horizon * 10 + side));
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::turtlebot, horizon, side, side,
                                                {0, 0, side - 1, side - 1});
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      if (rng.below(10) == 0) {
        p.forbid({x, y});
      } else {
        p.set_utility({x, y}, static_cast<double>(rng.below(10)));
      }
    }
  }
  p.costs = {.move = 1.0, .rotate = 1.0, .wait = 0.0};
  const int patch = side / 2 - 2;
  while (static_cast<int>(p.starts.size()) < robots) {
    const Cell c{patch + static_cast<int>(rng.below(5)), patch + static_cast<int>(rng.below(5))};
    const bool taken = std::any_of(p.starts.begin(), p.starts.end(),
                                   [c](const RobotState& s) { return s.cell == c; });
    if (!taken && p.is_allowed(c)) {
      p.starts.push_back({c, kHeadings[rng.below(4)]});
    }
  }
  return p;
}

void solve_benchmark(benchmark::State& state, const CoveragePlanner& planner) {
  const int robots = static_cast<int>(state.range(0));
  const int horizon = static_cast<int>(state.range(1));
  const int side = static_cast<int>(state.range(2));
  std::vector<ClusterProblem> problems;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    problems.push_back(interacting_cluster(robots, horizon, side, seed));
  }
  std::size_t i = 0;
  double optimal = 0.0;
  double objective = 0.0;
  for ([[maybe_unused]] auto _ : state) {
    const PlanResult r = planner.solve(problems[i++ % problems.size()], SolveLimits::within(5.0));
    optimal += r.status == PlanStatus::optimal ? 1.0 : 0.0;
    objective += r.objective;
  }
  state.counters["optimal"] = benchmark::Counter(optimal, benchmark::Counter::kAvgIterations);
  state.counters["objective"] = benchmark::Counter(objective, benchmark::Counter::kAvgIterations);
}

void BM_ClusterBnb(benchmark::State& state) {
  solve_benchmark(state, BranchAndBoundPlanner());
}
void BM_ClusterZ3(benchmark::State& state) {
  solve_benchmark(state, Z3Planner());
}
// Z3's own default MaxSAT engine, which rhocop's default (wmax) replaced.
void BM_ClusterZ3Maxres(benchmark::State& state) {
  solve_benchmark(state, Z3Planner({.maxsat_engine = "maxres"}));
}

/// Robots, horizon and window side of every cluster benchmark.
std::vector<std::vector<std::int64_t>> sizes() {
  return {{1, 2, 3, 4, 6}, {2, 4, 6, 8}, {10, 20, 30}};
}

BENCHMARK(BM_ClusterBnb)
    ->ArgNames({"robots", "L", "side"})
    ->ArgsProduct(sizes())
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ClusterZ3)
    ->ArgNames({"robots", "L", "side"})
    ->ArgsProduct(sizes())
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_ClusterZ3Maxres)
    ->ArgNames({"robots", "L", "side"})
    ->ArgsProduct(sizes())
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same clusters planned in ticks (ClusterProblem::robot_durations):
// every other robot takes 2 ticks a forward step, so that its moves are
// chains of states on the way; L counts ticks. Against BM_ClusterBnb at
// the same L, what the states on the way cost branch and bound.
void BM_ClusterBnbInTicks(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const int horizon = static_cast<int>(state.range(1));
  const int side = static_cast<int>(state.range(2));
  std::vector<ClusterProblem> problems;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    ClusterProblem p = interacting_cluster(robots, horizon, side, seed);
    for (int r = 0; r < robots; ++r) {
      p.robot_durations.push_back({.forward = r % 2 == 0 ? 1 : 2, .rotate = 1, .wait = 1});
    }
    problems.push_back(std::move(p));
  }
  const BranchAndBoundPlanner bnb;
  std::size_t i = 0;
  double optimal = 0.0;
  for ([[maybe_unused]] auto _ : state) {
    const PlanResult r = bnb.solve(problems[i++ % problems.size()], SolveLimits::within(5.0));
    optimal += r.status == PlanStatus::optimal ? 1.0 : 0.0;
  }
  state.counters["optimal"] = benchmark::Counter(optimal, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ClusterBnbInTicks)
    ->ArgNames({"robots", "L", "side"})
    ->ArgsProduct({{2, 4}, {4, 8}, {10}})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A cluster as box merging leaves it on a crowded map: state.range(0)
// robots spread 8 cells apart over one box (utilities 0..9, as above),
// L = 3, so that few of them can reach each other. Solved whole, or cut into its
// independent parts (solve_in_parts), under bnb's mission budget.
ClusterProblem spread_cluster(int robots) {
  Rng rng(static_cast<std::uint64_t>(robots));
  const int side = 8 * 4 + 4;
  ClusterProblem p = ClusterProblem::empty_over(MotionModelKind::turtlebot, 3, side, side,
                                                {0, 0, side - 1, side - 1});
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      p.set_utility({x, y}, static_cast<double>(rng.below(10)));
    }
  }
  p.costs = {.move = 1.0, .rotate = 1.0, .wait = 0.0};
  for (int r = 0; r < robots; ++r) {
    p.starts.push_back({{2 + 8 * (r % 4) + (r / 4) % 2, 2 + 8 * (r / 4)},
                        kHeadings[static_cast<std::size_t>(r % 4)]});
  }
  return p;
}

void spread_benchmark(benchmark::State& state, bool in_parts) {
  const ClusterProblem p = spread_cluster(static_cast<int>(state.range(0)));
  const BranchAndBoundPlanner bnb;
  SolveLimits limits;
  limits.resource_limit = bnb.default_budget();
  double optimal = 0.0;
  double objective = 0.0;
  for ([[maybe_unused]] auto _ : state) {
    const PlanResult r = in_parts ? solve_in_parts(bnb, p, limits) : bnb.solve(p, limits);
    optimal += r.status == PlanStatus::optimal ? 1.0 : 0.0;
    objective += r.objective;
  }
  state.counters["optimal"] = benchmark::Counter(optimal, benchmark::Counter::kAvgIterations);
  state.counters["objective"] = benchmark::Counter(objective, benchmark::Counter::kAvgIterations);
}

void BM_SpreadClusterWhole(benchmark::State& state) {
  spread_benchmark(state, false);
}
void BM_SpreadClusterInParts(benchmark::State& state) {
  spread_benchmark(state, true);
}
BENCHMARK(BM_SpreadClusterWhole)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpreadClusterInParts)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
