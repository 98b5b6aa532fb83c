#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {

int coarsening_factor(double cell_size_m, double resolution_m) {
  if (!std::isfinite(cell_size_m) || cell_size_m <= 0.0) {
    throw Error(fmt::format("cell size {} m: must be a positive number of metres", cell_size_m));
  }
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    throw Error(fmt::format("map resolution {} m: must be positive", resolution_m));
  }
  const double k = std::round(cell_size_m / resolution_m);
  if (k < 1.0) {
    throw Error(fmt::format("cell size {} m is less than half the map resolution {} m", cell_size_m,
                            resolution_m));
  }
  if (k > 1e9) {
    throw Error(fmt::format("cell size {} m is larger than any map at resolution {} m", cell_size_m,
                            resolution_m));
  }
  return static_cast<int>(k);
}

void CoarseningPolicy::check() const {
  if (!(occupied_fraction >= 0.0 && occupied_fraction < 1.0)) {
    throw Error(
        fmt::format("occupied fraction {}: must be at least 0 and below 1", occupied_fraction));
  }
  if (unknown_as != CellState::free && unknown_as != CellState::unknown &&
      unknown_as != CellState::obstacle) {
    throw Error("unknown pixels must count as free, unknown or obstacle");
  }
}

WorkspaceGrid coarsen(const WorkspaceGrid& grid, int k, const CoarseningPolicy& policy) {
  if (k < 1) {
    throw Error(fmt::format("coarsening factor {}: must be at least 1", k));
  }
  policy.check();
  const int width = grid.width() / k;
  const int height = grid.height() / k;
  if (width < 1 || height < 1) {
    throw Error(fmt::format("cells of {} x {} pixels do not fit in the {} x {} map", k, k,
                            grid.width(), grid.height()));
  }
  WorkspaceGrid out(width, height);
  const double allowed = policy.occupied_fraction * static_cast<double>(k) * k;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::int64_t obstacles = 0;
      std::int64_t unknowns = 0;
      for (int py = y * k; py < (y + 1) * k; ++py) {
        for (int px = x * k; px < (x + 1) * k; ++px) {
          CellState pixel = *grid.state({px, py});
          pixel = pixel == CellState::unknown ? policy.unknown_as : pixel;
          obstacles += pixel == CellState::obstacle ? 1 : 0;
          unknowns += pixel == CellState::unknown ? 1 : 0;
        }
      }
      const auto not_free = static_cast<double>(obstacles + unknowns);
      const CellState cell = not_free <= allowed                        ? CellState::free
                             : static_cast<double>(obstacles) > allowed ? CellState::obstacle
                                                                        : CellState::unknown;
      out.set({x, y}, cell);
    }
  }
  return out;
}

LoadedWorkspace load_workspace(const std::filesystem::path& path, std::optional<double> cell_size_m,
                               const CoarseningPolicy& policy) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".map") {
    if (cell_size_m) {
      throw Error(
          fmt::format("{}: a cell size applies only to a ROS map (YAML), whose resolution is known",
                      path.string()));
    }
    return {load_movingai_map(path), path.string(), std::nullopt, std::nullopt, {}, std::nullopt};
  }
  if (ext == ".yaml" || ext == ".yml") {
    RosMap ros = load_ros_map(path);
    const GridFrame frame = frame_of(ros);
    if (!cell_size_m) {
      return {std::move(ros.grid), path.string(), ros.metadata.resolution, std::nullopt, {}, frame};
    }
    const int k = coarsening_factor(*cell_size_m, ros.metadata.resolution);
    return {coarsen(ros.grid, k, policy),
            path.string(),
            ros.metadata.resolution * k,
            *cell_size_m,
            policy,
            frame.coarsened(k)};
  }
  throw Error(
      fmt::format("{}: unknown map format: expected .map (MovingAI) or .yaml (ROS "
                  "map_server)",
                  path.string()));
}

}  // namespace rhocop
