#pragma once
/// @file
/// Which robots are near each cell, a few turn-aware steps out: shares
/// guidance leaves to another robot the cells it will cover first.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// Steps beyond the depth a search was given.
inline constexpr std::int32_t kBeyondDepth = std::numeric_limits<std::int32_t>::max() / 2;

/// A robot's turn-aware steps (a rotation is a step; any heading on
/// arrival) to the cells within `depth` steps of it, through the cells
/// that `passable` marks (indexed (y, x)).
class StepsWithin {
 public:
  StepsWithin(const GridArray<std::uint8_t>& passable, MotionModelKind motion,
              const RobotState& from, int depth);

  /// The steps to `c`, kBeyondDepth where the search did not reach.
  [[nodiscard]] std::int32_t at(Cell c) const noexcept {
    return window_.contains(c) ? steps_(c.y - window_.y0, c.x - window_.x0) : kBeyondDepth;
  }
  /// The cells the search may reach: the square of side 2 depth + 1 round
  /// the robot, within the map.
  [[nodiscard]] const GridRect& window() const noexcept { return window_; }

 private:
  GridRect window_;
  GridArray<std::int32_t> steps_;
};

/// For each cell, the fewest steps of any operational robot within `depth`
/// (StepsWithin), which robot that is, and the fewest of any other robot;
/// and each robot's own steps.
class NearestRobots {
 public:
  NearestRobots(const GlobalView& view, std::span<const RobotState> states,
                std::span<const std::uint8_t> operational, const GridArray<std::uint8_t>& blocked,
                std::span<const MotionModelKind> motions, int depth);

  /// The fewest steps to `c` of an operational robot other than `robot`,
  /// kBeyondDepth for none within the depth.
  [[nodiscard]] std::int32_t others(Cell c, int robot) const noexcept {
    return nearest_robot_(c.y, c.x) == robot ? second_(c.y, c.x) : nearest_(c.y, c.x);
  }
  /// The cells robot `robot`'s search may have reached (StepsWithin's
  /// window), none for a robot that is not operational.
  [[nodiscard]] std::optional<GridRect> window_of(std::size_t robot) const {
    if (robot < own_.size() && own_[robot]) {
      return own_[robot]->window();
    }
    return std::nullopt;
  }
  /// Robot `robot`'s own steps to `c`, kBeyondDepth beyond the depth or
  /// for a robot that is not operational.
  [[nodiscard]] std::int32_t own(Cell c, std::size_t robot) const noexcept {
    return robot < own_.size() && own_[robot] ? own_[robot]->at(c) : kBeyondDepth;
  }

 private:
  std::vector<std::optional<StepsWithin>> own_;
  GridArray<std::int32_t> nearest_;
  GridArray<std::int32_t> nearest_robot_;
  GridArray<std::int32_t> second_;
};

}  // namespace rhocop
