// What logging costs a whole mission: 8 robots on a 32 x 32 room map with
// rhocop's logger off (Arg 0), at its default level warn (1), and at debug
// into a sink that drops everything (2), so that only the formatting is
// measured, not a terminal. Off and warn must not be measurably slower
// than each other.

#include <benchmark/benchmark.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <rhocop/rhocop.hpp>

#include <memory>

namespace {

using namespace rhocop;

void BM_MissionLogging(benchmark::State& state) {
  const WorkspaceGrid truth =
      make_rooms_workspace({.width = 32, .height = 32, .room_size = 7, .seed = 3});
  const auto starts = place_robots(truth, 8, 3);
  auto log =
      std::make_shared<spdlog::logger>("rhocop", std::make_shared<spdlog::sinks::null_sink_mt>());
  constexpr spdlog::level::level_enum kLevels[] = {spdlog::level::off, spdlog::level::warn,
                                                   spdlog::level::debug};
  log->set_level(kLevels[state.range(0)]);
  set_logger(log);
  MissionParams params;
  params.threads = 1;
  for ([[maybe_unused]] auto _ : state) {
    benchmark::DoNotOptimize(run_mission(truth, "rooms", starts, params).metrics.iterations);
  }
  set_logger(nullptr);
}
BENCHMARK(BM_MissionLogging)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
