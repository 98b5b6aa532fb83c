#include "rhocop/experiments/suites.hpp"

#include <array>
#include <charconv>
#include <system_error>

#include <fmt/format.h>

#include "core/enum_names.hpp"
#include "peer_reference.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/motion/starts.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {
namespace {

// Table VIII of the paper: iterations, planning time (s), total horizon
// length and path length, each as (average, standard deviation).
struct TableViiiRow {
  int side = 0;
  MissionMode mode = MissionMode::rhocop;
  int robots = 0;
  PaperRow numbers;
};

constexpr MissionMode kSolo = MissionMode::solo;
constexpr MissionMode kIdeal = MissionMode::ideal;
constexpr MissionMode kRhocop = MissionMode::rhocop;

// clang-format off
const TableViiiRow kTableViii[] = {
    {16, kSolo, 1, {{98, 0.5}, {7.72, 0.25}, {484, 1}, {484, 1}}},
    {16, kIdeal, 4, {{44, 0.24}, {15.71, 0.2}, {161.0, 1.2}, {131.75, 0.38}}},
    {16, kIdeal, 8, {{29.0, 4.2}, {14.6, 1.75}, {105.2, 9.8}, {56.2, 2.90}}},
    {16, kIdeal, 16, {{26.78, 3.24}, {17.9, 1.74}, {103.7, 6.56}, {30.25, 2.33}}},
    {16, kRhocop, 4, {{48.83, 3.1}, {13.71, 0.34}, {210.0, 17.4}, {136, 2.98}}},
    {16, kRhocop, 8, {{30.86, 1.86}, {17.51, 0.77}, {109.4, 9.8}, {61.71, 2.90}}},
    {16, kRhocop, 16, {{28.63, 6.1}, {20.7, 1.47}, {107.88, 28.76}, {31.65, 2.34}}},
    {32, kSolo, 1, {{356.8, 3.67}, {35.12, 0.24}, {1781, 19.17}, {1781, 19.17}}},
    {32, kIdeal, 4, {{137.8, 8.1}, {61.1, 12.2}, {582.0, 38.2}, {489.75, 26.38}}},
    {32, kIdeal, 8, {{113.2, 29.2}, {147.6, 41.75}, {480.2, 179.8}, {257.2, 12.90}}},
    {32, kIdeal, 16, {{54.0, 10.1}, {176.1, 53}, {206, 33.1}, {129.25, 11.6}}},
    {32, kIdeal, 32, {{53.5, 8.3}, {115.4, 29.3}, {200.2, 40}, {61, 1.40}}},
    {32, kRhocop, 4, {{177.8, 34.56}, {37.9, 8.68}, {718.0, 127.4}, {536, 24.18}}},
    {32, kRhocop, 8, {{128.9, 25.75}, {64.7, 22.3}, {517.3, 60.8}, {268.7, 6.90}}},
    {32, kRhocop, 16, {{76.23, 12.26}, {84.6, 15.96}, {282.85, 43.4}, {142.2, 4.20}}},
    {32, kRhocop, 32, {{44.8, 6.7}, {176.3, 7.76}, {152.4, 27.2}, {60.1, 2.4}}},
    {64, kSolo, 1, {{1358, 17.67}, {141.12, 1.64}, {6785, 85}, {6785, 85}}},
    {64, kIdeal, 4, {{441, 35.1}, {160.3, 12.44}, {2182.0, 238.2}, {1959.75, 126.38}}},
    {64, kIdeal, 8, {{314.5, 29.8}, {222.1, 16.75}, {1422.3, 84.8}, {1064.7, 17.30}}},
    {64, kIdeal, 16, {{158.8, 11.9}, {158.4, 15.1}, {643.8, 60.6}, {464.3, 13.8}}},
    {64, kIdeal, 32, {{86, 6.4}, {362.7, 29.6}, {296.8, 19.40}, {224.8, 2.1}}},
    {64, kRhocop, 4, {{480, 21.9}, {105.4, 8.4}, {2356.80, 111.2}, {2149.3, 155.88}}},
    {64, kRhocop, 8, {{241.2, 25.6}, {89, 10.3}, {1129, 76.8}, {971.8, 15.90}}},
    {64, kRhocop, 16, {{170.7, 10.02}, {124.6, 9.3}, {734.15, 44.4}, {519.2, 25.720}}},
    {64, kRhocop, 32, {{90.6, 3.7}, {270.3, 11.8}, {302.66, 3.4}, {243, 3.16}}},
    {128, kSolo, 1, {{5548, 24.67}, {641, 32.24}, {27734, 169.7}, {27734, 169.7}}},
    {128, kIdeal, 8, {{814.6, 44.2}, {391.1, 21.72}, {4018, 98.4}, {3702, 46.68}}},
    {128, kIdeal, 16, {{504.8, 47.3}, {549.36, 101.6}, {2280.7, 159.2}, {1943.2, 29.50}}},
    {128, kIdeal, 32, {{257.4, 12.2}, {454.5, 27.3}, {1126, 39.1}, {910.25, 16.7}}},
    {128, kIdeal, 64, {{188.7, 13.73}, {431.6, 16.5}, {649.2, 34.40}, {476.8, 6.20}}},
    {128, kRhocop, 8, {{988.7, 104.6}, {314.2, 29.6}, {4682.0, 178.4}, {3968, 62.18}}},
    {128, kRhocop, 16, {{578.2, 30.7}, {390, 56.7}, {2540.6, 145.8}, {2137.3, 50.80}}},
    {128, kRhocop, 32, {{315.5, 32.26}, {432.8, 56.96}, {1358.85, 73.4}, {1009.3, 23.90}}},
    {128, kRhocop, 64, {{192.4, 11.6}, {417.3, 29.76}, {678.4, 39.2}, {512.5, 9.8}}},
};
// clang-format on

// The maps a user tries first (random starts facing south; the peer
// planner's own starts are the `peer` suite).
struct MapsRow {
  const char* map = "";
  int robots = 0;
  bool quick = false;
};

const MapsRow kMapsRows[] = {
    {"empty-16-16", 4, true},
    {"empty-16-16", 8, false},
    {"empty-32-32", 8, false},
    {"empty-32-32", 16, false},
    {"empty-48-48", 16, false},
    {"empty-48-48", 32, false},
    {"empty-64-64", 16, false},
    {"empty-64-64", 32, false},
    {"random-32-32-10", 8, true},
    {"room-32-32-4", 8, true},
    {"maze-32-32-4", 8, true},
    {"random-32-32-10", 16, false},
    {"room-32-32-4", 16, false},
    {"maze-32-32-4", 16, false},
    {"random-64-64-10", 16, false},
    {"random-64-64-10", 32, false},
    {"room-64-64-8", 16, false},
    {"room-64-64-8", 32, false},
    {"den312d", 16, false},
    {"den312d", 32, false},
    {"warehouse-10-20-10-2-1", 32, false},
    {"warehouse-10-20-10-2-1", 64, false},
    {"maze-128-128-10", 64, false},
    {"maze-128-128-10", 128, false},
    {"den520d", 64, false},
    {"den520d", 128, false},
    {"Berlin_1_256", 64, false},
    {"Berlin_1_256", 128, false},
};

struct ScaleRow {
  int side = 0;
  int robots = 0;
};

const ScaleRow kScaleRows[] = {{256, 64}, {256, 128}, {256, 256}, {512, 1024}, {1024, 4096}};

// Issue 14's teams: 8 turtlebots on four maps, half of them taking two
// ticks a forward step, and the same team with every robot equal, each on
// the synchronous and the asynchronous schedule; then 4
// turtlebots and 4 grid robots on every map of the maps suite.
constexpr std::array<std::string_view, 4> kTeamMaps{"room-32-32-4", "maze-32-32-4", "den312d",
                                                    "random-64-64-10"};
constexpr int kTeamRobots = 8;

RobotType team_type(std::string name, int forward_ticks,
                    MotionModelKind motion = MotionModelKind::turtlebot) {
  RobotType type;
  type.name = std::move(name);
  type.motion = motion;
  type.durations.forward = forward_ticks;
  return type;
}

std::string row_id(std::string_view map, MissionMode mode, int robots) {
  return fmt::format("{}-{}-{}", map, mission_mode_name(mode), robots);
}

std::string empty_name(int side) {
  return fmt::format("empty-{}-{}", side, side);
}

// "empty-W-H" -> (W, H); nullopt for any other name.
std::optional<std::pair<int, int>> empty_map_size(std::string_view name) {
  constexpr std::string_view prefix = "empty-";
  if (!name.starts_with(prefix)) {
    return std::nullopt;
  }
  name.remove_prefix(prefix.size());
  int width = 0;
  int height = 0;
  const char* end = name.data() + name.size();
  auto [p, ec] = std::from_chars(name.data(), end, width);
  if (ec != std::errc{} || p == end || *p != '-') {
    return std::nullopt;
  }
  auto [q, ec2] = std::from_chars(p + 1, end, height);
  if (ec2 != std::errc{} || q != end || width < 1 || height < 1 || width > limits::kMaxMapSide ||
      height > limits::kMaxMapSide) {
    return std::nullopt;
  }
  return std::pair{width, height};
}

constexpr detail::EnumNames kSuites{std::array{
    std::pair{SuiteKind::paper, std::string_view{"paper"}},
    std::pair{SuiteKind::maps, std::string_view{"maps"}},
    std::pair{SuiteKind::scale, std::string_view{"scale"}},
    std::pair{SuiteKind::peer, std::string_view{"peer"}},
    std::pair{SuiteKind::teams, std::string_view{"teams"}},
}};

}  // namespace

std::string_view suite_name(SuiteKind kind) noexcept {
  return kSuites.name(kind);
}

std::optional<SuiteKind> parse_suite_name(std::string_view name) noexcept {
  return kSuites.parse(name);
}

std::vector<std::string_view> suite_names() {
  return kSuites.names();
}

std::vector<SuiteRow> suite_rows(SuiteKind kind, bool quick) {
  std::vector<SuiteRow> rows;
  switch (kind) {
    case SuiteKind::paper:
      for (const TableViiiRow& t : kTableViii) {
        if (quick && t.side != 16) {
          continue;
        }
        const std::string map = empty_name(t.side);
        rows.push_back(
            {row_id(map, t.mode, t.robots), map, t.mode, t.robots, t.numbers, {}, {}, {}});
      }
      break;
    case SuiteKind::maps:
      for (const MapsRow& m : kMapsRows) {
        if (quick && !m.quick) {
          continue;
        }
        rows.push_back(
            {row_id(m.map, kRhocop, m.robots), m.map, kRhocop, m.robots, {}, {}, {}, {}});
      }
      break;
    case SuiteKind::scale:
      for (const ScaleRow& s : kScaleRows) {
        if (quick && (s.side != 256 || s.robots != 64)) {
          continue;
        }
        const std::string map = empty_name(s.side);
        rows.push_back({row_id(map, kRhocop, s.robots), map, kRhocop, s.robots, {}, {}, {}, {}});
      }
      break;
    case SuiteKind::teams:
      for (const std::string_view map : kTeamMaps) {
        if (quick && map != kTeamMaps[0]) {
          continue;
        }
        const std::string base = row_id(map, kRhocop, kTeamRobots);
        for (const TeamSchedule schedule : {TeamSchedule::sync, TeamSchedule::async}) {
          const std::string suffix = schedule == TeamSchedule::sync
                                         ? ""
                                         : fmt::format("-{}", team_schedule_name(schedule));
          rows.push_back({fmt::format("{}-half-slow{}", base, suffix),
                          std::string(map),
                          kRhocop,
                          kTeamRobots,
                          {},
                          {},
                          {},
                          {team_type("fast", 1), team_type("slow", 2)},
                          schedule});
          rows.push_back({fmt::format("{}-equal{}", base, suffix),
                          std::string(map),
                          kRhocop,
                          kTeamRobots,
                          {},
                          {},
                          {},
                          {team_type("fast", 1)},
                          schedule});
        }
      }
      for (std::size_t i = 0; i < std::size(kMapsRows); ++i) {
        const std::string_view map = kMapsRows[i].map;
        const bool seen =
            std::any_of(kMapsRows, kMapsRows + i, [&](const MapsRow& m) { return m.map == map; });
        if (seen || (quick && map != kTeamMaps[0])) {
          continue;
        }
        rows.push_back({row_id(map, kRhocop, kTeamRobots) + "-mixed",
                        std::string(map),
                        kRhocop,
                        kTeamRobots,
                        {},
                        {},
                        {},
                        {team_type("turtlebot", 1), team_type("rover", 1, MotionModelKind::grid)}});
      }
      break;
    case SuiteKind::peer:
      for (const peer::PeerConfiguration& c : peer::configurations()) {
        if (quick && c.robots > 8) {
          continue;
        }
        SuiteRow row{
            row_id(c.map, kRhocop, c.robots), c.map, kRhocop, c.robots, {}, c.numbers, {}, {}};
        for (const StartSpec& start : parse_starts(c.starts, row.id)) {
          row.starts.push_back({start.cell, start.heading.value_or(Heading::south)});
        }
        rows.push_back(std::move(row));
      }
      break;
  }
  return rows;
}

SuiteMap find_suite_map(std::string_view name, std::span<const std::filesystem::path> dirs) {
  const std::string file = std::string(name) + ".map";
  std::string searched;
  for (const std::filesystem::path& dir : dirs) {
    for (const std::filesystem::path& candidate : {dir / file, dir / "movingai" / file}) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec)) {
        return {load_movingai_map(candidate), candidate};
      }
    }
    searched += searched.empty() ? "" : ", ";
    searched += dir.string();
  }
  if (const auto size = empty_map_size(name)) {
    return {make_empty_workspace(size->first, size->second), std::nullopt};
  }
  throw Error(fmt::format("map '{}' not found (looked for {} in: {})", name, file,
                          searched.empty() ? "no folder" : searched));
}

}  // namespace rhocop
