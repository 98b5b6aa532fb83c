#include <gtest/gtest.h>

#include <span>
#include <string>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/mission_config.hpp"
#include "rhocop/workspace/generators.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

/// A team on a random map, sensing the truth as it goes.
struct World {
  WorkspaceGrid truth = make_random_workspace({20, 16, 0.12, 3});
  GlobalView view{20, 16};
  std::vector<RobotState> states;
  std::int64_t newly_covered = 0;
  RangeFinder sensor{default_range_finder(MotionModelKind::turtlebot)};

  explicit World(int robots) : states(place_robots(truth, robots, 5)) {
    for (const RobotState& s : states) {
      view.merge(sense_along(truth, std::span<const RobotState>(&s, 1), sensor));
    }
  }

  /// Plans a horizon with `planner` (robots `failed` breaking down) and
  /// runs it.
  HorizonPlan step(GlobalPlanner& planner, std::span<const int> failed = {}) {
    HorizonPlan plan = planner.plan(view, states, newly_covered, failed);
    const std::int64_t before = view.count(CoverageStatus::covered);
    for (std::size_t r = 0; r < states.size(); ++r) {
      view.merge(sense_along(truth, std::span<const RobotState>(plan.trajectories[r]), sensor));
      states[r] = plan.trajectories[r].back();
    }
    newly_covered = view.count(CoverageStatus::covered) - before;
    return plan;
  }
};

bool same_plan(const HorizonPlan& a, const HorizonPlan& b) {
  return a.length == b.length && a.trajectories == b.trajectories && a.dropped == b.dropped &&
         a.failed == b.failed && a.clusters.size() == b.clusters.size();
}

// A planner restored from another's saved state, on other threads and
// with another seed, plans what the first plans next, horizon after
// horizon; a fresh planner given the same inputs does not.
TEST(PlannerState, ARestoredPlannerPlansWhatTheSavedOneWould) {
  for (const std::string preset : {"rhocop", "paper", "frontier"}) {
    SCOPED_TRACE(preset);
    GlobalPlannerParams params = preset == "paper" ? preset_paper() : GlobalPlannerParams{};
    if (preset == "frontier") {
      params.guidance = "frontier";  // its saved state is each robot's target
    }
    if (preset == "rhocop") {
      // Horizons of several steps, where the shares' saved biases change
      // a plan within ten horizons (with one-step horizons they seldom do).
      params.lmin = 3;
      params.rho_cluster = 2;
    }
    World world(6);
    GlobalPlanner first(params, MotionModelKind::turtlebot, 11, 1);
    for (int h = 0; h < 8; ++h) {
      static_cast<void>(world.step(first));
    }
    GlobalPlanner restored(params, MotionModelKind::turtlebot, 99, 2);
    restored.restore_state(first.save_state());
    EXPECT_EQ(restored.save_state(), first.save_state());
    GlobalPlanner fresh(params, MotionModelKind::turtlebot, 11, 1);
    bool fresh_differs = false;
    for (int h = 0; h < 10; ++h) {
      const World before = world;
      const HorizonPlan expected = world.step(first);
      World for_restored = before;
      ASSERT_TRUE(same_plan(expected, for_restored.step(restored)))
          << "horizon " << h << " after the restore";
      World for_fresh = before;
      fresh_differs = fresh_differs || !same_plan(expected, for_fresh.step(fresh));
    }
    // Frontier guidance's saved targets only make a robot keep its target
    // (hysteresis), and on this map a fresh planner picks the same ones
    // within these horizons; its restore shows in the state read back.
    EXPECT_TRUE(fresh_differs || preset == "frontier");
  }
}

// The same for the asynchronous schedule's requests, whose per-robot
// stall counts are part of the state: robot 0 asks again and again while
// the others stay parked.
TEST(PlannerState, ARestoredPlannerAnswersRequestsAsTheSavedOneWould) {
  World world(3);
  const auto request = [&](GlobalPlanner& planner) {
    const PlanRequest ask{{0}, {{world.states[1].cell, world.states[2].cell}}};
    HorizonPlan plan = planner.plan_requested(world.view, world.states, ask);
    world.view.merge(
        sense_along(world.truth, std::span<const RobotState>(plan.trajectories[0]), world.sensor));
    world.states[0] = plan.trajectories[0].back();
    return plan;
  };
  GlobalPlanner first(GlobalPlannerParams{}, MotionModelKind::turtlebot, 11, 1);
  for (int h = 0; h < 6; ++h) {
    static_cast<void>(request(first));
  }
  GlobalPlanner restored(GlobalPlannerParams{}, MotionModelKind::turtlebot, 99, 2);
  restored.restore_state(first.save_state());
  EXPECT_EQ(restored.save_state(), first.save_state());
  for (int h = 0; h < 8; ++h) {
    const World before = world;
    const HorizonPlan expected = request(first);
    const World after = world;
    world = before;
    ASSERT_TRUE(same_plan(expected, request(restored))) << "request " << h << " after the restore";
    world = after;
  }
}

// Robots that broke down are part of the state: a planner restored after
// two robots failed keeps them failed (they are never reported again) and
// plans what the saved one plans.
TEST(PlannerState, ARestoredPlannerKeepsTheRobotsThatBrokeDown) {
  World world(6);
  GlobalPlanner first(GlobalPlannerParams{}, MotionModelKind::turtlebot, 11, 1);
  const std::vector<int> broke{1, 4};
  for (int h = 0; h < 6; ++h) {
    static_cast<void>(
        world.step(first, h == 2 ? std::span<const int>(broke) : std::span<const int>{}));
  }
  GlobalPlanner restored(GlobalPlannerParams{}, MotionModelKind::turtlebot, 99, 2);
  restored.restore_state(first.save_state());
  EXPECT_EQ(restored.save_state(), first.save_state());
  for (int h = 0; h < 6; ++h) {
    const World before = world;
    const HorizonPlan expected = world.step(first);
    EXPECT_EQ(expected.failed, broke);
    World for_restored = before;
    ASSERT_TRUE(same_plan(expected, for_restored.step(restored)))
        << "horizon " << h << " after the restore";
  }
}

TEST(PlannerState, RefusesAStateThatDoesNotFitNamingWhyAndKeepsItsOwn) {
  World world(3);
  GlobalPlanner planner(GlobalPlannerParams{}, MotionModelKind::turtlebot, 1, 1);
  static_cast<void>(world.step(planner));
  const std::string mine = planner.save_state();
  const auto refused = [&](const std::string& text) {
    return test::error_message<Error>([&] { planner.restore_state(text); });
  };
  EXPECT_NE(refused("not json").find("not JSON"), std::string::npos);
  EXPECT_NE(refused(R"({"format": "something else"})").find("rhocop-planner-state/1"),
            std::string::npos);
  GlobalPlannerParams frontier;
  frontier.guidance = "frontier";
  GlobalPlanner other(frontier, MotionModelKind::turtlebot, 1, 1);
  EXPECT_NE(refused(other.save_state()).find("guidance 'frontier'"), std::string::npos);
  GlobalPlanner grid(GlobalPlannerParams{}, MotionModelKind::grid, 1, 1);
  EXPECT_NE(refused(grid.save_state()).find("grid motion"), std::string::npos);
  std::string bad_ids = mine;
  bad_ids.replace(bad_ids.find("\"failed\":[]"), 11, "\"failed\":[7]");
  EXPECT_NE(refused(bad_ids).find("'failed'"), std::string::npos);
  std::string bad_bias = mine;
  bad_bias.replace(bad_bias.find("\"guidance_state\":\""), 18, "\"guidance_state\":\"x");
  EXPECT_NE(refused(bad_bias).find("guidance 'shares'"), std::string::npos);
  std::string bad_distance = mine;
  const std::size_t distance = bad_distance.find("\"nearest_to_work\":") + 18;
  bad_distance.replace(distance, bad_distance.find_first_of(",}", distance) - distance, "-1");
  EXPECT_NE(refused(bad_distance).find("'nearest_to_work'"), std::string::npos);
  EXPECT_EQ(planner.save_state(), mine);
}

}  // namespace
}  // namespace rhocop
