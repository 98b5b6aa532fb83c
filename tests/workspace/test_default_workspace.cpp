#include <gtest/gtest.h>

#include "rhocop/workspace/default_workspace.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {
namespace {

TEST(DefaultWorkspace, IsOneConnectedFloorWithStructure) {
  const WorkspaceGrid g = default_workspace();
  const WorkspaceSummary s = summarize(g);
  EXPECT_EQ(s.width, 24);
  EXPECT_EQ(s.height, 18);
  EXPECT_EQ(s.free_cells, 262);
  EXPECT_EQ(s.largest_component, s.free_cells);
  EXPECT_EQ(s.unknown_cells, 0);
  // Walls inside the border, not just a box.
  EXPECT_GT(s.obstacle_cells, 2 * (24 + 18));
}

TEST(DefaultWorkspace, TextIsAValidMovingAIMap) {
  EXPECT_EQ(parse_movingai_map(default_workspace_text(), "x"), default_workspace());
}

}  // namespace
}  // namespace rhocop
