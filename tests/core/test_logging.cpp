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

}  // namespace
}  // namespace rhocop
