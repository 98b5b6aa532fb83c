#include "global/work_in_reach.hpp"

#include <algorithm>
#include <deque>
#include <vector>

namespace rhocop {

namespace {

/// Cells worth reaching: visible free cells and known-free cells next to
/// unexplored ones, the frontier of the exploration.
bool worth_reaching(const GlobalView& view, Cell c) {
  if (!view.known_free(c)) {
    return false;
  }
  if (view.status(c) == CoverageStatus::visible) {
    return true;
  }
  for (Heading h : kHeadings) {
    const Cell n = step(c, h);
    if (view.contains(n) && view.status(n) == CoverageStatus::unexplored) {
      return true;
    }
  }
  return false;
}

/// Every cell worth reaching, row by row.
std::vector<Cell> cells_worth_reaching(const GlobalView& view) {
  std::vector<Cell> cells;
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      if (worth_reaching(view, {x, y})) {
        cells.push_back({x, y});
      }
    }
  }
  return cells;
}

}  // namespace

std::int64_t distance_to_work(const GlobalView& view, std::span<const Cell> robots,
                              const GridArray<std::uint8_t>& blocked) {
  GridArray<std::int32_t> steps =
      GridArray<std::int32_t>::Constant(view.height(), view.width(), -1);
  const std::vector<Cell> work = cells_worth_reaching(view);
  for (const Cell& c : work) {
    steps(c.y, c.x) = 0;
  }
  std::deque<Cell> todo(work.begin(), work.end());
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      if (view.known_free(n) && blocked(n.y, n.x) == 0 && steps(n.y, n.x) < 0) {
        steps(n.y, n.x) = steps(c.y, c.x) + 1;
        todo.push_back(n);
      }
    }
  }
  std::int64_t total = 0;
  for (const Cell& r : robots) {
    total += std::max(steps(r.y, r.x), 0);
  }
  return total;
}

std::int64_t reachable_worth(const GlobalView& view, std::span<const Cell> sources,
                             const GridArray<std::uint8_t>& blocked) {
  GridArray<std::uint8_t> seen = blocked;
  std::deque<Cell> todo;
  for (const Cell& s : sources) {
    if (seen(s.y, s.x) == 0) {
      seen(s.y, s.x) = 1;
      todo.push_back(s);
    }
  }
  std::int64_t count = 0;
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    count += worth_reaching(view, c) ? 1 : 0;
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      if (view.known_free(n) && seen(n.y, n.x) == 0) {
        seen(n.y, n.x) = 1;
        todo.push_back(n);
      }
    }
  }
  return count;
}

}  // namespace rhocop
