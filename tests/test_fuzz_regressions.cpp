// Every input a fuzzer once crashed on (tests/fuzz_regressions/TARGET/),
// fed to the same parser: only rhocop's documented errors may come out.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/mission/mission_config.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/motion/starts.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {
namespace {

using Parser = std::function<void(std::string_view)>;

const std::map<std::string, Parser>& parsers() {
  static const std::map<std::string, Parser> table{
      {"movingai_map", [](std::string_view t) { (void)parse_movingai_map(t, "regression"); }},
      {"ros_yaml", [](std::string_view t) { (void)parse_ros_map_yaml(t, "regression", "."); }},
      {"pgm",
       [](std::string_view t) {
         (void)parse_pgm_occupancy(t, "regression", OccupancyThresholds{});
       }},
      {"starts", [](std::string_view t) { (void)parse_starts(t, "regression"); }},
      {"cluster_problem", [](std::string_view t) { (void)parse_cluster_problem(t, "regression"); }},
      {"run_record",
       [](std::string_view t) {
         if (validate_run_record(t, make_empty_workspace(8, 8)).empty()) {
           throw std::logic_error("a regression input passed as a correct record");
         }
       }},
      {"mission_config",
       [](std::string_view t) {
         MissionParams params;
         apply_mission_config(t, "regression", params);
       }},
  };
  return table;
}

TEST(FuzzRegressions, EveryCrashInputGivesADocumentedError) {
  const std::filesystem::path root =
      std::filesystem::path(RHOCOP_TEST_SOURCE_DIR) / "fuzz_regressions";
  int inputs = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    const std::string target = dir.path().filename().string();
    ASSERT_TRUE(parsers().contains(target)) << "no parser for " << dir.path();
    for (const auto& file : std::filesystem::directory_iterator(dir.path())) {
      ++inputs;
      const std::string bytes = read_file(file.path());
      try {
        parsers().at(target)(bytes);
      } catch (const Error&) {
        continue;  // the documented rejection
      } catch (const std::exception& e) {
        ADD_FAILURE() << file.path() << ": " << e.what();
      }
    }
  }
  EXPECT_GE(inputs, 3);
}

}  // namespace
}  // namespace rhocop
