// An external loop, as a robot integration runs one: its own robots, its
// own sensor and its own executor around rhocop's GlobalPlanner, step by
// step (docs/integration.md). The robots here are simulated, but nothing
// of rhocop's mission code is used: the loop merges what its sensor saw,
// asks for a horizon, executes it and stops when no work is left.
#include <rhocop/rhocop.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <vector>

namespace {

// The host's own sensor: a bumper ring that sees the 4 neighbours (in the
// record: range 1 all round).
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

int main(int argc, char** argv) {
  const rhocop::WorkspaceGrid world = rhocop::WorkspaceGrid::from_rows({
      "............",
      "....@@@.....",
      "....@.......",
      "....@...@@..",
      "........@...",
      "............",
  });
  const std::vector<rhocop::RobotState> starts{{{0, 0}, rhocop::Heading::south},
                                               {{11, 5}, rhocop::Heading::north}};
  rhocop::MissionRecord header;
  header.map_source = "external-loop-example";
  header.seed = 1;
  header.sensor = {1, 360.0};
  header.starts = starts;
  rhocop::MissionRecorder recorder(world, header);
  rhocop::GlobalView view(world.width(), world.height());
  for (const rhocop::RobotState& r : starts) {
    rhocop::LocalView local(world.width(), world.height());
    sense_neighbours(world, r.cell, local);
    recorder.merge(view, local);
  }
  rhocop::GlobalPlanner planner(header.planner, header.motion, header.seed);
  std::string stop_reason = "stopped at the limit of 500 horizons";
  while (recorder.horizons() < 500) {
    const rhocop::HorizonPlan plan =
        planner.plan(view, recorder.states(), recorder.newly_covered());
    if (!plan.work_left()) {
      stop_reason = "complete: no work left that the robots can reach";
      break;
    }
    recorder.begin_horizon(plan, 0.0);
    // The host's executor: each robot follows its trajectory; its sensor
    // reports from every state.
    for (const rhocop::Trajectory& trajectory : plan.trajectories) {
      rhocop::LocalView local(world.width(), world.height());
      for (const rhocop::RobotState& s : trajectory) {
        sense_neighbours(world, s.cell, local);
      }
      recorder.merge(view, local);
    }
    recorder.end_horizon(plan.trajectories);
  }
  const rhocop::MissionRecord record = std::move(recorder).finish(stop_reason);
  const std::string json = rhocop::run_record_to_json(record);
  const std::vector<std::string> problems = rhocop::validate_run_record(json, world);
  for (const std::string& p : problems) {
    std::cerr << "record: " << p << "\n";
  }
  if (argc > 1) {
    std::ofstream(argv[1]) << json;
  }
  std::cout << "covered " << record.metrics.covered_cells << " of "
            << record.metrics.reachable_free_cells << " free cells in " << record.metrics.iterations
            << " horizons\n";
  return record.metrics.complete && problems.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
}
