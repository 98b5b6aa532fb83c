#include "rhocop/views/local_view.hpp"

#include <fmt/format.h>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

LocalView::LocalView(int map_width, int map_height, ObservationThresholds eta)
    : map_width_(map_width), map_height_(map_height), eta_(eta) {
  check_workspace_dimensions(map_width, map_height);
  if (!eta.valid()) {
    throw Error(
        fmt::format("observation thresholds eta_min {} and eta_max {}: need "
                    "0 <= eta_min < eta_max <= 1",
                    eta.eta_min, eta.eta_max));
  }
}

void LocalView::reserve(const GridRect& area) {
  const GridRect wanted = window_.united(area).intersected({0, 0, map_width_ - 1, map_height_ - 1});
  if (wanted.empty() || wanted == window_) {
    return;
  }
  GridArray<std::uint8_t> grown = GridArray<std::uint8_t>::Zero(wanted.height(), wanted.width());
  if (!window_.empty()) {
    grown.block(window_.y0 - wanted.y0, window_.x0 - wanted.x0, window_.height(), window_.width()) =
        flags_;
  }
  flags_ = std::move(grown);
  window_ = wanted;
}

void LocalView::add(Cell c, std::uint8_t flag) {
  if (c.x < 0 || c.y < 0 || c.x >= map_width_ || c.y >= map_height_) {
    throw Error(fmt::format("cell ({}, {}) is outside the {} x {} workspace", c.x, c.y, map_width_,
                            map_height_));
  }
  if (!window_.contains(c)) {
    // Grow by a margin so that a robot walking out of its window does not
    // reallocate at every step.
    constexpr int kMargin = 8;
    reserve(window_.united(square_around(c, kMargin)));
  }
  flags_(c.y - window_.y0, c.x - window_.x0) |= flag;
}

void LocalView::mark_covered(Cell c) {
  add(c, cell_flags::kCovered);
}

void LocalView::record(const CellObservation& observation) {
  if (observation.p_obstacle < eta_.eta_min) {
    add(observation.cell, cell_flags::kSeenFree);
  } else if (observation.p_obstacle > eta_.eta_max) {
    add(observation.cell, cell_flags::kSeenObstacle);
  } else {
    add(observation.cell, 0);
  }
}

std::uint8_t LocalView::flags(Cell c) const noexcept {
  if (!window_.contains(c)) {
    return 0;
  }
  return flags_(c.y - window_.y0, c.x - window_.x0);
}

}  // namespace rhocop
