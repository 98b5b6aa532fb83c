#include "rhocop/motion/motion_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/enum_names.hpp"
#include "rhocop/core/error.hpp"

namespace rhocop {
namespace {

constexpr std::array<Primitive, 5> kGridPrimitives{
    Primitive{Action::wait, Heading::north}, Primitive{Action::move, Heading::north},
    Primitive{Action::move, Heading::east}, Primitive{Action::move, Heading::south},
    Primitive{Action::move, Heading::west}};

/// Wait, then forward, left, right for each heading: the applicable ones for
/// heading h are kTurtlebotPrimitives[0] and the three at 1 + 3h.
constexpr std::array<Primitive, 13> kTurtlebotPrimitives = [] {
  std::array<Primitive, 13> out{};
  out[0] = Primitive{Action::wait, Heading::north};
  std::size_t i = 1;
  for (Heading h : kHeadings) {
    out[i++] = Primitive{Action::move, h};
    out[i++] = Primitive{Action::rotate_left, h};
    out[i++] = Primitive{Action::rotate_right, h};
  }
  return out;
}();

/// The applicable sets of the turtlebot, wait first, per heading.
constexpr std::array<std::array<Primitive, 4>, 4> kTurtlebotApplicable = [] {
  std::array<std::array<Primitive, 4>, 4> out{};
  for (std::size_t h = 0; h < 4; ++h) {
    out[h][0] = kTurtlebotPrimitives[0];
    for (std::size_t k = 0; k < 3; ++k) {
      out[h][k + 1] = kTurtlebotPrimitives[1 + 3 * h + k];
    }
  }
  return out;
}();

void check_cost(double value, const char* what) {
  if (!std::isfinite(value) || value < 0.0) {
    throw Error(fmt::format("{} cost {}: must be a finite number >= 0", what, value));
  }
}

}  // namespace

std::string state_text(const RobotState& s, MotionModelKind kind) {
  if (kind == MotionModelKind::grid) {
    return fmt::format("[{}, {}]", s.cell.x, s.cell.y);
  }
  return fmt::format("[{}, {}, {}]", s.cell.x, s.cell.y, heading_name(s.heading));
}

namespace {
constexpr detail::EnumNames kMotionModels{std::array{
    std::pair{MotionModelKind::turtlebot, std::string_view{"turtlebot"}},
    std::pair{MotionModelKind::grid, std::string_view{"grid"}},
}};
}  // namespace

std::string_view motion_model_name(MotionModelKind kind) noexcept {
  return kMotionModels.name(kind);
}

std::optional<MotionModelKind> parse_motion_model(std::string_view name) noexcept {
  return kMotionModels.parse(name);
}

std::vector<std::string_view> motion_model_names() {
  return kMotionModels.names();
}

bool sweeps_collide(const SweptCells& a, const SweptCells& b) noexcept {
  for (const Cell& p : a.span()) {
    for (const Cell& q : b.span()) {
      if (p == q) {
        return true;
      }
    }
  }
  return false;
}

MotionModel::MotionModel(MotionModelKind kind, PrimitiveCosts costs) : kind_(kind), costs_(costs) {
  check_cost(costs.move, "move");
  check_cost(costs.rotate, "rotate");
  check_cost(costs.wait, "wait");
}

std::span<const Primitive> MotionModel::primitives() const noexcept {
  if (kind_ == MotionModelKind::grid) {
    return kGridPrimitives;
  }
  return kTurtlebotPrimitives;
}

std::span<const Primitive> MotionModel::applicable(const RobotState& state) const noexcept {
  if (kind_ == MotionModelKind::grid) {
    return kGridPrimitives;
  }
  return kTurtlebotApplicable[static_cast<std::size_t>(state.heading)];
}

bool MotionModel::precondition(const RobotState& state, Primitive p) const noexcept {
  if (p.action == Action::wait) {
    return true;
  }
  if (kind_ == MotionModelKind::grid) {
    return p.action == Action::move;
  }
  return state.heading == p.direction;
}

RobotState MotionModel::post(const RobotState& state, Primitive p) const noexcept {
  switch (p.action) {
    case Action::move: return {step(state.cell, p.direction), state.heading};
    case Action::rotate_left: return {state.cell, turn_left(state.heading)};
    case Action::rotate_right: return {state.cell, turn_right(state.heading)};
    case Action::wait: break;
  }
  return state;
}

SweptCells MotionModel::intermediate(const RobotState& state, Primitive p) const noexcept {
  if (p.action == Action::move) {
    return {{state.cell, step(state.cell, p.direction)}, 2};
  }
  return {{state.cell, state.cell}, 1};
}

double MotionModel::cost(Primitive p) const noexcept {
  switch (p.action) {
    case Action::move: return costs_.move;
    case Action::rotate_left:
    case Action::rotate_right: return costs_.rotate;
    case Action::wait: break;
  }
  return costs_.wait;
}

std::optional<Primitive> MotionModel::primitive_between(const RobotState& from,
                                                        const RobotState& to) const noexcept {
  for (const Primitive& p : applicable(from)) {
    const RobotState next = post(from, p);
    if (next.cell == to.cell && (!has_heading() || next.heading == to.heading)) {
      return p;
    }
  }
  return std::nullopt;
}

std::string_view MotionModel::name(Primitive p) const noexcept {
  if (p.action == Action::wait) {
    return "H";
  }
  if (kind_ == MotionModelKind::grid) {
    constexpr std::array<std::string_view, 4> names{"U", "R", "D", "L"};
    return names[static_cast<std::size_t>(p.direction)];
  }
  constexpr std::array<std::array<std::string_view, 4>, 3> names{{
      {"F:N", "F:E", "F:S", "F:W"},
      {"TL:N", "TL:E", "TL:S", "TL:W"},
      {"TR:N", "TR:E", "TR:S", "TR:W"},
  }};
  const std::size_t row = p.action == Action::move ? 0 : p.action == Action::rotate_left ? 1 : 2;
  return names[row][static_cast<std::size_t>(p.direction)];
}

}  // namespace rhocop
