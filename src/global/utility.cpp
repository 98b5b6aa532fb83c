#include "rhocop/global/utility.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace rhocop {
namespace {

bool visible_free(const GlobalView& view, Cell c) {
  return view.status(c) == CoverageStatus::visible && view.knowledge(c) == Knowledge::free;
}

}  // namespace

GridArray<double> cell_utilities(const GlobalView& view, const UtilityWeights& weights) {
  GridArray<double> u = GridArray<double>::Zero(view.height(), view.width());
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      if (!visible_free(view, {x, y})) {
        continue;
      }
      int unexplored = 0;
      int visible = 0;
      int covered = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{x + dx, y + dy};
          if ((dx == 0 && dy == 0) || !view.contains(n)) {
            continue;
          }
          switch (view.status(n)) {
            case CoverageStatus::unexplored: ++unexplored; break;
            case CoverageStatus::covered: ++covered; break;
            case CoverageStatus::visible: visible += view.knowledge(n) == Knowledge::free ? 1 : 0;
          }
        }
      }
      u(y, x) = weights.unexplored * unexplored + weights.visible * visible +
                weights.covered * covered;
    }
  }
  return u;
}

bool is_isolated(const GlobalView& view, Cell c) noexcept {
  if (!visible_free(view, c)) {
    return false;
  }
  for (Heading h : kHeadings) {
    const Cell n = step(c, h);
    if (view.known_free(n) && view.status(n) != CoverageStatus::covered) {
      return false;
    }
  }
  return true;
}

bool is_surrounded(const GlobalView& view, Cell robot) noexcept {
  for (Heading h : kHeadings) {
    const Cell n = step(robot, h);
    if (view.known_free(n) && view.status(n) != CoverageStatus::covered) {
      return false;
    }
  }
  return true;
}

void add_isolated_cell_fields(const GlobalView& view, GridArray<double>& utility, int radius,
                              double strength) {
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      if (!is_isolated(view, {x, y})) {
        continue;
      }
      const GridRect area = square_around({x, y}, radius).intersected(
          {0, 0, view.width() - 1, view.height() - 1});
      for (int wy = area.y0; wy <= area.y1; ++wy) {
        for (int wx = area.x0; wx <= area.x1; ++wx) {
          const double d = std::hypot(wx - x, wy - y);
          if (d <= radius && view.status({wx, wy}) == CoverageStatus::covered) {
            utility(wy, wx) = std::max(utility(wy, wx), strength * (1.0 - d / (radius + 1)));
          }
        }
      }
    }
  }
}

std::optional<std::vector<Cell>> path_to_nearest_target(const GlobalView& view, Cell from,
                                                        GuidanceTarget target,
                                                        const GridArray<std::uint8_t>& blocked,
                                                        const GridArray<std::uint8_t>& claimed) {
  const auto marked = [](const GridArray<std::uint8_t>& mask, Cell c) {
    return mask.size() != 0 && mask(c.y, c.x) != 0;
  };
  const auto is_target = [&](Cell c) {
    if (marked(claimed, c)) {
      return false;
    }
    return visible_free(view, c) ||
           (target == GuidanceTarget::frontier && view.status(c) == CoverageStatus::unexplored);
  };
  GridArray<std::int32_t> parent =
      GridArray<std::int32_t>::Constant(view.height(), view.width(), -1);
  std::deque<Cell> todo{from};
  parent(from.y, from.x) = from.y * view.width() + from.x;
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    if (c != from && is_target(c)) {
      std::vector<Cell> path;
      for (Cell p = c; p != from;) {
        path.push_back(p);
        const std::int32_t up = parent(p.y, p.x);
        p = {up % view.width(), up / view.width()};
      }
      std::reverse(path.begin(), path.end());
      return path;
    }
    if (!view.known_free(c)) {
      continue;  // an unexplored cell is a target, never a way through
    }
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      const bool enterable =
          view.known_free(n) || (target == GuidanceTarget::frontier && view.contains(n) &&
                                 view.status(n) == CoverageStatus::unexplored);
      if (enterable && parent(n.y, n.x) == -1 && !marked(blocked, n)) {
        parent(n.y, n.x) = c.y * view.width() + c.x;
        todo.push_back(n);
      }
    }
  }
  return std::nullopt;
}

void add_path_field(const GlobalView& view, GridArray<double>& utility, std::span<const Cell> path,
                    int horizon, double strength) {
  int k = 0;
  for (const Cell& c : path) {
    if (k == horizon) {
      break;
    }
    if (view.status(c) != CoverageStatus::covered) {
      continue;
    }
    ++k;
    utility(c.y, c.x) =
        std::max(utility(c.y, c.x), strength * (1.0 + static_cast<double>(k) / horizon));
  }
}

}  // namespace rhocop
