#include "rhocop/workspace/default_workspace.hpp"

#include <string>

#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {

std::string_view default_workspace_text() noexcept {
  return R"(type octile
height 18
width 24
map
@@@@@@@@@@@@@@@@@@@@@@@@
@......@........@......@
@......@........@......@
@..@@..@..@@@@..@..@@..@
@..@@..@........@..@@..@
@...............@......@
@@@.@@@@@@..@@@@@@@.@@@@
@......................@
@..@@.......@@.........@
@@@@@..@@@@@@@@..@@@@@@@
@.......@......@.......@
@.......@......@.......@
@..@....@..@@..@...@...@
@..@.......@@......@...@
@..@@@..@......@..@@@..@
@.......@@@..@@@.......@
@.......@..............@
@@@@@@@@@@@@@@@@@@@@@@@@
)";
}

WorkspaceGrid default_workspace() {
  return parse_movingai_map(default_workspace_text(), std::string(kDefaultWorkspaceName));
}

}  // namespace rhocop
