#pragma once
/// @file
/// Starts files: where the robots begin, I : R -> W \ Omega_0 of the
/// paper's problem statement (Section II-C).
///
/// One robot a line, `x y [H]` with H one of N, E, S, W; `#` starts a
/// comment that runs to the end of the line; blank lines are ignored.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// One line of a starts file.
struct StartSpec {
  Cell cell;
  std::optional<Heading> heading;  ///< absent when the line gives none
  int line = 0;                    ///< 1-based line in its file, for messages
};

/// Parses the text of a starts file; `source` names it in messages. Throws
/// ParseError naming the line and column of a malformed entry, and when
/// there is no robot or more than limits::kMaxRobots.
[[nodiscard]] std::vector<StartSpec> parse_starts(std::string_view text, const std::string& source);

/// Reads and parses a starts file.
[[nodiscard]] std::vector<StartSpec> load_starts(const std::filesystem::path& path);

/// Checks that the starts are distinct free cells inside `grid`; throws
/// ParseError naming the line of the first that is not.
void check_starts(const std::vector<StartSpec>& starts, const WorkspaceGrid& grid,
                  const std::string& source);

}  // namespace rhocop
