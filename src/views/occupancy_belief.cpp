#include "rhocop/views/occupancy_belief.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {
namespace {

double log_odds(double p) noexcept {
  return std::log(p / (1.0 - p));
}

double probability_of(double l) noexcept {
  return 1.0 / (1.0 + std::exp(-l));
}

}  // namespace

void BeliefParams::check() const {
  if (!eta.valid()) {
    throw Error(
        fmt::format("belief thresholds eta_min {} and eta_max {}: need 0 <= eta_min < eta_max <= 1",
                    eta.eta_min, eta.eta_max));
  }
  if (!(std::isfinite(p_clamp_min) && p_clamp_min > 0.0 && p_clamp_min < eta.eta_min)) {
    throw Error(fmt::format("belief p_clamp_min {}: need 0 < p_clamp_min < eta_min ({})",
                            p_clamp_min, eta.eta_min));
  }
  if (!(std::isfinite(p_clamp_max) && p_clamp_max < 1.0 && p_clamp_max > eta.eta_max)) {
    throw Error(fmt::format("belief p_clamp_max {}: need eta_max ({}) < p_clamp_max < 1",
                            p_clamp_max, eta.eta_max));
  }
}

OccupancyBelief::OccupancyBelief(int width, int height, BeliefParams params)
    : width_(width), height_(height), params_(params) {
  check_workspace_dimensions(width, height);
  params_.check();
  l_min_ = log_odds(params_.p_clamp_min);
  l_max_ = log_odds(params_.p_clamp_max);
  log_odds_.setZero(height, width);
}

void OccupancyBelief::check_inside(Cell c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) {
    throw Error(
        fmt::format("cell ({}, {}) is outside the {} x {} belief", c.x, c.y, width_, height_));
  }
}

void OccupancyBelief::touch(Cell c) noexcept {
  changed_ = changed_.united({c.x, c.y, c.x, c.y});
}

void OccupancyBelief::fuse(const CellObservation& reading) {
  check_inside(reading.cell);
  const double p = reading.p_obstacle;
  if (!(p >= 0.0 && p <= 1.0)) {
    throw Error(fmt::format("a reading of cell ({}, {}) gives Pr(OBS) {}: must be within [0, 1]",
                            reading.cell.x, reading.cell.y, p));
  }
  const double l = std::clamp(log_odds(std::clamp(p, params_.p_clamp_min, params_.p_clamp_max)) +
                                  log_odds_(reading.cell.y, reading.cell.x),
                              l_min_, l_max_);
  log_odds_(reading.cell.y, reading.cell.x) = static_cast<float>(l);
  touch(reading.cell);
}

void OccupancyBelief::fuse(std::span<const CellObservation> readings) {
  for (const CellObservation& r : readings) {
    fuse(r);
  }
}

void OccupancyBelief::clear(Cell c) {
  check_inside(c);
  log_odds_(c.y, c.x) = 0.0F;
  touch(c);
}

void OccupancyBelief::clear_area(const GridRect& area) {
  const GridRect a = area.intersected({0, 0, width_ - 1, height_ - 1});
  if (a.empty()) {
    return;
  }
  log_odds_.block(a.y0, a.x0, a.height(), a.width()).setZero();
  changed_ = changed_.united(a);
}

double OccupancyBelief::probability(Cell c) const {
  check_inside(c);
  return probability_of(log_odds_(c.y, c.x));
}

Knowledge OccupancyBelief::knowledge(Cell c) const {
  const double p = probability(c);
  if (p < params_.eta.eta_min) {
    return Knowledge::free;
  }
  if (p > params_.eta.eta_max) {
    return Knowledge::obstacle;
  }
  return Knowledge::unknown;
}

GridRect OccupancyBelief::take_changed() noexcept {
  const GridRect out = changed_;
  changed_ = {};
  return out;
}

namespace {

/// The grid's own continuous coordinates of a world point, in cells: u
/// along the columns, v up from the bottom row.
struct GridPoint {
  double u;
  double v;
};

GridPoint to_grid(const GridFrame& f, WorldPoint p) noexcept {
  const double dx = p.x - f.origin.x;
  const double dy = p.y - f.origin.y;
  const double c = std::cos(f.origin_yaw);
  const double s = std::sin(f.origin_yaw);
  return {(c * dx + s * dy) / f.resolution, (-s * dx + c * dy) / f.resolution};
}

/// Every (column, row from the bottom) a segment passes, from its start,
/// by Amanatides and Woo's traversal, until it ends or leaves the grid.
template <typename Visit>
void trace(const GridFrame& f, GridPoint a, GridPoint b, const Visit& visit) {
  int col = static_cast<int>(std::floor(a.u));
  int row = static_cast<int>(std::floor(a.v));
  const int end_col = static_cast<int>(std::floor(b.u));
  const int end_row = static_cast<int>(std::floor(b.v));
  const double du = b.u - a.u;
  const double dv = b.v - a.v;
  const int step_u = du > 0 ? 1 : -1;
  const int step_v = dv > 0 ? 1 : -1;
  constexpr double kNever = 1e300;
  const double delta_u = du != 0.0 ? std::abs(1.0 / du) : kNever;
  const double delta_v = dv != 0.0 ? std::abs(1.0 / dv) : kNever;
  double t_u = du != 0.0 ? ((du > 0 ? col + 1 - a.u : a.u - col) * delta_u) : kNever;
  double t_v = dv != 0.0 ? ((dv > 0 ? row + 1 - a.v : a.v - row) * delta_v) : kNever;
  const int steps = std::abs(end_col - col) + std::abs(end_row - row);
  for (int i = 0; i <= steps; ++i) {
    if (col < 0 || row < 0 || col >= f.width || row >= f.height) {
      return;  // a rectangle once left is not entered again
    }
    visit(Cell{col, f.height - 1 - row}, col == end_col && row == end_row);
    if (t_u < t_v) {
      col += step_u;
      t_u += delta_u;
    } else {
      row += step_v;
      t_v += delta_v;
    }
  }
}

void check_scan(const RangeScan& scan, const ScanModel& model) {
  const auto probability_ok = [](double p) { return std::isfinite(p) && p > 0.0 && p < 1.0; };
  if (!probability_ok(model.p_hit) || !probability_ok(model.p_miss)) {
    throw Error(fmt::format("a scan model's p_hit {} and p_miss {} must lie strictly within (0, 1)",
                            model.p_hit, model.p_miss));
  }
  if (!std::isfinite(scan.origin.x) || !std::isfinite(scan.origin.y) || !std::isfinite(scan.yaw) ||
      !std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment)) {
    throw Error("a scan's origin, yaw, angle_min and angle_increment must be finite");
  }
  if (!(std::isfinite(scan.range_max) && std::isfinite(scan.range_min) && scan.range_min >= 0.0 &&
        scan.range_max > scan.range_min)) {
    throw Error(
        fmt::format("a scan's range_min {} and range_max {}: need 0 <= range_min < range_max",
                    scan.range_min, scan.range_max));
  }
}

}  // namespace

std::vector<CellObservation> scan_to_observations(const GridFrame& frame, const RangeScan& scan,
                                                  ScanModel model) {
  frame.check();
  check_scan(scan, model);
  if (!frame.cell_at(scan.origin)) {
    throw Error(fmt::format("a scan taken at ({}, {}) lies outside the {} x {} grid", scan.origin.x,
                            scan.origin.y, frame.width, frame.height));
  }
  std::unordered_map<Cell, bool> hit;  // cell -> some beam ended in it
  std::vector<Cell> order;             // first report first, for a stable output
  const auto report = [&](Cell c, bool is_hit) {
    const auto [it, fresh] = hit.emplace(c, is_hit);
    if (fresh) {
      order.push_back(c);
    } else {
      it->second = it->second || is_hit;
    }
  };
  const GridPoint from = to_grid(frame, scan.origin);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isfinite(r) && r < scan.range_min) {
      continue;
    }
    const bool returned = std::isfinite(r) && r < scan.range_max;
    const double reach = returned ? r : scan.range_max;
    const double angle = scan.yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const WorldPoint end{scan.origin.x + reach * std::cos(angle),
                         scan.origin.y + reach * std::sin(angle)};
    trace(frame, from, to_grid(frame, end),
          [&](Cell c, bool last) { report(c, returned && last); });
  }
  std::vector<CellObservation> out;
  out.reserve(order.size());
  for (const Cell& c : order) {
    out.push_back({c, hit[c] ? model.p_hit : model.p_miss});
  }
  return out;
}

}  // namespace rhocop
