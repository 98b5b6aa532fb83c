#include "rhocop/global/utility.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace rhocop {
namespace {

bool visible_free(const GlobalView& view, Cell c) {
  return view.status(c) == CoverageStatus::visible && view.knowledge(c) == Knowledge::free;
}

/// Calls `visit(n)` for each of the 8 neighbours n of `c`, on the map or not.
template <typename Visit>
void for_each_neighbour8(Cell c, const Visit& visit) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx != 0 || dy != 0) {
        visit(Cell{c.x + dx, c.y + dy});
      }
    }
  }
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
      for_each_neighbour8({x, y}, [&](Cell n) {
        if (!view.contains(n)) {
          return;
        }
        switch (view.status(n)) {
          case CoverageStatus::unexplored: ++unexplored; break;
          case CoverageStatus::covered: ++covered; break;
          case CoverageStatus::visible: visible += view.knowledge(n) == Knowledge::free ? 1 : 0;
        }
      });
      u(y, x) =
          weights.unexplored * unexplored + weights.visible * visible + weights.covered * covered;
    }
  }
  return u;
}

int boundary_neighbours(const GlobalView& view, Cell c) noexcept {
  int boundary = 0;
  for_each_neighbour8(c, [&](Cell n) {
    boundary += !view.contains(n) || view.knowledge(n) == Knowledge::obstacle ? 1 : 0;
  });
  return boundary;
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
      // The field is centred on the cell and peaks there, above what a
      // horizon of steps through the field's covered cells collects: the
      // field draws robots into the cell, not round it.
      utility(y, x) = std::max(utility(y, x), strength * (radius + 1));
      const GridRect area =
          square_around({x, y}, radius).intersected({0, 0, view.width() - 1, view.height() - 1});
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

std::vector<std::vector<Cell>> paths_to_nearest_targets(const GlobalView& view, Cell from,
                                                        GuidanceTarget target,
                                                        const GridArray<std::uint8_t>& blocked,
                                                        std::size_t count) {
  const auto is_target = [&](Cell c) {
    return visible_free(view, c) ||
           (target == GuidanceTarget::frontier && view.status(c) == CoverageStatus::unexplored);
  };
  const auto is_blocked = [&](Cell c) { return blocked.size() != 0 && blocked(c.y, c.x) != 0; };
  std::vector<std::vector<Cell>> paths;
  if (count == 0) {
    return paths;
  }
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
      paths.push_back(std::move(path));
      if (paths.size() == count) {
        break;
      }
    }
    if (!view.known_free(c)) {
      continue;  // an unexplored cell is a target, never a way through
    }
    for (Heading h : kHeadings) {
      const Cell n = step(c, h);
      const bool enterable =
          view.known_free(n) || (target == GuidanceTarget::frontier && view.contains(n) &&
                                 view.status(n) == CoverageStatus::unexplored);
      if (enterable && parent(n.y, n.x) == -1 && !is_blocked(n)) {
        parent(n.y, n.x) = c.y * view.width() + c.x;
        todo.push_back(n);
      }
    }
  }
  return paths;
}

std::vector<std::optional<std::vector<Cell>>> assign_guidance(
    const GlobalView& view, std::span<const Cell> positions, std::span<const std::uint8_t> guided,
    GuidanceTarget target, const GridArray<std::uint8_t>& blocked,
    std::span<const std::optional<Cell>> previous, bool exclusive) {
  // Enough candidates per robot that neighbours rarely exhaust each other's.
  constexpr std::size_t kCandidates = 8;
  const std::size_t n = positions.size();
  std::vector<std::optional<std::vector<Cell>>> out(n);
  std::vector<std::vector<std::vector<Cell>>> options(n);
  for (std::size_t r = 0; r < n; ++r) {
    if (guided[r] != 0) {
      options[r] = paths_to_nearest_targets(view, positions[r], target, blocked,
                                            exclusive ? kCandidates : 1);
    }
  }
  if (!exclusive) {
    for (std::size_t r = 0; r < n; ++r) {
      if (!options[r].empty()) {
        out[r] = std::move(options[r].front());
      }
    }
    return out;
  }
  struct Pair {
    double length;
    std::size_t robot;
    std::size_t option;
  };
  std::vector<Pair> pairs;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t k = 0; k < options[r].size(); ++k) {
      const Cell goal = options[r][k].back();
      const bool kept = r < previous.size() && previous[r] == goal;
      pairs.push_back({static_cast<double>(options[r][k].size()) * (kept ? 0.7 : 1.0), r, k});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.length < b.length || (a.length == b.length && a.robot < b.robot);
  });
  GridArray<std::uint8_t> taken = GridArray<std::uint8_t>::Zero(view.height(), view.width());
  for (const Pair& p : pairs) {
    const Cell goal = options[p.robot][p.option].back();
    if (out[p.robot] || taken(goal.y, goal.x) != 0) {
      continue;
    }
    taken(goal.y, goal.x) = 1;
    out[p.robot] = options[p.robot][p.option];
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (!out[r] && !options[r].empty()) {
      out[r] = std::move(options[r].front());
    }
  }
  return out;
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
