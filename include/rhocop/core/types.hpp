#pragma once
/// @file
/// Grid conventions, stated once for the whole library (docs/conventions.md
/// has the figure). They are those of the `rhocop-run/1` record:
///  - a cell is (x, y): x is the column, 0 .. width-1; y is the row,
///    0 .. height-1, row 0 being the first line of a MovingAI map and the
///    first row of a map_server image;
///  - heading N points to y-1, S to y+1, E to x+1, W to x-1;
///  - turning left from N faces W (counter-clockwise seen on the map).

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

namespace rhocop {

/// A 2-D array over the grid, indexed (y, x), stored row by row so that a
/// row of the map is contiguous (grid_map's TypeDefs are the model).
template <typename T>
using GridArray = Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A grid cell: x is the column, y the row (row 0 at the top of the map).
struct Cell {
  int x = 0;
  int y = 0;
  // clang-tidy 14 takes the 0 that a defaulted <=> is compared with for a
  // null pointer.
  // NOLINTNEXTLINE(modernize-use-nullptr)
  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

/// One of the four headings of a robot (the paper's velocity configurations
/// of Section V-B): north is y-1, east x+1, south y+1, west x-1.
enum class Heading : std::uint8_t { north = 0, east = 1, south = 2, west = 3 };

inline constexpr std::array<Heading, 4> kHeadings{Heading::north, Heading::east, Heading::south,
                                                  Heading::west};

/// The unit step (dx, dy) of a heading.
constexpr Cell heading_offset(Heading h) {
  constexpr std::array<Cell, 4> offsets{Cell{0, -1}, Cell{1, 0}, Cell{0, 1}, Cell{-1, 0}};
  return offsets[static_cast<std::size_t>(h)];
}

/// The neighbour of `c` one step along `h`.
constexpr Cell step(Cell c, Heading h) {
  const Cell d = heading_offset(h);
  return {c.x + d.x, c.y + d.y};
}

/// The heading after a 90 degree turn to the left (N -> W -> S -> E -> N).
constexpr Heading turn_left(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 3) % 4);
}

/// The heading after a 90 degree turn to the right (N -> E -> S -> W -> N).
constexpr Heading turn_right(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 1) % 4);
}

/// "N", "E", "S" or "W", as in the run format.
constexpr std::string_view heading_name(Heading h) {
  constexpr std::array<std::string_view, 4> names{"N", "E", "S", "W"};
  return names[static_cast<std::size_t>(h)];
}

/// Parses "N", "E", "S" or "W"; anything else gives std::nullopt.
constexpr std::optional<Heading> parse_heading(std::string_view s) {
  for (Heading h : kHeadings) {
    if (heading_name(h) == s) {
      return h;
    }
  }
  return std::nullopt;
}

/// What a cell of the true workspace is. The values are ordered so that the
/// most restrictive wins a maximum: a coarse cell made of several cells is
/// an obstacle if any is one, else unknown if any is unknown, else free.
enum class CellState : std::uint8_t {
  free = 0,      ///< in F: a robot may stand on it
  unknown = 1,   ///< a map_server cell between the thresholds: not free
  obstacle = 2,  ///< in Omega: blocked
};

/// An axis-aligned rectangle of cells, inclusive at both corners, as the
/// run format's `box: [x0, y0, x1, y1]`.
struct GridRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = -1;
  int y1 = -1;

  [[nodiscard]] constexpr bool empty() const { return x1 < x0 || y1 < y0; }
  [[nodiscard]] constexpr int width() const { return empty() ? 0 : x1 - x0 + 1; }
  [[nodiscard]] constexpr int height() const { return empty() ? 0 : y1 - y0 + 1; }
  [[nodiscard]] constexpr bool contains(Cell c) const {
    return c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1;
  }
  /// The smallest rectangle holding both (an empty one is ignored).
  [[nodiscard]] constexpr GridRect united(const GridRect& o) const {
    if (empty()) {
      return o;
    }
    if (o.empty()) {
      return *this;
    }
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
  }
  /// The part of this rectangle inside `o` (possibly empty).
  [[nodiscard]] constexpr GridRect intersected(const GridRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  friend constexpr bool operator==(const GridRect&, const GridRect&) = default;
};

/// The square of cells within Chebyshev distance `radius` of `c`.
constexpr GridRect square_around(Cell c, int radius) {
  return {c.x - radius, c.y - radius, c.x + radius, c.y + radius};
}

}  // namespace rhocop

template <>
struct std::hash<rhocop::Cell> {
  std::size_t operator()(const rhocop::Cell& c) const noexcept {
    const auto ux = static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x));
    const auto uy = static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y));
    return std::hash<std::uint64_t>{}((ux << 32U) | uy);
  }
};
