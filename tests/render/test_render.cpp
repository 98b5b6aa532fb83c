#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cairo.h>

#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/render/render.hpp"
#include "rhocop/render/replay.hpp"
#include "rhocop/workspace/default_workspace.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"
#include "test_helpers/png.hpp"

namespace rhocop {
namespace {

struct Mission {
  WorkspaceGrid truth = default_workspace();
  std::string json;
};

const Mission& mission() {
  static const Mission m = [] {
    Mission out;
    MissionParams params;
    params.seed = 3;
    params.failures = {{2, 6}};
    const MissionRecord r =
        run_mission(out.truth, "<default>", place_robots(out.truth, 4, 3), params);
    out.json = run_record_to_json(r);
    return out;
  }();
  return m;
}

TEST(Replay, FramesFollowTheRecord) {
  const MissionReplay replay = parse_replay(mission().json);
  const auto metrics = nlohmann::json::parse(mission().json).at("metrics");
  const auto covered = metrics.at("covered_cells").get<std::int64_t>();
  ASSERT_EQ(replay.frames.size(), metrics.at("iterations").get<std::size_t>() + 1);
  EXPECT_EQ(replay.frames.back().covered, covered);
  EXPECT_EQ(replay.covered_at_step.size(),
            metrics.at("total_horizon_length").get<std::size_t>() + 1);
  EXPECT_EQ(replay.covered_at_step.back(), covered);
  for (std::size_t k = 1; k < replay.frames.size(); ++k) {
    EXPECT_GE(replay.frames[k].covered, replay.frames[k - 1].covered);
    EXPECT_EQ(replay.frames[k].step, replay.frames[k - 1].step + replay.frames[k - 1].length);
  }
  // Robot 2 fails from horizon 6 on.
  EXPECT_EQ(replay.frames[6].robots[2].role, ReplayRole::failed);
  EXPECT_NE(replay.frames[5].robots[2].role, ReplayRole::failed);
  EXPECT_THROW((void)parse_replay("{\"format\": 1}"), ParseError);
  EXPECT_THROW((void)parse_replay("not json"), ParseError);
}

// Each frame's robot counts and boxes are the record's: active robots are
// the clustered ones that are not dormant, operational ones all clustered
// robots, and the boxes those of the horizon that starts there.
TEST(Replay, FrameCountsAndBoxesAreTheHorizonsOwn) {
  const MissionReplay replay = parse_replay(mission().json);
  const auto horizons = nlohmann::json::parse(mission().json).at("horizons");
  ASSERT_EQ(replay.frames.size(), horizons.size() + 1);
  for (std::size_t k = 0; k < horizons.size(); ++k) {
    SCOPED_TRACE(k);
    int clustered = 0;
    int dormant = 0;
    std::vector<GridRect> boxes;
    for (const auto& c : horizons[k].at("clusters")) {
      clustered += static_cast<int>(c.at("robots").size());
      dormant += static_cast<int>(c.at("dormant").size());
      const auto b = c.at("box").get<std::vector<int>>();
      boxes.push_back({b[0], b[1], b[2], b[3]});
    }
    EXPECT_EQ(replay.frames[k].operational_robots(), clustered);
    EXPECT_EQ(replay.frames[k].active_robots(), clustered - dormant);
    EXPECT_EQ(replay.frames[k].boxes, boxes);
    EXPECT_EQ(replay.frames[k].length, horizons[k].at("length").get<int>());
  }
  EXPECT_EQ(replay.frames.back().operational_robots(), 3) << "robot 2 failed";
  EXPECT_EQ(replay.frames.back().length, 0);
}

// Every cell's centre pixel shows its state, and every robot its role,
// where the record puts them.
void expect_frame_shows(const MissionReplay& replay, const WorkspaceGrid& truth, std::size_t k,
                        const test::Png& png, int px) {
  const ReplayFrame& f = replay.frames[k];
  GridArray<std::uint8_t> robot_here = GridArray<std::uint8_t>::Zero(replay.height, replay.width);
  for (const ReplayRobot& r : f.robots) {
    robot_here(r.state.cell.y, r.state.cell.x) = 1;
    const Cell c = r.state.cell;
    // Behind the heading arrow, inside the disc.
    const int dx = r.state.heading == Heading::east ? -1 : r.state.heading == Heading::west ? 1 : 0;
    const int dy = r.state.heading == Heading::south   ? -1
                   : r.state.heading == Heading::north ? 1
                                                       : 0;
    const int x = c.x * px + px / 2 + dx * px * 3 / 10;
    const int y = c.y * px + px / 2 + dy * px * 3 / 10;
    const std::uint32_t want = r.role == ReplayRole::active    ? palette::kActive
                               : r.role == ReplayRole::dormant ? palette::kDormant
                               : r.role == ReplayRole::dropped ? palette::kDropped
                                                               : palette::kFailed;
    EXPECT_EQ(png.rgb(x, y), want) << "frame " << k << ", robot at " << c.x << "," << c.y;
  }
  int covered = 0;
  for (int y = 0; y < replay.height; ++y) {
    for (int x = 0; x < replay.width; ++x) {
      if (robot_here(y, x) != 0) {
        continue;
      }
      std::uint32_t want = 0;
      switch (static_cast<ReplayCell>(f.cells(y, x))) {
        case ReplayCell::unexplored:
          want = truth.is_free({x, y}) ? palette::kUnexplored : palette::kUnexploredObstacle;
          break;
        case ReplayCell::visible: want = palette::kVisible; break;
        case ReplayCell::obstacle: want = palette::kObstacle; break;
        case ReplayCell::covered: want = palette::kCovered; break;
      }
      const std::uint32_t got = png.rgb(x * px + px / 2, y * px + px / 2);
      covered += got == palette::kCovered ? 1 : 0;
      EXPECT_EQ(got, want) << "frame " << k << ", cell " << x << "," << y;
    }
  }
  EXPECT_GE(covered + static_cast<std::int64_t>(f.robots.size()), f.covered);
}

TEST(Render, FramesShowCellsAndRobotsWhereTheRecordPutsThem) {
  const MissionReplay replay = parse_replay(mission().json);
  const test::TempDir dir;
  const int px = 12;
  for (const std::size_t k : {std::size_t{0}, replay.frames.size() / 2, replay.frames.size() - 1}) {
    const auto file = dir.path() / "frame.png";
    write_frame(replay, mission().truth, k, file, ImageFormat::png, px);
    const test::Png png(file);
    ASSERT_EQ(png.width(), replay.width * px);
    ASSERT_EQ(png.height(), replay.height * px + kCaptionPixels);
    expect_frame_shows(replay, mission().truth, k, png, px);
  }
  const auto svg = dir.path() / "frame.svg";
  write_frame(replay, mission().truth, 0, svg, ImageFormat::svg, px);
  const std::string text = read_file(svg);
  EXPECT_THAT(text, testing::HasSubstr("<svg"));
  EXPECT_NE(text.find("width=\"288pt\""), std::string::npos) << text.substr(0, 300);
}

// A team mission's record: each robot's type and the clock come back in
// the replay, and a frame draws the first type as a disc and the second
// as a square, whose corner the disc leaves empty.
TEST(Render, TeamFramesShowTypesAndTicks) {
  const WorkspaceGrid truth = default_workspace();
  RobotTeam team;
  team.types.resize(2);
  team.types[0].name = "fast";
  team.types[1].name = "slow";
  team.types[1].durations.forward = 2;
  team.types[1].motion = MotionModelKind::grid;  // a team may mix motion models
  for (const RobotState& s : place_robots(truth, 4, 3)) {
    team.robots.push_back({s, static_cast<int>(team.robots.size() % 2)});
  }
  MissionParams params;
  params.team = team;
  const MissionRecord record = run_mission(truth, "<default>", team.starts(), params);
  const MissionReplay replay = parse_replay(run_record_to_json(record));
  EXPECT_EQ(replay.type_names, (std::vector<std::string>{"fast", "slow"}));
  EXPECT_EQ(replay.motions, (std::vector{MotionModelKind::turtlebot, MotionModelKind::grid,
                                         MotionModelKind::turtlebot, MotionModelKind::grid}));
  EXPECT_EQ(replay.step_end_ticks, record.clock.step_ends);
  EXPECT_EQ(replay.tick_of_step(0), 0);
  EXPECT_EQ(replay.tick_of_step(static_cast<int>(replay.trajectories[0].size()) - 1),
            record.metrics.makespan_ticks);
  const test::TempDir dir;
  const int px = 20;
  const auto file = dir.path() / "team.png";
  write_frame(replay, truth, 0, file, ImageFormat::png, px);
  const test::Png png(file);
  for (const ReplayRobot& r : replay.frames[0].robots) {
    const Cell c = r.state.cell;
    // A pixel near the cell's corner, outside the disc, inside the square.
    const std::uint32_t corner = png.rgb(c.x * px + px / 8 + 1, c.y * px + px / 8 + 1);
    EXPECT_EQ(corner == palette::kActive, r.type == 1) << "robot at " << c.x << "," << c.y;
  }
  // Without a team, a replay has one type and counts ticks as steps.
  const MissionReplay plain = parse_replay(mission().json);
  EXPECT_TRUE(plain.type_names.empty());
  EXPECT_EQ(plain.tick_of_step(7), 7);
}

TEST(Render, PlotsAreWrittenInBothFormats) {
  const MissionReplay replay = parse_replay(mission().json);
  const test::TempDir dir;
  write_plots(replay, dir.path() / "plots");
  for (const char* name : {"coverage", "robots", "planning"}) {
    const test::Png png(dir.path() / "plots" / (std::string(name) + ".png"));
    EXPECT_EQ(png.width(), 720);
    EXPECT_EQ(png.height(), 440);
    EXPECT_NE(read_file(dir.path() / "plots" / (std::string(name) + ".svg")).find("<svg"),
              std::string::npos);
  }
}

TEST(Render, BadRequestsAreErrors) {
  const MissionReplay replay = parse_replay(mission().json);
  const test::TempDir dir;
  EXPECT_THROW(write_frame(replay, mission().truth, replay.frames.size(), dir.path() / "x.png",
                           ImageFormat::png, 4),
               Error);
  EXPECT_THROW(
      write_frame(replay, WorkspaceGrid(3, 3), 0, dir.path() / "x.png", ImageFormat::png, 4),
      Error);
  EXPECT_THROW(write_frame(replay, mission().truth, 0, dir.path() / "x.png", ImageFormat::png, 0),
               Error);
  const std::string message = test::error_message<Error>(
      [&] { write_frame(replay, mission().truth, 0, "/proc/no/such/x.png", ImageFormat::png, 4); });
  EXPECT_NE(message.find("/proc/no/such/x.png"), std::string::npos) << message;
}

TEST(ReplayHtml, IsSelfContained) {
  const std::string html = replay_html(mission().json, mission().truth);
  for (const char* outside : {"http://", "https://", " src=", "@import", "url("}) {
    EXPECT_EQ(html.find(outside), std::string::npos) << outside;
  }
  EXPECT_THAT(html, testing::HasSubstr("<canvas"));
  EXPECT_THAT(html, testing::HasSubstr("\"rhocop-run/1\""));
  // A record that holds "</script>" cannot end the element early.
  const std::string tricky = replay_html("{\"x\": \"</script><b>\"}", mission().truth);
  EXPECT_THAT(tricky, testing::Not(testing::HasSubstr("</script><b>")));
}

}  // namespace
}  // namespace rhocop
