#pragma once
/// @file
/// The true workspace W of Section II-A: a width x height occupancy grid.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rhocop/core/types.hpp"

namespace rhocop {

/// Throws Error when a side is < 1 and LimitError beyond
/// limits::kMaxMapSide or limits::kMaxMapCells.
void check_workspace_dimensions(int width, int height);

/// The ground truth of a workspace: for every cell, whether it is free
/// (in F), an obstacle (in Omega) or unknown (a map_server cell between its
/// thresholds, which no robot may enter). The planner never reads it; the
/// simulated sensor does.
class WorkspaceGrid {
 public:
  /// A width x height grid, every cell `fill`; the dimensions are checked
  /// by check_workspace_dimensions().
  WorkspaceGrid(int width, int height, CellState fill = CellState::free);

  /// Builds a grid from rows of characters, '.' free, '@' obstacle and '?'
  /// unknown; all rows must have one length. Meant for tests and examples.
  static WorkspaceGrid from_rows(const std::vector<std::string>& rows);

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] std::int64_t cell_count() const noexcept { return std::int64_t{width_} * height_; }
  /// The whole map as a rectangle: [0, 0, width-1, height-1].
  [[nodiscard]] GridRect bounds() const noexcept { return {0, 0, width_ - 1, height_ - 1}; }

  [[nodiscard]] bool contains(Cell c) const noexcept {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  /// The state of `c`, or std::nullopt outside the map.
  [[nodiscard]] std::optional<CellState> state(Cell c) const noexcept {
    if (!contains(c)) {
      return std::nullopt;
    }
    return static_cast<CellState>(cells_(c.y, c.x));
  }
  /// True when `c` is inside the map and free.
  [[nodiscard]] bool is_free(Cell c) const noexcept { return state(c) == CellState::free; }
  /// Sets the state of `c`; throws Error outside the map.
  void set(Cell c, CellState s);

  /// Number of cells in state `s`.
  [[nodiscard]] std::int64_t count(CellState s) const noexcept;

  /// The raw states, indexed (y, x), values of CellState.
  [[nodiscard]] const GridArray<std::uint8_t>& raw() const noexcept { return cells_; }

  friend bool operator==(const WorkspaceGrid& a, const WorkspaceGrid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && (a.cells_ == b.cells_).all();
  }

 private:
  int width_;
  int height_;
  GridArray<std::uint8_t> cells_;
};

/// Labels of the 4-connected regions of free cells.
struct FreeComponents {
  GridArray<std::int32_t> label;   ///< (y, x): component index, or -1 if not free
  std::vector<std::int64_t> size;  ///< cells per component, by index
  /// Index of the largest component (the first of equal size), if any.
  [[nodiscard]] std::optional<std::int32_t> largest() const;
};

/// The 4-connected components of the free cells of `grid`.
[[nodiscard]] FreeComponents free_components(const WorkspaceGrid& grid);

/// The free cells 4-connected to any of `seeds` through free cells, not
/// passing any cell of `blocked`; seeds that are not free are ignored.
[[nodiscard]] std::vector<Cell> reachable_free_cells(const WorkspaceGrid& grid,
                                                     const std::vector<Cell>& seeds,
                                                     const std::vector<Cell>& blocked = {});

/// The counts `rhocop info` reports.
struct WorkspaceSummary {
  int width = 0;
  int height = 0;
  std::int64_t free_cells = 0;
  std::int64_t obstacle_cells = 0;
  std::int64_t unknown_cells = 0;
  std::int64_t largest_component = 0;  ///< free cells in the largest 4-connected free region
};

[[nodiscard]] WorkspaceSummary summarize(const WorkspaceGrid& grid);

}  // namespace rhocop
