#include "rhocop/sensing/range_finder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "core/enum_names.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"

namespace rhocop {

RangeFinderParams default_range_finder(MotionModelKind kind) noexcept {
  return {.range = 4, .fov_deg = kind == MotionModelKind::grid ? 360.0 : 90.0};
}

namespace {
constexpr detail::EnumNames kSightings{std::array{
    std::pair{ObstacleSighting::centre, std::string_view{"centre"}},
    std::pair{ObstacleSighting::face, std::string_view{"face"}},
}};
}  // namespace

std::string_view obstacle_sighting_name(ObstacleSighting sighting) noexcept {
  return kSightings.name(sighting);
}

std::optional<ObstacleSighting> parse_obstacle_sighting(std::string_view name) noexcept {
  return kSightings.parse(name);
}

std::vector<std::string_view> obstacle_sighting_names() {
  return kSightings.names();
}

void check_sensor_fits_motion(MotionModelKind kind, const RangeFinderParams& params) {
  if (kind == MotionModelKind::grid && params.fov_deg < 360.0) {
    throw Error(fmt::format(
        "a field of view of {} degrees on a grid robot: it has no heading to face, so its "
        "sensor must see all round (360)",
        params.fov_deg));
  }
}

RangeFinder::RangeFinder(RangeFinderParams params)
    : params_(params), half_fov_rad_(params.fov_deg * std::numbers::pi / 360.0) {
  if (params.range < 0 || params.range > limits::kMaxSensorRange) {
    throw Error(fmt::format("sensor range {}: must be in 0..{} cells", params.range,
                            limits::kMaxSensorRange));
  }
  if (!(params.fov_deg > 0.0 && params.fov_deg <= 360.0)) {
    throw Error(
        fmt::format("sensor field of view {} degrees: must be in (0, 360]", params.fov_deg));
  }
}

bool RangeFinder::in_field(const RobotState& pose, Cell target) const noexcept {
  const int dx = target.x - pose.cell.x;
  const int dy = target.y - pose.cell.y;
  if (dx * dx + dy * dy > params_.range * params_.range) {
    return false;
  }
  if ((dx == 0 && dy == 0) || params_.fov_deg >= 360.0) {
    return true;
  }
  const Cell h = heading_offset(pose.heading);
  const double dot = h.x * dx + h.y * dy;
  const double cross = std::abs(h.x * dy - h.y * dx);
  // A small tolerance keeps cells exactly on the edge of the field inside.
  return std::atan2(cross, dot) <= half_fov_rad_ + 1e-9;
}

void RangeFinder::observe(const WorkspaceGrid& truth, const RobotState& pose,
                          std::vector<CellObservation>& out) const {
  const GridRect area = square_around(pose.cell, params_.range).intersected(truth.bounds());
  for (int y = area.y0; y <= area.y1; ++y) {
    for (int x = area.x0; x <= area.x1; ++x) {
      const Cell c{x, y};
      if (in_field(pose, c) &&
          (line_of_sight(truth, pose.cell, c) || face_in_sight(truth, pose.cell, c))) {
        out.push_back({c, truth.is_free(c) ? 0.0 : 1.0});
      }
    }
  }
}

bool RangeFinder::face_in_sight(const WorkspaceGrid& truth, Cell from, Cell to) const noexcept {
  if (params_.obstacles != ObstacleSighting::face || truth.is_free(to)) {
    return false;
  }
  // The neighbours of `to` on the robot's side, across the faces it turns
  // toward the robot; each is nearer the robot than `to`, so in the map.
  const auto in_front = [&](Cell n) { return truth.is_free(n) && line_of_sight(truth, from, n); };
  const int dx = to.x - from.x;
  const int dy = to.y - from.y;
  return (dx != 0 && in_front({to.x - (dx > 0 ? 1 : -1), to.y})) ||
         (dy != 0 && in_front({to.x, to.y - (dy > 0 ? 1 : -1)}));
}

bool line_of_sight(const WorkspaceGrid& truth, Cell from, Cell to) noexcept {
  // Walk the cells the segment between the centres crosses, in order. With
  // i and j boundaries crossed along x and y, the next vertical boundary
  // comes first when (1 + 2i) dy < (1 + 2j) dx; equality is a corner.
  const std::int64_t dx = std::abs(to.x - from.x);
  const std::int64_t dy = std::abs(to.y - from.y);
  const int sx = to.x > from.x ? 1 : -1;
  const int sy = to.y > from.y ? 1 : -1;
  Cell c = from;
  std::int64_t i = 0;
  std::int64_t j = 0;
  while (i < dx || j < dy) {
    const std::int64_t decision = (1 + 2 * i) * dy - (1 + 2 * j) * dx;
    if (decision == 0) {
      // Through a corner: a diagonal wall (both cells beside it) blocks.
      if (!truth.is_free({c.x + sx, c.y}) && !truth.is_free({c.x, c.y + sy})) {
        return false;
      }
      c = {c.x + sx, c.y + sy};
      ++i;
      ++j;
    } else if (decision < 0) {
      c.x += sx;
      ++i;
    } else {
      c.y += sy;
      ++j;
    }
    if (c == to) {
      return true;
    }
    if (!truth.is_free(c)) {
      return false;
    }
  }
  return true;
}

}  // namespace rhocop
