#pragma once
/// @file
/// A sensor of the caller's for simulated missions: run_mission senses with
/// it in every state (Section III-A) instead of rhocop's range finder.

#include <string_view>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// What a simulated robot's sensor reports from a state of the true map.
/// It satisfies the Sensor concept, so sense_along() takes it too.
class SensorModel {
 public:
  SensorModel() = default;
  SensorModel(const SensorModel&) = delete;
  SensorModel& operator=(const SensorModel&) = delete;
  virtual ~SensorModel() = default;

  /// A short name for messages.
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  /// The farthest it reports, in cells, centre to centre (Euclidean): 1 to
  /// limits::kMaxSensorRange. A mission's record gives it as the sensor's
  /// range.
  [[nodiscard]] virtual int reach() const noexcept = 0;
  /// Appends what it observes from `pose` (Pr(OBS) per cell, classified by
  /// Eq. 5's eta) to `out`: cells inside the map and within reach().
  /// Called from the mission's thread only.
  virtual void observe(const WorkspaceGrid& truth, const RobotState& pose,
                       std::vector<CellObservation>& out) const = 0;
};

static_assert(Sensor<SensorModel>);

}  // namespace rhocop
