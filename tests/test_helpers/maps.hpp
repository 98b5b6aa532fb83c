#pragma once
// Maps the tests share, read once from the project's data folder.

#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/files.hpp"

namespace rhocop::test {

/// MovingAI's room-32-32-4 (data/maps/movingai).
inline const WorkspaceGrid& room_map() {
  static const WorkspaceGrid grid =
      load_workspace(data_file("maps/movingai/room-32-32-4.map")).grid;
  return grid;
}

}  // namespace rhocop::test
