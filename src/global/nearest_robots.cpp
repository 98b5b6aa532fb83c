#include "global/nearest_robots.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "rhocop/global/work_shares.hpp"

namespace rhocop {

StepsWithin::StepsWithin(const GridArray<std::uint8_t>& passable, MotionModelKind motion,
                         const RobotState& from, int depth)
    : window_(GridRect{from.cell.x - depth, from.cell.y - depth, from.cell.x + depth,
                       from.cell.y + depth}
                  .intersected({0, 0, static_cast<int>(passable.cols()) - 1,
                                static_cast<int>(passable.rows()) - 1})),
      steps_(GridArray<std::int32_t>::Constant(window_.height(), window_.width(), kBeyondDepth)) {
  const bool turtlebot = motion == MotionModelKind::turtlebot;
  const std::size_t headings = turtlebot ? 4 : 1;
  // The window with a border of closed cells, so that a step adds an
  // offset with no bounds to check: window cell (x, y) is padded cell
  // (y - y0 + 1) * stride + x - x0 + 1, and a state is cell * headings + h.
  const auto stride = static_cast<std::size_t>(window_.width()) + 2;
  const std::size_t cells = stride * (static_cast<std::size_t>(window_.height()) + 2);
  const auto padded = [&](int x, int y) {
    return static_cast<std::size_t>(y - window_.y0 + 1) * stride +
           static_cast<std::size_t>(x - window_.x0 + 1);
  };
  std::vector<std::uint8_t> open(cells, 0);
  for (int y = window_.y0; y <= window_.y1; ++y) {
    for (int x = window_.x0; x <= window_.x1; ++x) {
      open[padded(x, y)] = passable(y, x);
    }
  }
  const std::array<std::ptrdiff_t, 4> ahead{-static_cast<std::ptrdiff_t>(stride), 1,
                                            static_cast<std::ptrdiff_t>(stride), -1};
  std::vector<std::uint8_t> seen(cells * headings, 0);
  std::vector<std::int32_t> cell_steps(cells, kBeyondDepth);
  const std::size_t start = padded(from.cell.x, from.cell.y);
  std::vector<std::size_t> layer{start * headings +
                                 (turtlebot ? static_cast<std::size_t>(from.heading) : 0)};
  std::vector<std::size_t> next;
  seen[layer.front()] = 1;
  cell_steps[start] = 0;
  for (std::int32_t d = 1; d <= depth && !layer.empty(); ++d) {
    next.clear();
    const auto visit = [&](std::size_t cell, std::size_t h) {
      const std::size_t state = cell * headings + h;
      if (open[cell] == 0 || seen[state] != 0) {
        return;
      }
      seen[state] = 1;
      cell_steps[cell] = std::min(cell_steps[cell], d);
      next.push_back(state);
    };
    for (const std::size_t state : layer) {
      const std::size_t cell = state / headings;
      if (!turtlebot) {
        for (const std::ptrdiff_t off : ahead) {
          visit(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + off), 0);
        }
        continue;
      }
      const std::size_t h = state % headings;
      visit(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + ahead[h]), h);
      visit(cell, (h + 1) % 4);
      visit(cell, (h + 3) % 4);
    }
    layer.swap(next);
  }
  for (int y = window_.y0; y <= window_.y1; ++y) {
    for (int x = window_.x0; x <= window_.x1; ++x) {
      steps_(y - window_.y0, x - window_.x0) = cell_steps[padded(x, y)];
    }
  }
}

NearestRobots::NearestRobots(const GlobalView& view, std::span<const RobotState> states,
                             std::span<const std::uint8_t> operational,
                             const GridArray<std::uint8_t>& blocked,
                             std::span<const MotionModelKind> motions, int depth)
    : nearest_(GridArray<std::int32_t>::Constant(view.height(), view.width(), kBeyondDepth)),
      nearest_robot_(GridArray<std::int32_t>::Constant(view.height(), view.width(), -1)),
      second_(GridArray<std::int32_t>::Constant(view.height(), view.width(), kBeyondDepth)) {
  GridArray<std::uint8_t> passable(view.height(), view.width());
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      passable(y, x) = is_passable(view, blocked, {x, y}) ? 1 : 0;
    }
  }
  own_.resize(states.size());
  for (std::size_t r = 0; r < states.size(); ++r) {
    if (operational[r] == 0) {
      continue;
    }
    const StepsWithin& steps = own_[r].emplace(passable, motions[r], states[r], depth);
    const GridRect& w = steps.window();
    for (int y = w.y0; y <= w.y1; ++y) {
      for (int x = w.x0; x <= w.x1; ++x) {
        const std::int32_t d = steps.at({x, y});
        if (d < nearest_(y, x)) {
          second_(y, x) = nearest_(y, x);
          nearest_(y, x) = d;
          nearest_robot_(y, x) = static_cast<std::int32_t>(r);
        } else if (d < second_(y, x)) {
          second_(y, x) = d;
        }
      }
    }
  }
}

}  // namespace rhocop
