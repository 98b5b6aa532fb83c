#include <fmt/format.h>

#include <cmath>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {

LoadedWorkspace workspace_from_occupancy_grid(std::span<const std::int8_t> data,
                                              const GridFrame& frame,
                                              const OccupancyThresholds& thresholds,
                                              std::string source) {
  frame.check();
  const double low = thresholds.free_thresh;
  const double high = thresholds.occupied_thresh;
  if (!(std::isfinite(low) && std::isfinite(high) && 0.0 <= low && low <= high && high <= 1.0)) {
    throw Error(
        fmt::format("{}: thresholds need 0 <= free_thresh ({}) <= occupied_thresh ({}) <= 1",
                    source, low, high));
  }
  const auto cells = static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
  if (data.size() != cells) {
    throw Error(fmt::format("{}: {} occupancy values for a {} x {} grid, which has {}", source,
                            data.size(), frame.width, frame.height, cells));
  }
  WorkspaceGrid grid(frame.width, frame.height);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::int8_t value = data[i];  // -1, or 0 to 100
    const auto column = static_cast<int>(i % static_cast<std::size_t>(frame.width));
    const auto row = static_cast<int>(i / static_cast<std::size_t>(frame.width));
    const Cell cell{column, frame.height - 1 - row};  // the buffer's first row is the bottom
    if (value == -1) {
      grid.set(cell, CellState::unknown);
      continue;
    }
    if (value < 0 || value > 100) {
      throw Error(fmt::format(
          "{}: occupancy value {} at index {} (row {} from the bottom, column {}) is not -1 or "
          "0..100",
          source, value, i, row, column));
    }
    const double p = value / 100.0;
    if (p > thresholds.occupied_thresh) {
      grid.set(cell, CellState::obstacle);
    } else if (!(p < thresholds.free_thresh)) {
      grid.set(cell, CellState::unknown);
    }
  }
  return {std::move(grid), std::move(source), frame.resolution, std::nullopt, {}, frame};
}

}  // namespace rhocop
