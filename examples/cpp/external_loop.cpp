// An external loop, as a robot integration runs one: its own robots, its
// own sensor and its own executor around rhocop's GlobalPlanner, step by
// step (docs/integration.md). The robots here are simulated, but nothing
// of rhocop's mission code is used: the loop merges what its sensor saw,
// asks for a horizon, executes it and stops when no work is left.
#include <rhocop/rhocop.hpp>

#include <cstdlib>
#include <iostream>
#include <vector>

namespace {

// The host's own sensor: a bumper ring that sees the 4 neighbours.
void sense_neighbours(const rhocop::WorkspaceGrid& world, rhocop::Cell at,
                      rhocop::LocalView& view) {
  view.mark_covered(at);
  for (const rhocop::Heading h : rhocop::kHeadings) {
    const rhocop::Cell c = rhocop::step(at, h);
    if (world.contains(c)) {
      view.record({c, world.is_free(c) ? 0.0 : 1.0});
    }
  }
}

}  // namespace

int main() {
  const rhocop::WorkspaceGrid world = rhocop::WorkspaceGrid::from_rows({
      "............",
      "....@@@.....",
      "....@.......",
      "....@...@@..",
      "........@...",
      "............",
  });
  std::vector<rhocop::RobotState> robots{{{0, 0}, rhocop::Heading::south},
                                         {{11, 5}, rhocop::Heading::north}};
  rhocop::GlobalView view(world.width(), world.height());
  for (const rhocop::RobotState& r : robots) {
    rhocop::LocalView local(world.width(), world.height());
    sense_neighbours(world, r.cell, local);
    view.merge(local);
  }
  rhocop::GlobalPlanner planner(rhocop::GlobalPlannerParams{}, rhocop::MotionModelKind::turtlebot,
                                /*seed=*/1);
  std::int64_t newly_covered = 0;
  int horizons = 0;
  for (; horizons < 500; ++horizons) {
    const rhocop::HorizonPlan plan = planner.plan(view, robots, newly_covered);
    if (!plan.work_left()) {
      break;
    }
    const std::int64_t before = view.count(rhocop::CoverageStatus::covered);
    // The host's executor: each robot follows its trajectory; its sensor
    // reports from every state.
    for (std::size_t r = 0; r < robots.size(); ++r) {
      rhocop::LocalView local(world.width(), world.height());
      for (const rhocop::RobotState& s : plan.trajectories[r]) {
        sense_neighbours(world, s.cell, local);
      }
      view.merge(local);
      robots[r] = plan.trajectories[r].back();
    }
    newly_covered = view.count(rhocop::CoverageStatus::covered) - before;
  }
  const std::int64_t covered = view.count(rhocop::CoverageStatus::covered);
  std::cout << "covered " << covered << " of " << world.count(rhocop::CellState::free)
            << " free cells in " << horizons << " horizons\n";
  return covered == world.count(rhocop::CellState::free) ? EXIT_SUCCESS : EXIT_FAILURE;
}
