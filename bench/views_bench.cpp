// Sensing and view aggregation (Eq. 5-7) at the scale the global planner
// meets: 1024 robots on a 512 x 512 workspace, horizons of a few steps.

#include <benchmark/benchmark.h>

#include <rhocop/rhocop.hpp>

#include <vector>

namespace {

using namespace rhocop;

/// Random short walks of `robots` turtlebots, one per robot, on `grid`.
std::vector<std::vector<RobotState>> random_walks(const WorkspaceGrid& grid, int robots, int steps,
                                                  std::uint64_t seed) {
  Rng rng(seed);
  const MotionModel model(MotionModelKind::turtlebot);
  std::vector<std::vector<RobotState>> walks;
  while (static_cast<int>(walks.size()) < robots) {
    RobotState s{{static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.width()))),
                  static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.height())))},
                 kHeadings[rng.below(4)]};
    if (!grid.is_free(s.cell)) {
      continue;
    }
    std::vector<RobotState> walk{s};
    for (int t = 0; t < steps; ++t) {
      const auto options = model.applicable(s);
      const RobotState next = model.post(s, options[rng.below(options.size())]);
      if (grid.is_free(next.cell)) {
        s = next;
      }
      walk.push_back(s);
    }
    walks.push_back(std::move(walk));
  }
  return walks;
}

const WorkspaceGrid& large_map() {
  static const WorkspaceGrid grid =
      make_random_workspace({.width = 512, .height = 512, .obstacle_density = 0.1, .seed = 1});
  return grid;
}

// One robot's local view over a horizon of state.range(0) steps.
void BM_SenseAlong(benchmark::State& state) {
  const auto walks = random_walks(large_map(), 64, static_cast<int>(state.range(0)), 2);
  const RangeFinder sensor(default_range_finder(MotionModelKind::turtlebot));
  std::size_t i = 0;
  for ([[maybe_unused]] auto _ : state) {
    const auto& walk = walks[i++ % walks.size()];
    benchmark::DoNotOptimize(sense_along(large_map(), std::span<const RobotState>(walk), sensor));
  }
}
BENCHMARK(BM_SenseAlong)->Arg(2)->Arg(4)->Arg(8);

// Merging state.range(0) local views into the global view of 512 x 512.
void BM_GlobalViewMerge(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const auto walks = random_walks(large_map(), robots, 4, 3);
  const RangeFinder sensor(default_range_finder(MotionModelKind::turtlebot));
  std::vector<LocalView> views;
  views.reserve(walks.size());
  for (const auto& walk : walks) {
    views.push_back(sense_along(large_map(), std::span<const RobotState>(walk), sensor));
  }
  GlobalView global(512, 512);
  for ([[maybe_unused]] auto _ : state) {
    global.merge(std::span<const LocalView>(views));
    benchmark::DoNotOptimize(global.raw().data());
  }
  state.SetItemsProcessed(state.iterations() * robots);
}
BENCHMARK(BM_GlobalViewMerge)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

// Counting |C_G|, |V_G|, |U_G| over the whole 512 x 512 view.
void BM_GlobalViewCount(benchmark::State& state) {
  const GlobalView global = GlobalView::fully_observed(large_map());
  for ([[maybe_unused]] auto _ : state) {
    benchmark::DoNotOptimize(global.count(CoverageStatus::visible));
  }
}
BENCHMARK(BM_GlobalViewCount)->Unit(benchmark::kMicrosecond);

}  // namespace
