#pragma once
/// @file
/// Where a grid lies in the world: the frame of nav_msgs/MapMetaData and a
/// map_server YAML (resolution, and the pose of the grid's lower-left
/// corner), world <-> cell, and headings as yaw angles. rhocop's rows run
/// down the page (docs/conventions.md), the world's y axis up it: row 0 is
/// the top of the map, as in a map_server image.

#include <optional>

#include "rhocop/core/types.hpp"

namespace rhocop {

/// A point in the world (the map frame of ROS), metres.
struct WorldPoint {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const WorldPoint&, const WorldPoint&) = default;
};

/// A width x height grid placed in the world.
struct GridFrame {
  int width = 1;
  int height = 1;
  double resolution = 1.0;  ///< metres per cell side
  /// The world pose of the grid's lower-left corner (the outer corner of
  /// cell (0, height - 1)) and the grid's rotation about it, counter-
  /// clockwise: map_server's `origin: [x, y, yaw]`.
  WorldPoint origin;
  double origin_yaw = 0.0;

  /// Throws Error unless the sides are positive (and within the map
  /// limits), the resolution positive and every number finite.
  void check() const;

  /// The world position of the centre of `c` (any cell, inside or not).
  [[nodiscard]] WorldPoint cell_center(Cell c) const noexcept;
  /// The cell holding `p`, or std::nullopt outside the grid. A point on a
  /// shared edge belongs to the cell whose lower or left edge it is on.
  [[nodiscard]] std::optional<Cell> cell_at(WorldPoint p) const noexcept;

  /// The world yaw (radians, counterclockwise from the world's x axis) a
  /// heading faces: E along the grid's +x, N up the map (rhocop's y - 1),
  /// so with no rotation E = 0, N = pi/2, W = pi, S = -pi/2.
  [[nodiscard]] double yaw_of(Heading h) const noexcept;
  /// The heading nearest to world yaw `yaw` (ties go to the earlier of
  /// N, E, S, W).
  [[nodiscard]] Heading heading_of(double yaw) const noexcept;

  /// The frame of coarsen(grid, k): cells k times larger, the ragged edge
  /// (the right columns and the bottom rows) dropped, so the lower-left
  /// corner moves up by the rows dropped. Throws Error unless 1 <= k and a
  /// coarse cell fits.
  [[nodiscard]] GridFrame coarsened(int k) const;

  friend bool operator==(const GridFrame&, const GridFrame&) = default;
};

}  // namespace rhocop
