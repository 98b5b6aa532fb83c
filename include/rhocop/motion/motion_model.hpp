#pragma once
/// @file
/// Robot states and motion primitives (Section II-A of the paper, and the
/// Turtlebot model of Section V-B).

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rhocop/core/types.hpp"

namespace rhocop {

/// The two motion models of the run format.
enum class MotionModelKind : std::uint8_t {
  grid,       ///< wait and the four moves: the paper's H, L, R, U, D
  turtlebot,  ///< wait, rotate 90 degrees left or right in place, one cell forward
};

/// "turtlebot" or "grid".
[[nodiscard]] std::string_view motion_model_name(MotionModelKind kind) noexcept;
/// Parses "turtlebot" or "grid".
[[nodiscard]] std::optional<MotionModelKind> parse_motion_model(std::string_view name) noexcept;
/// "turtlebot", "grid": every name parse_motion_model() takes.
[[nodiscard]] std::vector<std::string_view> motion_model_names();

/// The state phi = <l, v> of a robot (Definition 1): its cell and its
/// velocity configuration, a heading. Under the grid model the heading never
/// changes and means nothing.
struct RobotState {
  Cell cell;
  Heading heading = Heading::north;
  friend constexpr bool operator==(const RobotState&, const RobotState&) = default;
};

/// `s` as the run format writes it under `kind`: "[x, y]" for a grid
/// robot, "[x, y, H]" for a turtlebot (error messages name states so).
[[nodiscard]] std::string state_text(const RobotState& s, MotionModelKind kind);

/// What a primitive does.
enum class Action : std::uint8_t {
  wait,          ///< the rest primitive H: stay in the cell
  move,          ///< one cell along `direction`
  rotate_left,   ///< turtlebot: turn 90 degrees left in place
  rotate_right,  ///< turtlebot: turn 90 degrees right in place
};

/// A motion primitive gamma. For `move`, `direction` is the direction of
/// travel; for a turtlebot primitive other than wait, it is also the heading
/// its pre-condition requires, so the turtlebot's 12 primitives are the
/// three actions over four headings, as in the paper.
struct Primitive {
  Action action = Action::wait;
  Heading direction = Heading::north;
  friend constexpr bool operator==(const Primitive&, const Primitive&) = default;
};

/// cost(gamma) per action. The paper gives no numbers; these defaults are
/// those of the cluster-problem spec's example.
struct PrimitiveCosts {
  double move = 0.2;    ///< a move (grid) or a forward step (turtlebot)
  double rotate = 0.2;  ///< a 90 degree rotation in place
  double wait = 0.0;    ///< the rest primitive H
};

/// How many ticks of a mission's clock each primitive takes, each at least
/// 1 (a heterogeneous team, docs/teams.md). A tick is the time a unit
/// primitive takes; a robot whose forward move takes 2 ticks is half as
/// fast.
struct PrimitiveDurations {
  int forward = 1;  ///< a turtlebot's forward step, a grid robot's move
  int rotate = 1;   ///< a turtlebot's 90 degree turn; grid robots have none
  int wait = 1;     ///< a planned wait; a robot may hold its cell longer

  /// The ticks primitive `p` takes.
  [[nodiscard]] int ticks(Primitive p) const noexcept {
    switch (p.action) {
      case Action::move: return forward;
      case Action::rotate_left:
      case Action::rotate_right: return rotate;
      case Action::wait: break;
    }
    return wait;
  }
  friend bool operator==(const PrimitiveDurations&, const PrimitiveDurations&) = default;
};

/// The most ticks one primitive may take.
inline constexpr int kMaxPrimitiveTicks = 64;

/// intermediate(phi, gamma): the cells a primitive occupies or sweeps, the
/// cell left and the cell entered for a move, the cell held otherwise.
struct SweptCells {
  std::array<Cell, 2> cells{};
  std::size_t count = 0;
  [[nodiscard]] std::span<const Cell> span() const noexcept { return {cells.data(), count}; }
};

/// True when two swept sets share a cell: Definition 3's collision, which
/// Eq. 13 forbids between the robots of a cluster at every step. It covers
/// a shared cell, a swap and following into a cell being vacated.
[[nodiscard]] bool sweeps_collide(const SweptCells& a, const SweptCells& b) noexcept;

/// A motion model Gamma_r: its primitives with their pre-conditions,
/// post-states, swept cells and costs.
class MotionModel {
 public:
  explicit MotionModel(MotionModelKind kind, PrimitiveCosts costs = {});

  [[nodiscard]] MotionModelKind kind() const noexcept { return kind_; }
  [[nodiscard]] const PrimitiveCosts& costs() const noexcept { return costs_; }
  /// True when the state's heading matters (turtlebot).
  [[nodiscard]] bool has_heading() const noexcept { return kind_ == MotionModelKind::turtlebot; }

  /// Gamma_r: every primitive of the model (5 for grid, 13 for turtlebot).
  [[nodiscard]] std::span<const Primitive> primitives() const noexcept;
  /// The primitives whose pre-condition holds in `state` (5 for grid, 4 for
  /// turtlebot), wait first.
  [[nodiscard]] std::span<const Primitive> applicable(const RobotState& state) const noexcept;

  /// pre(gamma) holds in `state`.
  [[nodiscard]] bool precondition(const RobotState& state, Primitive p) const noexcept;
  /// post(phi, gamma); meaningful only when the pre-condition holds.
  [[nodiscard]] RobotState post(const RobotState& state, Primitive p) const noexcept;
  /// intermediate(phi, gamma).
  [[nodiscard]] SweptCells intermediate(const RobotState& state, Primitive p) const noexcept;
  /// cost(gamma).
  [[nodiscard]] double cost(Primitive p) const noexcept;

  /// The primitive that takes `from` to `to`, if any: what a validator uses
  /// to check that a trajectory is made of the model's primitives.
  [[nodiscard]] std::optional<Primitive> primitive_between(const RobotState& from,
                                                           const RobotState& to) const noexcept;

  /// The paper's name of a primitive: H, L, R, U, D under grid; under
  /// turtlebot H, or F, TL, TR followed by the heading, e.g. "F:N".
  [[nodiscard]] std::string_view name(Primitive p) const noexcept;

 private:
  MotionModelKind kind_;
  PrimitiveCosts costs_;
};

}  // namespace rhocop
