#include <gtest/gtest.h>

#include <algorithm>

#include "rhocop/core/version.hpp"
#include "test_helpers/cli.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

using test::data_file;
using test::run_cli;

std::size_t line_count(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Cli, VersionIsTheLibraryVersion) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string(version()) + "\n");
}

TEST(Cli, InfoOnTheDefaultWorkspace) {
  const auto r = run_cli("info");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"width\": 24"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"free_cells\": 262"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"largest_component\": 262"), std::string::npos) << r.out;
}

TEST(Cli, InfoOnDen312d) {
  const auto r = run_cli("info " + data_file("maps/movingai/den312d.map").string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* field :
       {"\"width\": 65", "\"height\": 81", "\"free_cells\": 2445", "\"obstacle_cells\": 2820",
        "\"unknown_cells\": 0", "\"largest_component\": 2445"}) {
    EXPECT_NE(r.out.find(field), std::string::npos) << field << " in " << r.out;
  }
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
}

TEST(Cli, InfoOnWillowWithAndWithoutCoarsening) {
  const std::string yaml = data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml").string();
  const auto fine = run_cli("info " + yaml);
  ASSERT_EQ(fine.status, 0) << fine.err;
  EXPECT_NE(fine.out.find("\"free_cells\": 109207"), std::string::npos);
  EXPECT_NE(fine.out.find("\"obstacle_cells\": 544"), std::string::npos);
  EXPECT_NE(fine.out.find("\"unknown_cells\": 234377"), std::string::npos);
  const auto coarse = run_cli("info " + yaml + " --cell-size 1.0");
  ASSERT_EQ(coarse.status, 0) << coarse.err;
  EXPECT_NE(coarse.out.find("\"width\": 56"), std::string::npos) << coarse.out;
  EXPECT_NE(coarse.out.find("\"height\": 60"), std::string::npos) << coarse.out;
}

TEST(Cli, BadMapsExitOneWithOneLineNamingTheProblem) {
  const test::TempDir dir;
  const auto bad_char = dir.write("bad.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n");
  const auto huge = dir.write("huge.map", "type octile\nheight 100000000\nwidth 100000000\nmap\n");
  const auto bad_yaml = dir.write("bad.yaml", "image: [\n");
  const struct {
    std::string args;
    std::string says;
  } cases[] = {
      {"info " + bad_char.string(), "bad.map:5:2:"},
      {"info " + huge.string(), "limit"},
      {"info " + bad_yaml.string(), "bad.yaml:"},
      {"info " + (dir.path() / "missing.map").string(), "no such file"},
      {"info " + dir.path().string() + "/", "unknown map format"},
      {"info " + data_file("maps/movingai/den312d.map").string() + " --cell-size 1",
       "only to a ROS map"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.status, 1) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
    EXPECT_EQ(line_count(r.err), 1U) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(Cli, BadUsageExitsTwo) {
  for (const char* args : {"", "info --bogus", "info --cell-size -2 x.yaml",
                           "info --cell-size abc x.yaml", "nosuchcommand", "info a.map b.map"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1U) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

}  // namespace
}  // namespace rhocop
