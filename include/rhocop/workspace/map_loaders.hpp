#pragma once
/// @file
/// Reading workspaces from the two formats robotics people have on disk:
/// MovingAI grid maps and ROS map_server maps (YAML + PGM). Every error is a
/// ParseError naming the file and the line and column or the field.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rhocop/workspace/grid_frame.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// Parses a MovingAI `.map` ("type octile", "height H", "width W", "map",
/// then H rows of W characters). '.', 'G', 'S' are free; '@', 'O', 'T', 'W'
/// obstacles; any other character is an error. `source` names the text in
/// messages.
[[nodiscard]] WorkspaceGrid parse_movingai_map(std::string_view text, const std::string& source);

/// Reads and parses a MovingAI `.map` file.
[[nodiscard]] WorkspaceGrid load_movingai_map(const std::filesystem::path& path);

/// `grid` as MovingAI `.map` text: free cells '.', obstacles '@', and
/// unknown cells 'T' (which the MovingAI reader takes for obstacles).
[[nodiscard]] std::string format_movingai_map(const WorkspaceGrid& grid);

/// How map_server turns a pixel into occupancy. With v the pixel value and
/// maxval the image's maximum, p = (maxval - v) / maxval, or v / maxval when
/// negated; the cell is an obstacle if p > occupied_thresh, free if
/// p < free_thresh, and unknown otherwise.
struct OccupancyThresholds {
  bool negate = false;            ///< map_server `negate`
  double occupied_thresh = 0.65;  ///< map_server `occupied_thresh`
  double free_thresh = 0.196;     ///< map_server `free_thresh`
  /// map_server's `scale` mode: a fully transparent pixel of an image with
  /// an alpha channel is unknown, whatever its colour.
  bool transparent_unknown = false;
};

/// Parses a binary (P5) or plain (P2) PGM image into a grid, image row 0
/// being y 0.
[[nodiscard]] WorkspaceGrid parse_pgm_occupancy(std::string_view bytes, const std::string& source,
                                                const OccupancyThresholds& thresholds);

/// Parses a PNG image (any bit depth, grey or colour, with or without
/// alpha) into a grid as map_server reads one: v is the mean of the red,
/// green and blue values (0..255, the grey value of a grey image), against
/// a maximum of 255; image row 0 is y 0.
[[nodiscard]] WorkspaceGrid parse_png_occupancy(std::string_view bytes, const std::string& source,
                                                const OccupancyThresholds& thresholds);

/// parse_png_occupancy() for bytes that begin with PNG's signature,
/// parse_pgm_occupancy() for the rest: a map_server image.
[[nodiscard]] WorkspaceGrid parse_occupancy_image(std::string_view bytes, const std::string& source,
                                                  const OccupancyThresholds& thresholds);

/// The fields of a map_server YAML file that rhocop uses.
struct RosMapMetadata {
  std::filesystem::path image;     ///< resolved against the YAML's folder
  double resolution = 0.0;         ///< metres per pixel
  std::array<double, 3> origin{};  ///< x, y, yaw of the lower-left pixel
  OccupancyThresholds thresholds;
  std::string mode = "trinary";  ///< "trinary" or "scale"
};

struct RosMap {
  RosMapMetadata metadata;
  WorkspaceGrid grid;
};

/// Parses the text of a map_server YAML file named `source`; a relative
/// `image` is resolved against `folder`. Throws ParseError naming the field.
[[nodiscard]] RosMapMetadata parse_ros_map_yaml(std::string_view text, const std::string& source,
                                                const std::filesystem::path& folder);

/// Reads a map_server YAML file and its PGM image. Mode "trinary" and
/// "scale" classify alike (scale's graded values between the thresholds are
/// unknown cells here); "raw" is refused.
[[nodiscard]] RosMap load_ros_map(const std::filesystem::path& yaml_path);

/// k = round(cell_size / resolution), the side of a coarse cell in pixels.
/// Throws Error when the sizes are not positive or k < 1.
[[nodiscard]] int coarsening_factor(double cell_size_m, double resolution_m);

/// How coarsen() decides a coarse cell from its k x k pixels, as a costmap
/// user sets it. The defaults are the paper's rule (Section II-A: a partly
/// occupied cell is occupied), which one grey pixel turns into a wall: on
/// turtlebot3_world at 1 m it leaves no free cell at all.
struct CoarseningPolicy {
  /// A coarse cell is free when at most this fraction of its pixels are
  /// not free; otherwise an obstacle when its obstacle pixels alone exceed
  /// the fraction, else unknown. 0: any pixel that is not free counts.
  double occupied_fraction = 0.0;
  /// What an unknown pixel counts as: unknown (the default), free (as a
  /// costmap that does not track unknown space) or obstacle.
  CellState unknown_as = CellState::unknown;

  /// Throws Error unless 0 <= occupied_fraction < 1.
  void check() const;
  [[nodiscard]] bool is_default() const noexcept {
    return occupied_fraction == 0.0 && unknown_as == CellState::unknown;
  }
};

/// A grid of floor(width / k) x floor(height / k) cells, each made of k x k
/// cells of `grid` (edge cells that do not fill a coarse cell are dropped),
/// decided by `policy`.
[[nodiscard]] WorkspaceGrid coarsen(const WorkspaceGrid& grid, int k,
                                    const CoarseningPolicy& policy = {});

/// A workspace read from disk, with what is known of its scale.
struct LoadedWorkspace {
  WorkspaceGrid grid;
  std::string source;                 ///< the path as given
  std::optional<double> cell_size_m;  ///< metres per cell, when the format says
  /// The cell size it was coarsened to, and how (absent: as read).
  std::optional<double> coarsened_to_m;
  CoarseningPolicy coarsening;
  /// Where the grid lies in the world, when the source says (a ROS map,
  /// coarsened with it; an occupancy buffer): grid_frame.hpp.
  std::optional<GridFrame> frame;
};

/// The frame of a map_server map as loaded (its YAML's resolution and
/// origin, the image's size).
[[nodiscard]] GridFrame frame_of(const RosMap& map);

/// A workspace from an occupancy buffer in nav_msgs/OccupancyGrid's
/// convention: `data` row-major from the cell at the frame's origin (so its
/// first row is the bottom of the map, rhocop's row height - 1), each
/// value -1 (unknown) or an occupancy probability 0..100; with p = value /
/// 100, a cell is an obstacle if p > occupied_thresh, free if p <
/// free_thresh, unknown otherwise (map_server's rule; `negate` is ignored).
/// The workspace carries the frame (and its resolution as cell_size_m). Throws Error when `data`
/// does not hold width x height values, naming the first value outside -1..100 by its index, and
/// for a bad frame.
[[nodiscard]] LoadedWorkspace workspace_from_occupancy_grid(
    std::span<const std::int8_t> data, const GridFrame& frame,
    const OccupancyThresholds& thresholds = {}, std::string source = "occupancy grid");

/// Loads `path` by its extension: `.map` as MovingAI, `.yaml`/`.yml` as a
/// map_server map. With `cell_size_m`, a ROS map is coarsened to cells of
/// that size; a MovingAI map has no resolution and refuses it.
[[nodiscard]] LoadedWorkspace load_workspace(const std::filesystem::path& path,
                                             std::optional<double> cell_size_m = std::nullopt,
                                             const CoarseningPolicy& policy = {});

}  // namespace rhocop
