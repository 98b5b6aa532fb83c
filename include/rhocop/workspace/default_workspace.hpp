#pragma once
/// @file
/// The workspace rhocop uses when it is given no map.

#include <string_view>

#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// The embedded default workspace in MovingAI text: a 24 x 18 floor of six
/// rooms off a corridor, with pillars and doorways, all 262 free cells
/// 4-connected. Small enough for a mission in seconds, varied enough to need
/// exploration.
[[nodiscard]] std::string_view default_workspace_text() noexcept;

/// The name of the default workspace in messages and run records.
inline constexpr std::string_view kDefaultWorkspaceName = "<default>";

/// The default workspace as a grid.
[[nodiscard]] WorkspaceGrid default_workspace();

}  // namespace rhocop
