#pragma once
/// @file
/// What a view knows of a cell: its status of Eq. 5 and its occupancy.

#include <cmath>
#include <cstdint>

namespace rhocop {

/// Status_r(w) of Eq. 5, and its global counterpart of Eq. 7.
enum class CoverageStatus : std::uint8_t {
  unexplored,  ///< in U: nothing definite is known
  visible,     ///< in V: observed as free or as an obstacle, not covered
  covered,     ///< in C: a robot has been there
};

/// The occupancy a view believes in.
enum class Knowledge : std::uint8_t { unknown, free, obstacle };

/// eta_min and eta_max of Eq. 5: Pr(OBS) < eta_min is free, > eta_max is an
/// obstacle, anything between leaves the cell unexplored.
struct ObservationThresholds {
  double eta_min = 0.2;  ///< eta_min
  double eta_max = 0.8;  ///< eta_max

  /// 0 <= eta_min < eta_max <= 1.
  [[nodiscard]] bool valid() const noexcept {
    return std::isfinite(eta_min) && std::isfinite(eta_max) && 0.0 <= eta_min &&
           eta_min < eta_max && eta_max <= 1.0;
  }
};

/// The per-cell record of the views: a set of facts, merged by union, so
/// that aggregation (Eq. 7) is commutative, associative and idempotent.
namespace cell_flags {
inline constexpr std::uint8_t kCovered = 1U << 0U;       ///< visited by a robot
inline constexpr std::uint8_t kSeenFree = 1U << 1U;      ///< observed with Pr(OBS) < eta_min
inline constexpr std::uint8_t kSeenObstacle = 1U << 2U;  ///< observed with Pr(OBS) > eta_max
/// An obstacle now, by GlobalView::revise(): it beats covered (a person
/// standing where a robot has been) until the cell is revised again.
inline constexpr std::uint8_t kRevisedObstacle = 1U << 3U;

/// Eq. 5 / 7 from the facts: covered beats visible beats unexplored.
constexpr CoverageStatus status(std::uint8_t f) noexcept {
  if ((f & kCovered) != 0U) {
    return CoverageStatus::covered;
  }
  if ((f & (kSeenFree | kSeenObstacle)) != 0U) {
    return CoverageStatus::visible;
  }
  return CoverageStatus::unexplored;
}

/// A cell revised to an obstacle is one; else a covered cell is free (a
/// robot stood on it); otherwise an obstacle report wins over a free one,
/// so that a disagreement is resolved safely.
constexpr Knowledge knowledge(std::uint8_t f) noexcept {
  if ((f & kRevisedObstacle) != 0U) {
    return Knowledge::obstacle;
  }
  if ((f & kCovered) != 0U) {
    return Knowledge::free;
  }
  if ((f & kSeenObstacle) != 0U) {
    return Knowledge::obstacle;
  }
  if ((f & kSeenFree) != 0U) {
    return Knowledge::free;
  }
  return Knowledge::unknown;
}
}  // namespace cell_flags

}  // namespace rhocop
