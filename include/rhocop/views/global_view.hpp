#pragma once
/// @file
/// The global view W_G = <C_G, V_G, U_G> the global planner builds from the
/// robots' local views (Eq. 7).

#include <cstdint>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/views/cell_knowledge.hpp"
#include "rhocop/views/local_view.hpp"
#include "rhocop/views/occupancy_belief.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// The global planner's knowledge of the whole workspace. Merging is a
/// union of facts per cell, so it does not depend on the order of the local
/// views and merging one twice changes nothing.
class GlobalView {
 public:
  /// Nothing known: every cell unexplored. Throws Error on bad dimensions.
  GlobalView(int width, int height);

  /// Full observability (the IDEAL and TOTAL modes): every free cell of
  /// `truth` visible and known free, every other cell known an obstacle.
  [[nodiscard]] static GlobalView fully_observed(const WorkspaceGrid& truth);

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }

  /// Eq. 7: C_G gains the local covered cells; V_G gains the local visible
  /// cells, less C_G; U_G is the rest. Throws Error when the view is of a
  /// workspace of another size.
  void merge(const LocalView& local);
  /// Merges every view of `locals`.
  void merge(std::span<const LocalView> locals);

  /// Revises what is believed of `c`'s occupancy, replacing every report
  /// merged so far: `free` or `obstacle` as observed (an obstacle even if
  /// covered: a person standing where a robot has been), `unknown` forgets
  /// the reports (unexplored again unless covered). Whether the cell is
  /// covered does not change. Views merged later add their facts as usual
  /// but cannot undo a revision to an obstacle; only revising the cell
  /// again can. Throws Error outside the map.
  void revise(Cell c, Knowledge k);
  /// Revises every cell of `area` (clipped to the map) to what `belief`
  /// knows of it: `revise(belief, belief.take_changed())` after fusing a
  /// scan. Throws Error for a belief of another size.
  void revise(const OccupancyBelief& belief, const GridRect& area);

  [[nodiscard]] bool contains(Cell c) const noexcept {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  /// The facts (cell_flags) of `c`; 0 outside the map.
  [[nodiscard]] std::uint8_t flags(Cell c) const noexcept {
    return contains(c) ? flags_(c.y, c.x) : std::uint8_t{0};
  }
  [[nodiscard]] CoverageStatus status(Cell c) const noexcept {
    return cell_flags::status(flags(c));
  }
  [[nodiscard]] Knowledge knowledge(Cell c) const noexcept {
    return cell_flags::knowledge(flags(c));
  }
  /// True when `c` is inside the map and known to be free.
  [[nodiscard]] bool known_free(Cell c) const noexcept { return knowledge(c) == Knowledge::free; }

  /// |C_G|, |V_G| or |U_G|.
  [[nodiscard]] std::int64_t count(CoverageStatus s) const noexcept;

  /// The facts of every cell, indexed (y, x).
  [[nodiscard]] const GridArray<std::uint8_t>& raw() const noexcept { return flags_; }

  friend bool operator==(const GlobalView& a, const GlobalView& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && (a.flags_ == b.flags_).all();
  }

 private:
  int width_;
  int height_;
  GridArray<std::uint8_t> flags_;
};

}  // namespace rhocop
