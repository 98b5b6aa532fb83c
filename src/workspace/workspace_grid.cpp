#include "rhocop/workspace/workspace_grid.hpp"

#include <fmt/format.h>

#include <deque>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"

namespace rhocop {

void check_workspace_dimensions(int width, int height) {
  if (width < 1 || height < 1) {
    throw Error(
        fmt::format("workspace of {} x {} cells: both sides must be at least 1", width, height));
  }
  if (width > limits::kMaxMapSide || height > limits::kMaxMapSide) {
    throw LimitError(fmt::format("workspace of {} x {} cells: a side exceeds the limit of {}",
                                 width, height, limits::kMaxMapSide));
  }
  if (std::int64_t{width} * height > limits::kMaxMapCells) {
    throw LimitError(fmt::format("workspace of {} x {} cells exceeds the limit of {} cells", width,
                                 height, limits::kMaxMapCells));
  }
}

WorkspaceGrid::WorkspaceGrid(int width, int height, CellState fill)
    : width_(width), height_(height) {
  check_workspace_dimensions(width, height);
  cells_.setConstant(height, width, static_cast<std::uint8_t>(fill));
}

WorkspaceGrid WorkspaceGrid::from_rows(const std::vector<std::string>& rows) {
  if (rows.empty() || rows.front().empty()) {
    throw Error("workspace rows: at least one non-empty row is needed");
  }
  if (rows.size() > static_cast<std::size_t>(limits::kMaxMapSide) ||
      rows.front().size() > static_cast<std::size_t>(limits::kMaxMapSide)) {
    throw LimitError(
        fmt::format("workspace rows: a side exceeds the limit of {}", limits::kMaxMapSide));
  }
  WorkspaceGrid grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()));
  for (int y = 0; y < grid.height(); ++y) {
    const std::string& row = rows[static_cast<std::size_t>(y)];
    if (row.size() != rows.front().size()) {
      throw Error(fmt::format("workspace rows: row {} has {} cells, row 0 has {}", y, row.size(),
                              rows.front().size()));
    }
    for (int x = 0; x < grid.width(); ++x) {
      switch (row[static_cast<std::size_t>(x)]) {
        case '.': grid.set({x, y}, CellState::free); break;
        case '@': grid.set({x, y}, CellState::obstacle); break;
        case '?': grid.set({x, y}, CellState::unknown); break;
        default:
          throw Error(fmt::format("workspace rows: cell ({}, {}) is '{}', not '.', '@' or '?'", x,
                                  y, row[static_cast<std::size_t>(x)]));
      }
    }
  }
  return grid;
}

void WorkspaceGrid::set(Cell c, CellState s) {
  if (!contains(c)) {
    throw Error(
        fmt::format("cell ({}, {}) is outside the {} x {} workspace", c.x, c.y, width_, height_));
  }
  cells_(c.y, c.x) = static_cast<std::uint8_t>(s);
}

std::int64_t WorkspaceGrid::count(CellState s) const noexcept {
  return (cells_ == static_cast<std::uint8_t>(s)).count();
}

std::optional<std::int32_t> FreeComponents::largest() const {
  std::optional<std::int32_t> best;
  for (std::size_t i = 0; i < size.size(); ++i) {
    if (!best || size[i] > size[static_cast<std::size_t>(*best)]) {
      best = static_cast<std::int32_t>(i);
    }
  }
  return best;
}

FreeComponents free_components(const WorkspaceGrid& grid) {
  FreeComponents out;
  out.label.setConstant(grid.height(), grid.width(), -1);
  std::vector<Cell> stack;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (out.label(y, x) != -1 || !grid.is_free({x, y})) {
        continue;
      }
      const auto id = static_cast<std::int32_t>(out.size.size());
      std::int64_t count = 0;
      out.label(y, x) = id;
      stack.push_back({x, y});
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        ++count;
        for (Heading h : kHeadings) {
          const Cell n = step(c, h);
          if (grid.is_free(n) && out.label(n.y, n.x) == -1) {
            out.label(n.y, n.x) = id;
            stack.push_back(n);
          }
        }
      }
      out.size.push_back(count);
    }
  }
  return out;
}

std::vector<Cell> reachable_free_cells(const WorkspaceGrid& grid, const std::vector<Cell>& seeds,
                                       const std::vector<Cell>& blocked) {
  GridArray<std::uint8_t> seen = GridArray<std::uint8_t>::Zero(grid.height(), grid.width());
  for (const Cell& b : blocked) {
    if (grid.contains(b)) {
      seen(b.y, b.x) = 1;
    }
  }
  std::vector<Cell> out;
  std::deque<Cell> todo;
  for (const Cell& s : seeds) {
    if (grid.is_free(s) && seen(s.y, s.x) == 0) {
      seen(s.y, s.x) = 1;
      todo.push_back(s);
    }
  }
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    out.push_back(c);
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      if (grid.is_free(n) && seen(n.y, n.x) == 0) {
        seen(n.y, n.x) = 1;
        todo.push_back(n);
      }
    }
  }
  return out;
}

WorkspaceSummary summarize(const WorkspaceGrid& grid) {
  WorkspaceSummary s;
  s.width = grid.width();
  s.height = grid.height();
  s.free_cells = grid.count(CellState::free);
  s.obstacle_cells = grid.count(CellState::obstacle);
  s.unknown_cells = grid.count(CellState::unknown);
  const FreeComponents components = free_components(grid);
  if (const auto largest = components.largest()) {
    s.largest_component = components.size[static_cast<std::size_t>(*largest)];
  }
  return s;
}

}  // namespace rhocop
