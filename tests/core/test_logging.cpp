#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>
#include <string>

#include "rhocop/core/logging.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/workspace/default_workspace.hpp"

namespace rhocop {
namespace {

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++count;
  }
  return count;
}

TEST(Logging, QuietByDefaultWithTheNameRhocop) {
  const auto own = logger();
  EXPECT_EQ(own->name(), kLoggerName);
  EXPECT_EQ(own->level(), spdlog::level::warn);
}

TEST(Logging, AHostLoggerHearsEachHorizonAtInfoAndEachSolveAtDebug) {
  std::ostringstream out;
  auto host = std::make_shared<spdlog::logger>(
      "host", std::make_shared<spdlog::sinks::ostream_sink_mt>(out));
  host->set_pattern("%l %v");
  const WorkspaceGrid truth = default_workspace();
  host->set_level(spdlog::level::info);
  set_logger(host);
  const MissionRecord record = run_mission(truth, "<default>", place_robots(truth, 3, 2), {});
  std::string text = out.str();
  EXPECT_EQ(occurrences(text, "info horizon "), record.horizons.size()) << text;
  EXPECT_EQ(occurrences(text, "debug "), 0U);
  EXPECT_NE(text.find("info mission <default>: 3 robots"), std::string::npos) << text;

  out.str("");
  host->set_level(spdlog::level::debug);
  const MissionRecord again = run_mission(truth, "<default>", place_robots(truth, 3, 2), {});
  text = out.str();
  std::size_t clusters = 0;
  for (const HorizonRecord& h : again.horizons) {
    clusters += h.clusters.size();
  }
  EXPECT_EQ(occurrences(text, "debug cluster of "), clusters) << text.substr(0, 400);

  set_logger(nullptr);
  EXPECT_EQ(logger()->name(), kLoggerName);
}

TEST(Logging, AtTraceTheSharesGuidanceSaysWhatEachRobotWasGiven) {
  std::ostringstream out;
  auto host = std::make_shared<spdlog::logger>(
      "host", std::make_shared<spdlog::sinks::ostream_sink_mt>(out));
  host->set_pattern("%l %v");
  host->set_level(spdlog::level::debug);
  set_logger(host);
  const WorkspaceGrid truth = default_workspace();
  (void)run_mission(truth, "<default>", place_robots(truth, 3, 2), {});
  EXPECT_EQ(occurrences(out.str(), "shares: "), 0U);

  out.str("");
  host->set_level(spdlog::level::trace);
  const MissionRecord record = run_mission(truth, "<default>", place_robots(truth, 3, 2), {});
  set_logger(nullptr);
  const std::string text = out.str();
  // Every robot, every horizon (the shares guidance drops none).
  EXPECT_EQ(occurrences(text, "trace shares: robot "), 3 * record.horizons.size())
      << text.substr(0, 400);
  EXPECT_NE(text.find("trace shares: robot 2 at ("), std::string::npos);
  EXPECT_NE(text.find(" work cells ("), std::string::npos);
  EXPECT_NE(text.find(", load "), std::string::npos);
  EXPECT_NE(text.find(", bias "), std::string::npos);
  // By the end some robot has no work of its own and is told where to go.
  EXPECT_TRUE(text.find(", helps robot ") != std::string::npos ||
              text.find(", second share ") != std::string::npos)
      << text.substr(text.size() > 800 ? text.size() - 800 : 0);
}

}  // namespace
}  // namespace rhocop
