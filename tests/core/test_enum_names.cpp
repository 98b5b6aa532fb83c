#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/experiments/suites.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/sensing/range_finder.hpp"

namespace rhocop {
namespace {

/// Every listed name parses to a value whose name it is, no two alike, and
/// nothing else parses: the CLI's choices are exactly what the library takes.
template <typename Parse, typename Name>
void expect_names_round_trip(const std::vector<std::string_view>& names, Parse parse, Name name,
                             std::size_t values) {
  EXPECT_EQ(names.size(), values);
  EXPECT_EQ(std::set<std::string_view>(names.begin(), names.end()).size(), names.size());
  for (const std::string_view n : names) {
    const auto value = parse(n);
    ASSERT_TRUE(value.has_value()) << n;
    EXPECT_EQ(name(*value), n);
    EXPECT_FALSE(parse(std::string(n) + " ").has_value()) << n;
  }
  EXPECT_FALSE(parse("").has_value());
}

TEST(EnumNames, EveryListedNameParsesBackToItself) {
  expect_names_round_trip(motion_model_names(), parse_motion_model, motion_model_name, 2);
  expect_names_round_trip(mission_mode_names(), parse_mission_mode, mission_mode_name, 4);
  expect_names_round_trip(team_schedule_names(), parse_team_schedule, team_schedule_name, 2);
  expect_names_round_trip(obstacle_sighting_names(), parse_obstacle_sighting,
                          obstacle_sighting_name, 2);
  expect_names_round_trip(suite_names(), parse_suite_name, suite_name, 5);
  // The first is the default the CLI's help names first.
  EXPECT_EQ(motion_model_names().front(), "turtlebot");
  EXPECT_EQ(mission_mode_names().front(), "rhocop");
}

}  // namespace
}  // namespace rhocop
