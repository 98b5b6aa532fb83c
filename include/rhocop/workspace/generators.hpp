#pragma once
/// @file
/// Seeded workspace generators for tests and benchmarks. The same
/// parameters give the same grid on every platform (they draw from Rng).

#include <cstdint>

#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// A width x height grid with every cell free.
[[nodiscard]] WorkspaceGrid make_empty_workspace(int width, int height);

struct RandomWorkspaceParams {
  int width = 32;                 ///< cells
  int height = 32;                ///< cells
  double obstacle_density = 0.1;  ///< fraction of cells made obstacles, in [0, 1)
  std::uint64_t seed = 0;
};

/// Exactly round(obstacle_density * width * height) obstacle cells, chosen
/// uniformly (as the MovingAI random-W-H-D maps). Free space may be split.
[[nodiscard]] WorkspaceGrid make_random_workspace(const RandomWorkspaceParams& params);

struct RoomsWorkspaceParams {
  int width = 32;                       ///< cells
  int height = 32;                      ///< cells
  int room_size = 7;                    ///< inner side of a room, cells (>= 1)
  double extra_door_probability = 0.3;  ///< chance of a door in a wall beyond a spanning tree
  std::uint64_t seed = 0;
};

/// Square rooms separated by one-cell walls, joined by one-cell doors along a
/// random spanning tree of the rooms, plus extra doors: every free cell is
/// reachable from every other (as the MovingAI room-W-H-S maps).
[[nodiscard]] WorkspaceGrid make_rooms_workspace(const RoomsWorkspaceParams& params);

struct MazeWorkspaceParams {
  int width = 31;          ///< cells
  int height = 31;         ///< cells
  int corridor_width = 1;  ///< cells (>= 1); walls are one cell thick
  std::uint64_t seed = 0;
};

/// A perfect maze (one path between any two corridors) carved by a
/// depth-first search; cells beyond the last whole corridor are walls.
[[nodiscard]] WorkspaceGrid make_maze_workspace(const MazeWorkspaceParams& params);

}  // namespace rhocop
