#pragma once
/// @file
/// Revisable occupancy: Eq. 5's Pr(OBS) fused over time in log-odds, so
/// that a cell seen occupied once (a person walking by) turns free again
/// when later readings say so, and a helper that turns a real range scan
/// (a sensor_msgs/LaserScan in the map frame) into observations.

#include <cstdint>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/views/cell_knowledge.hpp"
#include "rhocop/workspace/grid_frame.hpp"

namespace rhocop {

/// How readings are fused (the occupancy-grid mapping of Thrun, Burgard
/// and Fox, Probabilistic Robotics ch. 9, with OctoMap's clamping).
struct BeliefParams {
  /// Eq. 5's thresholds on the fused Pr(OBS): below eta_min free, above
  /// eta_max an obstacle, between them unknown.
  ObservationThresholds eta{};
  /// The fused Pr(OBS) is held within [p_clamp_min, p_clamp_max], so that
  /// a cell seen many times can still change its mind after a few
  /// readings. 0 < p_clamp_min < eta_min and eta_max < p_clamp_max < 1.
  double p_clamp_min = 0.12;
  double p_clamp_max = 0.97;

  /// Throws Error naming the first parameter out of its range.
  void check() const;
};

/// Pr(OBS) per cell of a width x height map, fused from readings in
/// log-odds: l(c) += log(p / (1 - p)) for a reading p, from the prior 0.5
/// (l = 0), clamped. A cell never read, or cleared, is unknown.
class OccupancyBelief {
 public:
  /// Throws Error on bad dimensions or parameters.
  OccupancyBelief(int width, int height, BeliefParams params = {});

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] const BeliefParams& params() const noexcept { return params_; }

  /// Fuses one reading of Pr(OBS) (a CellObservation's p_obstacle). A
  /// reading of exactly 0 or 1 counts as the clamp bound. Throws Error for
  /// a cell outside the map or a probability outside [0, 1].
  void fuse(const CellObservation& reading);
  /// Fuses every reading of `readings`, in order.
  void fuse(std::span<const CellObservation> readings);

  /// Forgets what was read of `c` (or of every cell of `area`, clipped to
  /// the map): back to the prior, unknown. Throws Error outside the map.
  void clear(Cell c);
  void clear_area(const GridRect& area);

  /// The fused Pr(OBS) of `c`: 0.5 if never read. Throws Error outside.
  [[nodiscard]] double probability(Cell c) const;
  /// Eq. 5 on the fused probability: free, obstacle or unknown.
  [[nodiscard]] Knowledge knowledge(Cell c) const;

  /// The smallest rectangle holding every cell changed since the last
  /// take_changed() (empty if none), then forgets it: what
  /// GlobalView::revise() needs to look at.
  [[nodiscard]] GridRect take_changed() noexcept;

 private:
  void check_inside(Cell c) const;
  void touch(Cell c) noexcept;

  int width_;
  int height_;
  BeliefParams params_;
  double l_min_;
  double l_max_;
  GridArray<float> log_odds_;
  GridRect changed_;
};

/// One planar range scan, as sensor_msgs/LaserScan carries it, taken from
/// a sensor at `origin` facing `yaw` (world frame, metres and radians).
struct RangeScan {
  WorldPoint origin;
  double yaw = 0.0;        ///< the sensor's heading in the world frame
  double angle_min = 0.0;  ///< first beam, relative to yaw
  double angle_increment = 0.0;
  double range_min = 0.0;      ///< readings below it are discarded
  double range_max = 0.0;      ///< readings at or beyond it hit nothing
  std::vector<double> ranges;  ///< metres; NaN or inf: no return
};

/// What a reading says of a cell, for scan_to_observations().
struct ScanModel {
  double p_hit = 0.85;  ///< Pr(OBS) reported for the cell a beam ends in
  double p_miss = 0.3;  ///< Pr(OBS) reported for every cell it passes through
};

/// The observations a scan makes in a grid placed by `frame`: each beam is
/// traced cell by cell (Amanatides and Woo) from the sensor's cell; the
/// cells it passes are reported with p_miss and the cell its return lands
/// in with p_hit. A beam with no return (NaN, inf, or at least range_max)
/// is traced to range_max and reports only misses; one shorter than
/// range_min is skipped. Cells outside the grid are left out; each cell is
/// reported once, the hit beating a miss. Throws Error for a frame that
/// fails GridFrame::check(), a model outside (0, 1), non-finite or
/// inconsistent scan geometry (range_max <= range_min or <= 0,
/// angle_increment not finite), or a sensor outside the grid.
[[nodiscard]] std::vector<CellObservation> scan_to_observations(const GridFrame& frame,
                                                                const RangeScan& scan,
                                                                ScanModel model = {});

}  // namespace rhocop
