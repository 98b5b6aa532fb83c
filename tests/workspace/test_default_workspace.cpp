#include <gtest/gtest.h>

#include <string>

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

// The text is a MovingAI map a user could save and load: its header says
// what the format asks, and the cells it gives are the documented ones
// (not merely what default_workspace() makes of the same text).
TEST(DefaultWorkspace, TextIsAValidMovingAIMap) {
  const std::string text(default_workspace_text());
  EXPECT_EQ(text.rfind("type octile\nheight 18\nwidth 24\nmap\n", 0), 0U) << text.substr(0, 60);
  const WorkspaceGrid parsed = parse_movingai_map(text, "x");
  EXPECT_EQ(parsed.count(CellState::free), 262);
  EXPECT_EQ(parsed, default_workspace());
}

}  // namespace
}  // namespace rhocop
