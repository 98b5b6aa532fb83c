#pragma once
/// @file
/// The obstacle-detecting range finder of Section II-B and III-A.

#include <concepts>
#include <optional>
#include <string_view>
#include <vector>

#include "rhocop/motion/motion_model.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// What a sensor reports of one cell: Pr_w(OBS), the probability that it is
/// occupied. The views turn it into visible or unexplored with the
/// thresholds eta_min and eta_max of Eq. 5.
struct CellObservation {
  Cell cell;
  double p_obstacle = 0.0;
  friend constexpr bool operator==(const CellObservation&, const CellObservation&) = default;
};

/// A sensor the views can be built from: it reports observations of the
/// true workspace from a robot state, never farther than reach() cells
/// (Euclidean, centre to centre).
template <typename S>
concept Sensor = requires(const S& sensor, const WorkspaceGrid& truth, const RobotState& pose,
                          std::vector<CellObservation>& out) {
  { sensor.reach() } -> std::convertible_to<int>;
  sensor.observe(truth, pose, out);
};

/// When an obstacle cell counts as seen. Section II-B: a robot that
/// detects a cell "to be partially covered by an obstacle" marks it an
/// obstacle, while a free cell must be seen whole.
enum class ObstacleSighting {
  /// Like a free cell: the segment to its centre is clear (rhocop's
  /// default, every benchmark's sensor). Beside a corridor one cell wide,
  /// each wall cell hides the centre of the next: only the wall cells
  /// diagonally next to the robot are seen, so a field of view below 90
  /// degrees sees none of the corridor's walls.
  centre,
  /// Also when a face of it toward the robot is in sight: the free cell in
  /// front of that face is seen. A camera or lidar looking down a corridor
  /// sees the walls along it.
  face,
};

struct RangeFinderParams {
  int range = 4;          ///< cells, centre to centre (Section V-B: 4 m at 1 m cells)
  double fov_deg = 90.0;  ///< field of view, centred on the heading (Section V-B: 90)
  ObstacleSighting obstacles = ObstacleSighting::centre;
};

/// "centre" or "face", as the CLI, the YAML files and the record spell it.
[[nodiscard]] std::string_view obstacle_sighting_name(ObstacleSighting sighting) noexcept;
/// Parses "centre" or "face".
[[nodiscard]] std::optional<ObstacleSighting> parse_obstacle_sighting(
    std::string_view name) noexcept;
/// "centre", "face".
[[nodiscard]] std::vector<std::string_view> obstacle_sighting_names();

/// The paper's defaults for a motion model: range 4 with a 90 degree field
/// of view facing the heading for `turtlebot`, all round (360) for `grid`,
/// whose robots have no heading.
[[nodiscard]] RangeFinderParams default_range_finder(MotionModelKind kind) noexcept;

/// Throws Error when a range finder cannot serve a robot of `kind`: a grid
/// robot has no heading to face, so a field of view below 360 degrees
/// would look one way for the whole mission (north) and never see the
/// cells behind it.
void check_sensor_fits_motion(MotionModelKind kind, const RangeFinderParams& params);

/// An exact range finder. A cell is observed when its centre lies within
/// `range` of the robot's cell centre and within the field of view around
/// the heading, and the segment between the two centres crosses no cell
/// that is not free before reaching it; where the segment passes exactly
/// through a corner, it is blocked only when both cells beside the corner
/// are not free (a diagonal wall). With ObstacleSighting::face, a cell
/// that is not free and whose centre is in the field is also observed when
/// a free neighbour on its side toward the robot (west of it when the
/// robot is to the west, and so on) is in line of sight. An observed
/// free cell reports Pr(OBS) = 0, any other observed cell 1 (the map's
/// unknown cells are not free: no robot may count on them). The robot's own
/// cell is always observed.
class RangeFinder {
 public:
  /// Throws Error unless 0 <= range <= limits::kMaxSensorRange and
  /// 0 < fov_deg <= 360.
  explicit RangeFinder(RangeFinderParams params = {});

  [[nodiscard]] const RangeFinderParams& params() const noexcept { return params_; }
  [[nodiscard]] int reach() const noexcept { return params_.range; }

  /// True when `target` is within range and field of view of `pose`,
  /// regardless of obstacles.
  [[nodiscard]] bool in_field(const RobotState& pose, Cell target) const noexcept;

  /// Appends the observations from `pose` to `out`, row by row.
  void observe(const WorkspaceGrid& truth, const RobotState& pose,
               std::vector<CellObservation>& out) const;

 private:
  /// ObstacleSighting::face's rule for a cell `to` seen from `from`.
  [[nodiscard]] bool face_in_sight(const WorkspaceGrid& truth, Cell from, Cell to) const noexcept;

  RangeFinderParams params_;
  double half_fov_rad_;
};

static_assert(Sensor<RangeFinder>);

/// True when the segment from the centre of `from` to the centre of `to`
/// passes through no cell that is not free, other than the two ends; at a
/// corner crossing, not both cells beside the corner may be blocked. Both
/// cells must be inside the map.
[[nodiscard]] bool line_of_sight(const WorkspaceGrid& truth, Cell from, Cell to) noexcept;

}  // namespace rhocop
