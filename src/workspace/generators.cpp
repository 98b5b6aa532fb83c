#include "rhocop/workspace/generators.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"

#include "core/disjoint_sets.hpp"

namespace rhocop {

WorkspaceGrid make_empty_workspace(int width, int height) {
  return WorkspaceGrid(width, height);
}

WorkspaceGrid make_random_workspace(const RandomWorkspaceParams& params) {
  if (!(params.obstacle_density >= 0.0 && params.obstacle_density < 1.0)) {
    throw Error(fmt::format("obstacle density {}: must be in [0, 1)", params.obstacle_density));
  }
  WorkspaceGrid grid(params.width, params.height);
  const std::int64_t cells = grid.cell_count();
  const auto obstacles =
      static_cast<std::int64_t>(std::llround(params.obstacle_density * static_cast<double>(cells)));
  std::vector<std::int64_t> order(static_cast<std::size_t>(cells));
  std::iota(order.begin(), order.end(), 0);
  Rng rng(params.seed);
  // A partial Fisher-Yates shuffle picks the obstacle cells.
  for (std::int64_t i = 0; i < obstacles; ++i) {
    const auto j = i + static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(cells - i)));
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
    const std::int64_t c = order[static_cast<std::size_t>(i)];
    grid.set({static_cast<int>(c % params.width), static_cast<int>(c / params.width)},
             CellState::obstacle);
  }
  return grid;
}

WorkspaceGrid make_rooms_workspace(const RoomsWorkspaceParams& params) {
  if (params.room_size < 1) {
    throw Error(fmt::format("room size {}: must be at least 1", params.room_size));
  }
  if (!(params.extra_door_probability >= 0.0 && params.extra_door_probability <= 1.0)) {
    throw Error(
        fmt::format("extra door probability {}: must be in [0, 1]", params.extra_door_probability));
  }
  WorkspaceGrid grid(params.width, params.height);
  const int pitch = params.room_size + 1;  // a room and the wall after it
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (x % pitch == params.room_size || y % pitch == params.room_size) {
        grid.set({x, y}, CellState::obstacle);
      }
    }
  }
  const int rooms_x = (grid.width() + pitch - 1) / pitch;
  const int rooms_y = (grid.height() + pitch - 1) / pitch;
  // A wall between two rooms: the room on its left/top, and its direction.
  struct Wall {
    int rx;
    int ry;
    bool vertical;  // between (rx, ry) and (rx + 1, ry)
  };
  std::vector<Wall> walls;
  for (int ry = 0; ry < rooms_y; ++ry) {
    for (int rx = 0; rx < rooms_x; ++rx) {
      if (rx + 1 < rooms_x) {
        walls.push_back({rx, ry, true});
      }
      if (ry + 1 < rooms_y) {
        walls.push_back({rx, ry, false});
      }
    }
  }
  Rng rng(params.seed);
  rng.shuffle(std::span<Wall>(walls));
  detail::DisjointSets rooms(static_cast<std::size_t>(rooms_x * rooms_y));
  for (const Wall& w : walls) {
    const std::size_t a = static_cast<std::size_t>(w.ry) * static_cast<std::size_t>(rooms_x) +
                          static_cast<std::size_t>(w.rx);
    const auto b = w.vertical ? a + 1 : a + static_cast<std::size_t>(rooms_x);
    const bool joins = rooms.unite(a, b);
    if (!joins && !rng.bernoulli(params.extra_door_probability)) {
      continue;
    }
    // The door is one cell of the wall along the smaller room's side.
    if (w.vertical) {
      const int x = w.rx * pitch + params.room_size;
      const int y0 = w.ry * pitch;
      const int span = std::min(params.room_size, grid.height() - y0);
      grid.set({x, y0 + static_cast<int>(rng.below(static_cast<std::uint64_t>(span)))},
               CellState::free);
    } else {
      const int y = w.ry * pitch + params.room_size;
      const int x0 = w.rx * pitch;
      const int span = std::min(params.room_size, grid.width() - x0);
      grid.set({x0 + static_cast<int>(rng.below(static_cast<std::uint64_t>(span))), y},
               CellState::free);
    }
  }
  return grid;
}

WorkspaceGrid make_maze_workspace(const MazeWorkspaceParams& params) {
  if (params.corridor_width < 1) {
    throw Error(fmt::format("corridor width {}: must be at least 1", params.corridor_width));
  }
  WorkspaceGrid grid(params.width, params.height, CellState::obstacle);
  const int pitch = params.corridor_width + 1;
  const int cells_x = (grid.width() + 1) / pitch;
  const int cells_y = (grid.height() + 1) / pitch;
  if (cells_x < 1 || cells_y < 1) {
    throw Error(fmt::format("a {} x {} maze cannot hold a corridor {} cells wide", params.width,
                            params.height, params.corridor_width));
  }
  const auto carve = [&](int x0, int y0, int w, int h) {
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) {
        grid.set({x, y}, CellState::free);
      }
    }
  };
  const int cw = params.corridor_width;
  std::vector<std::uint8_t> visited(
      static_cast<std::size_t>(cells_x) * static_cast<std::size_t>(cells_y), 0);
  const auto index = [cells_x](Cell c) {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(cells_x) +
           static_cast<std::size_t>(c.x);
  };
  std::vector<Cell> stack{{0, 0}};
  visited[0] = 1;
  carve(0, 0, cw, cw);
  Rng rng(params.seed);
  while (!stack.empty()) {
    const Cell c = stack.back();
    std::array<Heading, 4> options{};
    std::size_t count = 0;
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      if (n.x >= 0 && n.y >= 0 && n.x < cells_x && n.y < cells_y && visited[index(n)] == 0) {
        options[count++] = h;
      }
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const Heading h = options[static_cast<std::size_t>(rng.below(count))];
    const Cell n = step(c, h);
    visited[index(n)] = 1;
    carve(n.x * pitch, n.y * pitch, cw, cw);
    // The wall between c and n.
    const Cell wall_at{std::min(c.x, n.x) * pitch + (c.x != n.x ? cw : 0),
                       std::min(c.y, n.y) * pitch + (c.y != n.y ? cw : 0)};
    carve(wall_at.x, wall_at.y, c.x != n.x ? 1 : cw, c.y != n.y ? 1 : cw);
    stack.push_back(n);
  }
  return grid;
}

}  // namespace rhocop
