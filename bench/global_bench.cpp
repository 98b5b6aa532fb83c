// The global planner's own work at scale: clustering and box merging for
// 64 to 4096 robots, the far-sighted guidance's searches (the balanced
// partition of the work, one robot's terminal values), and one whole
// horizon (views to plans) for 64 to 1024 robots on a 512 x 512 workspace,
// and one request of the asynchronous schedule.

#include <benchmark/benchmark.h>

#include <rhocop/rhocop.hpp>

#include <vector>

namespace {

using namespace rhocop;

const WorkspaceGrid& large_map() {
  static const WorkspaceGrid grid =
      make_random_workspace({.width = 512, .height = 512, .obstacle_density = 0.1, .seed = 1});
  return grid;
}

std::vector<Cell> positions_of(const std::vector<RobotState>& robots) {
  std::vector<Cell> out;
  out.reserve(robots.size());
  for (const RobotState& r : robots) {
    out.push_back(r.cell);
  }
  return out;
}

// IV-A1 and IV-A3 for state.range(0) robots spread over the map.
void BM_ClusterAndBound(benchmark::State& state) {
  const auto robots = place_robots(large_map(), static_cast<int>(state.range(0)), 7);
  const auto positions = positions_of(robots);
  const Clusterer clusterer(3);
  std::size_t clusters = 0;
  for ([[maybe_unused]] auto _ : state) {
    const auto boxed =
        bound_clusters(clusterer.cluster(positions), positions, 3, large_map().bounds());
    clusters = boxed.size();
    benchmark::DoNotOptimize(boxed.data());
  }
  state.counters["clusters"] = static_cast<double>(clusters);
}
BENCHMARK(BM_ClusterAndBound)->RangeMultiplier(4)->Range(64, 4096)->Unit(benchmark::kMillisecond);

// The view after sensing at the starts of `robots`.
GlobalView view_at_starts(const std::vector<RobotState>& robots) {
  const RangeFinder sensor(default_range_finder(MotionModelKind::turtlebot));
  GlobalView view(512, 512);
  for (const RobotState& r : robots) {
    view.merge(sense_along(large_map(), std::span<const RobotState>(&r, 1), sensor));
  }
  return view;
}

// partition_work over the whole map for state.range(0) robots: the
// shares guidance runs it three times a horizon.
void BM_PartitionWork(benchmark::State& state) {
  const auto robots = place_robots(large_map(), static_cast<int>(state.range(0)), 9);
  const GlobalView view = view_at_starts(robots);
  const std::vector<std::uint8_t> operational(robots.size(), 1);
  const std::vector<double> bias(robots.size(), 0.0);
  const GridArray<std::uint8_t> blocked = GridArray<std::uint8_t>::Zero(512, 512);
  for ([[maybe_unused]] auto _ : state) {
    const WorkShares shares =
        partition_work(view, robots, operational, blocked, MotionModelKind::turtlebot, bias);
    benchmark::DoNotOptimize(shares.nearest.data());
  }
}
BENCHMARK(BM_PartitionWork)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

// One robot's terminal values: steps from every state of its 7 x 7 reach
// to the nearest cell of its share, for each of state.range(0) robots.
void BM_StepsToShares(benchmark::State& state) {
  const auto robots = place_robots(large_map(), static_cast<int>(state.range(0)), 9);
  const GlobalView view = view_at_starts(robots);
  const std::vector<std::uint8_t> operational(robots.size(), 1);
  const std::vector<double> bias(robots.size(), 0.0);
  const GridArray<std::uint8_t> blocked = GridArray<std::uint8_t>::Zero(512, 512);
  const WorkShares shares =
      partition_work(view, robots, operational, blocked, MotionModelKind::turtlebot, bias);
  for ([[maybe_unused]] auto _ : state) {
    for (std::size_t r = 0; r < robots.size(); ++r) {
      const GridRect reach = square_around(robots[r].cell, 3).intersected({0, 0, 511, 511});
      benchmark::DoNotOptimize(
          steps_to_targets(view, blocked, MotionModelKind::turtlebot, shares.cells[r], reach)
              .data());
    }
  }
}
BENCHMARK(BM_StepsToShares)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

// One horizon of the global planner, from the view the robots have after
// sensing at their starts, for state.range(0) robots.
void BM_GlobalPlannerHorizon(benchmark::State& state) {
  const auto robots = place_robots(large_map(), static_cast<int>(state.range(0)), 9);
  const GlobalView view = view_at_starts(robots);
  for ([[maybe_unused]] auto _ : state) {
    GlobalPlanner planner({}, MotionModelKind::turtlebot, 1, 2);
    benchmark::DoNotOptimize(planner.plan(view, robots, 0).trajectories.data());
  }
}
BENCHMARK(BM_GlobalPlannerHorizon)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

// One request of the asynchronous schedule from the same view: an eighth
// of state.range(0) robots ask, the others parked where they stand (their
// cells held), as when a few plans run out at once.
void BM_GlobalPlannerRequest(benchmark::State& state) {
  const auto robots = place_robots(large_map(), static_cast<int>(state.range(0)), 9);
  const GlobalView view = view_at_starts(robots);
  PlanRequest request;
  request.held.emplace_back();
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (r % 8 == 0) {
      request.asking.push_back(static_cast<int>(r));
    } else {
      request.held.front().push_back(robots[r].cell);
    }
  }
  for ([[maybe_unused]] auto _ : state) {
    GlobalPlanner planner({}, MotionModelKind::turtlebot, 1, 2);
    benchmark::DoNotOptimize(planner.plan_requested(view, robots, request).trajectories.data());
  }
}
BENCHMARK(BM_GlobalPlannerRequest)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
