#include "global/nearest_robots.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>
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
  const int headings = turtlebot ? 4 : 1;
  // The states of the window, breadth-first: one layer a step.
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(window_.width()) *
                                     static_cast<std::size_t>(window_.height()) *
                                     static_cast<std::size_t>(headings),
                                 0);
  const auto state_index = [&](Cell c, int h) {
    return (static_cast<std::size_t>(c.y - window_.y0) * static_cast<std::size_t>(window_.width()) +
            static_cast<std::size_t>(c.x - window_.x0)) *
               static_cast<std::size_t>(headings) +
           static_cast<std::size_t>(h);
  };
  using State = std::pair<Cell, int>;
  std::vector<State> layer{{from.cell, turtlebot ? static_cast<int>(from.heading) : 0}};
  std::vector<State> next;
  seen[state_index(layer.front().first, layer.front().second)] = 1;
  steps_(from.cell.y - window_.y0, from.cell.x - window_.x0) = 0;
  for (int d = 1; d <= depth && !layer.empty(); ++d) {
    next.clear();
    const auto visit = [&](Cell c, int h) {
      if (!window_.contains(c) || passable(c.y, c.x) == 0) {
        return;
      }
      std::uint8_t& s = seen[state_index(c, h)];
      if (s != 0) {
        return;
      }
      s = 1;
      std::int32_t& cell_steps = steps_(c.y - window_.y0, c.x - window_.x0);
      cell_steps = std::min(cell_steps, d);
      next.emplace_back(c, h);
    };
    for (const auto& [c, h] : layer) {
      if (!turtlebot) {
        for (const Heading way : kHeadings) {
          visit(step(c, way), 0);
        }
        continue;
      }
      visit(step(c, static_cast<Heading>(h)), h);
      visit(c, (h + 1) % 4);
      visit(c, (h + 3) % 4);
    }
    layer.swap(next);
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
