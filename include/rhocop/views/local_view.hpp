#pragma once
/// @file
/// The local view W_r = <C_r, V_r, U_r> of one robot over one horizon
/// (Eq. 5-6).

#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/views/cell_knowledge.hpp"

namespace rhocop {

/// What one robot learnt during a horizon: the cells it covered and what
/// its sensor reported. It stores only a window around what it recorded, so
/// a thousand local views of a large map stay small; every cell outside the
/// window is unexplored.
class LocalView {
 public:
  /// An empty view of a width x height workspace. Throws Error on invalid
  /// thresholds or dimensions.
  LocalView(int map_width, int map_height, ObservationThresholds eta = {});

  [[nodiscard]] int map_width() const noexcept { return map_width_; }
  [[nodiscard]] int map_height() const noexcept { return map_height_; }
  [[nodiscard]] const ObservationThresholds& thresholds() const noexcept { return eta_; }

  /// The smallest rectangle holding every cell recorded (empty if none).
  [[nodiscard]] const GridRect& window() const noexcept { return window_; }
  /// The facts (cell_flags) of the window's cells, indexed (y - y0, x - x0).
  [[nodiscard]] const GridArray<std::uint8_t>& window_flags() const noexcept { return flags_; }

  /// Makes room for `area` at once, so that later records do not regrow the
  /// window. Cells outside the map are ignored.
  void reserve(const GridRect& area);

  /// Eq. 5, covered: the robot's location at some state of the horizon.
  /// Throws Error outside the map.
  void mark_covered(Cell c);
  /// Eq. 5, visible or unexplored: a sensor report, classified by eta.
  /// Throws Error outside the map.
  void record(const CellObservation& observation);

  [[nodiscard]] std::uint8_t flags(Cell c) const noexcept;
  [[nodiscard]] CoverageStatus status(Cell c) const noexcept {
    return cell_flags::status(flags(c));
  }
  [[nodiscard]] Knowledge knowledge(Cell c) const noexcept {
    return cell_flags::knowledge(flags(c));
  }

 private:
  void add(Cell c, std::uint8_t flag);

  int map_width_;
  int map_height_;
  ObservationThresholds eta_;
  GridRect window_;
  GridArray<std::uint8_t> flags_;
};

/// The local view of a robot that follows `trajectory` in `truth` and uses
/// `sensor` in every state of it (Section III-A): each state's cell is
/// covered, and each observation is recorded.
template <Sensor S>
[[nodiscard]] LocalView sense_along(const WorkspaceGrid& truth,
                                    std::span<const RobotState> trajectory, const S& sensor,
                                    ObservationThresholds eta = {}) {
  LocalView view(truth.width(), truth.height(), eta);
  GridRect area;
  for (const RobotState& s : trajectory) {
    area = area.united(square_around(s.cell, sensor.reach()));
  }
  view.reserve(area);
  std::vector<CellObservation> observations;
  for (const RobotState& s : trajectory) {
    view.mark_covered(s.cell);
    observations.clear();
    sensor.observe(truth, s, observations);
    for (const CellObservation& o : observations) {
      view.record(o);
    }
  }
  return view;
}

}  // namespace rhocop
