#include "rhocop/workspace/grid_frame.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {
namespace {

/// `a` in (-pi, pi].
double normalized(double a) noexcept {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// The grid's own axes: u along its rows (+x), v up its columns (-y).
WorldPoint rotated(double yaw, double u, double v) noexcept {
  return {std::cos(yaw) * u - std::sin(yaw) * v, std::sin(yaw) * u + std::cos(yaw) * v};
}

}  // namespace

void GridFrame::check() const {
  check_workspace_dimensions(width, height);
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    throw Error(fmt::format("a grid frame's resolution must be a positive number of metres, not {}",
                            resolution));
  }
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin_yaw)) {
    throw Error(fmt::format("a grid frame's origin must be finite, not ({}, {}, yaw {})", origin.x,
                            origin.y, origin_yaw));
  }
}

WorldPoint GridFrame::cell_center(Cell c) const noexcept {
  const double u = (c.x + 0.5) * resolution;
  const double v = (height - c.y - 0.5) * resolution;
  const WorldPoint d = rotated(origin_yaw, u, v);
  return {origin.x + d.x, origin.y + d.y};
}

std::optional<Cell> GridFrame::cell_at(WorldPoint p) const noexcept {
  const WorldPoint local = rotated(-origin_yaw, p.x - origin.x, p.y - origin.y);
  const double column = std::floor(local.x / resolution);
  const double row_from_bottom = std::floor(local.y / resolution);
  if (!(column >= 0.0 && column < width && row_from_bottom >= 0.0 && row_from_bottom < height)) {
    return std::nullopt;
  }
  return Cell{static_cast<int>(column), height - 1 - static_cast<int>(row_from_bottom)};
}

double GridFrame::yaw_of(Heading h) const noexcept {
  // Quarter turns counterclockwise from E: N 1, E 0, S -1, W 2.
  constexpr std::array<int, 4> quarters{1, 0, -1, 2};
  return normalized(origin_yaw + quarters[static_cast<std::size_t>(h)] * std::numbers::pi / 2.0);
}

Heading GridFrame::heading_of(double yaw) const noexcept {
  const double quarters = std::floor(normalized(yaw - origin_yaw) / (std::numbers::pi / 2.0) + 0.5);
  switch ((static_cast<int>(quarters) % 4 + 4) % 4) {
    case 0: return Heading::east;
    case 1: return Heading::north;
    case 2: return Heading::west;
    default: return Heading::south;
  }
}

GridFrame GridFrame::coarsened(int k) const {
  if (k < 1 || k > width || k > height) {
    throw Error(
        fmt::format("a grid of {} x {} cells has no coarse cells of {} x {}", width, height, k, k));
  }
  GridFrame out = *this;
  out.width = width / k;
  out.height = height / k;
  out.resolution = resolution * k;
  const WorldPoint up = rotated(origin_yaw, 0.0, (height - out.height * k) * resolution);
  out.origin = {origin.x + up.x, origin.y + up.y};
  return out;
}

}  // namespace rhocop
