#include <gtest/gtest.h>

#include <set>

#include "rhocop/core/error.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

const MotionModel& grid_model() {
  static const MotionModel model(MotionModelKind::grid);
  return model;
}

const MotionModel& turtlebot_model() {
  static const MotionModel model(MotionModelKind::turtlebot);
  return model;
}

TEST(MotionModel, NamesParse) {
  EXPECT_EQ(parse_motion_model("grid"), MotionModelKind::grid);
  EXPECT_EQ(parse_motion_model("turtlebot"), MotionModelKind::turtlebot);
  EXPECT_FALSE(parse_motion_model("Grid").has_value());
  EXPECT_EQ(motion_model_name(MotionModelKind::turtlebot), "turtlebot");
}

TEST(GridModel, HasThePapersFivePrimitivesHLRUD) {
  ASSERT_EQ(grid_model().primitives().size(), 5U);
  std::set<std::string_view> names;
  for (const Primitive& p : grid_model().primitives()) {
    names.insert(grid_model().name(p));
    EXPECT_TRUE(grid_model().precondition({{3, 3}, Heading::south}, p));
  }
  EXPECT_EQ(names, (std::set<std::string_view>{"H", "L", "R", "U", "D"}));
  const RobotState s{{3, 3}, Heading::north};
  EXPECT_EQ(grid_model().post(s, {Action::move, Heading::west}).cell, (Cell{2, 3}));   // L
  EXPECT_EQ(grid_model().post(s, {Action::move, Heading::north}).cell, (Cell{3, 2}));  // U
  EXPECT_EQ(grid_model().post(s, {Action::move, Heading::west}).heading, Heading::north);
  EXPECT_FALSE(grid_model().precondition(s, {Action::rotate_left, Heading::north}));
}

TEST(TurtlebotModel, HasTwelvePrimitivesOverFourHeadingsPlusWait) {
  ASSERT_EQ(turtlebot_model().primitives().size(), 13U);
  std::set<std::string_view> names;
  for (const Primitive& p : turtlebot_model().primitives()) {
    names.insert(turtlebot_model().name(p));
  }
  EXPECT_EQ(names.size(), 13U);
  for (Heading h : kHeadings) {
    const RobotState s{{5, 5}, h};
    const auto app = turtlebot_model().applicable(s);
    ASSERT_EQ(app.size(), 4U);
    EXPECT_EQ(app[0].action, Action::wait);
    for (const Primitive& p : turtlebot_model().primitives()) {
      const bool listed = std::find(app.begin(), app.end(), p) != app.end();
      EXPECT_EQ(turtlebot_model().precondition(s, p), listed);
    }
  }
}

TEST(TurtlebotModel, ForwardFollowsTheHeadingAndRotationsStayInPlace) {
  const RobotState s{{5, 5}, Heading::east};
  EXPECT_EQ(turtlebot_model().post(s, {Action::move, Heading::east}),
            (RobotState{{6, 5}, Heading::east}));
  EXPECT_EQ(turtlebot_model().post(s, {Action::rotate_left, Heading::east}),
            (RobotState{{5, 5}, Heading::north}));
  EXPECT_EQ(turtlebot_model().post(s, {Action::rotate_right, Heading::east}),
            (RobotState{{5, 5}, Heading::south}));
  EXPECT_FALSE(turtlebot_model().precondition(s, {Action::move, Heading::north}));
}

TEST(MotionModels, IntermediateCellsAreTheCellsLeftAndEntered) {
  for (const MotionModel* m : {&grid_model(), &turtlebot_model()}) {
    for (Heading h : kHeadings) {
      const RobotState s{{4, 4}, h};
      for (const Primitive& p : m->applicable(s)) {
        const SweptCells swept = m->intermediate(s, p);
        const RobotState next = m->post(s, p);
        ASSERT_GE(swept.count, 1U);
        EXPECT_EQ(swept.cells[0], s.cell);
        EXPECT_EQ(swept.span().back(), next.cell);
        EXPECT_EQ(swept.count, p.action == Action::move ? 2U : 1U);
      }
    }
  }
}

TEST(MotionModels, PrimitiveBetweenRecoversEveryApplicablePrimitive) {
  for (const MotionModel* m : {&grid_model(), &turtlebot_model()}) {
    for (Heading h : kHeadings) {
      const RobotState s{{4, 4}, h};
      for (const Primitive& p : m->applicable(s)) {
        const auto found = m->primitive_between(s, m->post(s, p));
        ASSERT_TRUE(found.has_value());
        EXPECT_EQ(m->post(s, *found), m->post(s, p));
      }
      // Two cells away, or a diagonal, is no primitive.
      EXPECT_FALSE(m->primitive_between(s, {{6, 4}, h}).has_value());
      EXPECT_FALSE(m->primitive_between(s, {{5, 5}, h}).has_value());
    }
  }
  // A turtlebot cannot move sideways or backwards, nor turn 180 degrees.
  const RobotState s{{4, 4}, Heading::north};
  EXPECT_FALSE(turtlebot_model().primitive_between(s, {{5, 4}, Heading::north}).has_value());
  EXPECT_FALSE(turtlebot_model().primitive_between(s, {{4, 5}, Heading::north}).has_value());
  EXPECT_FALSE(turtlebot_model().primitive_between(s, {{4, 4}, Heading::south}).has_value());
  EXPECT_FALSE(turtlebot_model().primitive_between(s, {{4, 3}, Heading::east}).has_value());
  // Under grid the heading is ignored.
  EXPECT_TRUE(grid_model().primitive_between(s, {{5, 4}, Heading::south}).has_value());
}

TEST(Collisions, SharedCellSwapAndFollowingAllCollide) {
  const auto move = [](Cell from, Heading h) {
    return grid_model().intermediate({from, Heading::north}, {Action::move, h});
  };
  const auto hold = [](Cell at) {
    return grid_model().intermediate({at, Heading::north}, {Action::wait, Heading::north});
  };
  // Two robots entering one cell.
  EXPECT_TRUE(sweeps_collide(move({0, 0}, Heading::east), move({2, 0}, Heading::west)));
  // A swap.
  EXPECT_TRUE(sweeps_collide(move({0, 0}, Heading::east), move({1, 0}, Heading::west)));
  // Following into the cell being vacated.
  EXPECT_TRUE(sweeps_collide(move({0, 0}, Heading::east), move({1, 0}, Heading::east)));
  // Moving onto a waiting robot.
  EXPECT_TRUE(sweeps_collide(move({0, 0}, Heading::east), hold({1, 0})));
  // Side by side in parallel is fine, and so is a robot two cells behind.
  EXPECT_FALSE(sweeps_collide(move({0, 0}, Heading::east), move({0, 1}, Heading::east)));
  EXPECT_FALSE(sweeps_collide(move({0, 0}, Heading::east), move({2, 0}, Heading::east)));
  EXPECT_FALSE(sweeps_collide(hold({0, 0}), hold({1, 0})));
}

TEST(Costs, PerActionAndValidated) {
  const MotionModel m(MotionModelKind::turtlebot, {.move = 1.5, .rotate = 0.5, .wait = 0.1});
  EXPECT_DOUBLE_EQ(m.cost({Action::move, Heading::north}), 1.5);
  EXPECT_DOUBLE_EQ(m.cost({Action::rotate_left, Heading::north}), 0.5);
  EXPECT_DOUBLE_EQ(m.cost({Action::rotate_right, Heading::west}), 0.5);
  EXPECT_DOUBLE_EQ(m.cost({Action::wait, Heading::north}), 0.1);
  EXPECT_NE(test::error_message<Error>([] {
              MotionModel(MotionModelKind::grid, {.move = -1.0});
            }).find("move cost"),
            std::string::npos);
  EXPECT_FALSE(test::error_message<Error>([] {
                 MotionModel(MotionModelKind::grid, {.rotate = std::nan("")});
               }).empty());
}

}  // namespace
}  // namespace rhocop
