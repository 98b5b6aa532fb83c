// A ROS-style occupancy grid with a frame: a nav_msgs/OccupancyGrid's
// buffer (int8, -1 unknown, 0..100, its first row the bottom of the map)
// and metadata become a workspace; world poses become cells and headings;
// a mission runs on it and its robots' states come back as world poses.
#include <rhocop/rhocop.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <vector>

int main() {
  // A 20 x 10 map at 0.25 m, its lower-left corner at (-2.5, 1.0) in the
  // map frame: a wall along the bottom row, an unknown patch, a pillar.
  rhocop::GridFrame frame;
  frame.width = 20;
  frame.height = 10;
  frame.resolution = 0.25;
  frame.origin = {-2.5, 1.0};
  std::vector<std::int8_t> data(200, 0);
  for (int x = 0; x < 20; ++x) {
    data[static_cast<std::size_t>(x)] = 100;  // row 0 of the buffer: the bottom
  }
  data[5 * 20 + 3] = -1;
  data[6 * 20 + 10] = 90;
  const rhocop::LoadedWorkspace map = rhocop::workspace_from_occupancy_grid(data, frame);
  if (map.grid.state({0, 9}) != rhocop::CellState::obstacle ||
      map.grid.state({3, 4}) != rhocop::CellState::unknown ||
      map.grid.state({10, 3}) != rhocop::CellState::obstacle) {
    std::cerr << "the buffer's rows did not land where the frame says\n";
    return EXIT_FAILURE;
  }

  // A robot at (-1.9, 2.6) facing along the map frame's +y (yaw pi/2).
  const auto cell = map.frame->cell_at({-1.9, 2.6});
  const rhocop::Heading heading = map.frame->heading_of(M_PI / 2);
  if (!cell || heading != rhocop::Heading::north) {
    std::cerr << "pose not on the map\n";
    return EXIT_FAILURE;
  }
  rhocop::MissionParams params;
  params.seed = 1;
  const rhocop::MissionRecord record =
      rhocop::run_mission(map, {{*cell, heading}, {{15, 2}, rhocop::Heading::south}}, params);
  const rhocop::RobotState& last = record.trajectories[0].back();
  const rhocop::WorldPoint where = map.frame->cell_center(last.cell);
  std::cout << "robot 0 starts in cell (" << cell->x << ", " << cell->y << ") and ends at ("
            << where.x << ", " << where.y << ") facing yaw " << map.frame->yaw_of(last.heading)
            << "; coverage " << record.metrics.coverage_ratio << "\n";
  return record.metrics.complete ? EXIT_SUCCESS : EXIT_FAILURE;
}
