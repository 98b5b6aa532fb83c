#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <set>

#include "rhocop/core/error.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/workspace/generators.hpp"
#include "test_helpers/errors.hpp"

namespace rhocop {
namespace {

std::set<Cell> observed_cells(const std::vector<CellObservation>& obs) {
  std::set<Cell> out;
  for (const auto& o : obs) {
    out.insert(o.cell);
  }
  return out;
}

/// A random cell of `g` with a random heading, or nullopt when the cell
/// drawn is not free (a trial to skip).
std::optional<RobotState> random_free_pose(const WorkspaceGrid& g, Rng& rng) {
  const Cell at{static_cast<int>(rng.below(static_cast<std::uint64_t>(g.width()))),
                static_cast<int>(rng.below(static_cast<std::uint64_t>(g.height())))};
  if (!g.is_free(at)) {
    return std::nullopt;
  }
  return RobotState{at, kHeadings[rng.below(4)]};
}

/// An independent check of sight: sample the segment between the two
/// centres finely and report whether some sample lies well inside a cell
/// that is not free, other than the two ends (a segment that only grazes a
/// corner passes).
bool samples_cross_an_obstacle(const WorkspaceGrid& g, Cell from, Cell to) {
  const double ax = from.x + 0.5;
  const double ay = from.y + 0.5;
  const double bx = to.x + 0.5;
  const double by = to.y + 0.5;
  const int samples = 4000;
  for (int i = 1; i < samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    const double px = ax + t * (bx - ax);
    const double py = ay + t * (by - ay);
    const double fx = px - std::floor(px);
    const double fy = py - std::floor(py);
    const double margin = 1e-6;
    if (fx < margin || fx > 1 - margin || fy < margin || fy > 1 - margin) {
      continue;  // on a cell boundary: belongs to no single cell
    }
    const Cell c{static_cast<int>(std::floor(px)), static_cast<int>(std::floor(py))};
    if (c != from && c != to && !g.is_free(c)) {
      return true;
    }
  }
  return false;
}

double angle_deg(Heading h, Cell from, Cell to) {
  const Cell d = heading_offset(h);
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  return std::atan2(std::abs(d.x * dy - d.y * dx), d.x * dx + d.y * dy) * 180.0 / std::numbers::pi;
}

TEST(RangeFinder, DefaultsFollowThePaper) {
  EXPECT_EQ(default_range_finder(MotionModelKind::turtlebot).range, 4);
  EXPECT_DOUBLE_EQ(default_range_finder(MotionModelKind::turtlebot).fov_deg, 90.0);
  EXPECT_DOUBLE_EQ(default_range_finder(MotionModelKind::grid).fov_deg, 360.0);
}

TEST(RangeFinder, RejectsImpossibleParameters) {
  EXPECT_FALSE(test::error_message<Error>([] { RangeFinder({.range = -1}); }).empty());
  EXPECT_FALSE(test::error_message<Error>([] { RangeFinder({.range = 1000}); }).empty());
  EXPECT_FALSE(test::error_message<Error>([] { RangeFinder({.fov_deg = 0.0}); }).empty());
  EXPECT_FALSE(test::error_message<Error>([] { RangeFinder({.fov_deg = 361.0}); }).empty());
}

TEST(RangeFinder, SeesTheWholeFieldOfAnEmptyMap) {
  const auto g = make_empty_workspace(21, 21);
  const RangeFinder sensor({.range = 4, .fov_deg = 90.0});
  for (Heading h : kHeadings) {
    const RobotState pose{{10, 10}, h};
    std::vector<CellObservation> obs;
    sensor.observe(g, pose, obs);
    const auto seen = observed_cells(obs);
    EXPECT_EQ(seen.size(), obs.size()) << "a cell reported twice";
    for (int y = 0; y < 21; ++y) {
      for (int x = 0; x < 21; ++x) {
        const Cell c{x, y};
        const int d2 = (x - 10) * (x - 10) + (y - 10) * (y - 10);
        const bool in_field = c == pose.cell || (d2 <= 16 && angle_deg(h, pose.cell, c) <= 45.0);
        EXPECT_EQ(seen.count(c) == 1, in_field) << x << "," << y;
      }
    }
    for (const auto& o : obs) {
      EXPECT_EQ(o.p_obstacle, 0.0);
    }
  }
  // The 90 degree cone of range 4 facing north, with its diagonals.
  const RobotState north{{10, 10}, Heading::north};
  std::vector<CellObservation> obs;
  sensor.observe(g, north, obs);
  const auto seen = observed_cells(obs);
  EXPECT_TRUE(seen.count({10, 6}));
  EXPECT_TRUE(seen.count({12, 8}));  // on the 45 degree edge
  EXPECT_TRUE(seen.count({8, 8}));
  EXPECT_FALSE(seen.count({13, 7}));  // on the edge, but sqrt(18) > 4
  EXPECT_FALSE(seen.count({10, 11}));
  EXPECT_FALSE(seen.count({11, 10}));
  EXPECT_FALSE(seen.count({10, 5}));
}

TEST(RangeFinder, AllRoundSensorIgnoresTheHeading) {
  const auto g = make_empty_workspace(9, 9);
  const RangeFinder sensor(default_range_finder(MotionModelKind::grid));
  std::vector<CellObservation> a;
  std::vector<CellObservation> b;
  sensor.observe(g, {{4, 4}, Heading::north}, a);
  sensor.observe(g, {{4, 4}, Heading::west}, b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 49U);  // cells with dx^2 + dy^2 <= 16
}

TEST(RangeFinder, WallsHideWhatIsBehindThemAndAreSeenThemselves) {
  const auto g = WorkspaceGrid::from_rows({
      ".......",
      "...@...",
      ".......",
      ".......",
  });
  const RangeFinder sensor({.range = 4, .fov_deg = 360.0});
  std::vector<CellObservation> obs;
  sensor.observe(g, {{3, 3}, Heading::north}, obs);
  const auto seen = observed_cells(obs);
  EXPECT_TRUE(seen.count({3, 1}));
  EXPECT_FALSE(seen.count({3, 0}));  // straight behind the obstacle
  for (const auto& o : obs) {
    EXPECT_EQ(o.p_obstacle, (o.cell == Cell{3, 1}) ? 1.0 : 0.0);
  }
}

TEST(RangeFinder, UnknownCellsAreReportedAsNotFreeAndBlockSight) {
  const auto g = WorkspaceGrid::from_rows({"..?.."});
  const RangeFinder sensor({.range = 4, .fov_deg = 360.0});
  std::vector<CellObservation> obs;
  sensor.observe(g, {{0, 0}, Heading::east}, obs);
  const auto seen = observed_cells(obs);
  EXPECT_TRUE(seen.count({2, 0}));
  EXPECT_FALSE(seen.count({3, 0}));
  for (const auto& o : obs) {
    if (o.cell == (Cell{2, 0})) {
      EXPECT_EQ(o.p_obstacle, 1.0);
    }
  }
}

// Section II-B: an obstacle seen in part is seen. Looking down a corridor
// one cell wide with a narrow field of view, the centre rule sees none of
// its walls (each wall cell hides the centre of the next); the face rule
// sees every wall cell in the field, and nothing behind the walls.
TEST(RangeFinder, FaceSightingSeesTheWallsAlongACorridor) {
  const auto g = WorkspaceGrid::from_rows({
      "...........",
      "....@.@....",
      "....@.@....",
      "....@.@....",
      "....@.@....",
      "....@.@....",
      "....@.@....",
      "....@.@....",
  });
  const RobotState pose{{5, 7}, Heading::north};
  const auto sightings = [&](ObstacleSighting s) {
    std::vector<CellObservation> obs;
    RangeFinder({.range = 7, .fov_deg = 45.0, .obstacles = s}).observe(g, pose, obs);
    return observed_cells(obs);
  };
  const std::set<Cell> by_centre = sightings(ObstacleSighting::centre);
  const std::set<Cell> by_face = sightings(ObstacleSighting::face);
  std::set<Cell> walls_in_field;
  const RangeFinder field({.range = 7, .fov_deg = 45.0});
  for (int y = 1; y <= 7; ++y) {
    for (const int x : {4, 6}) {
      if (field.in_field(pose, {x, y})) {
        walls_in_field.insert({x, y});
      }
    }
  }
  ASSERT_GE(walls_in_field.size(), 6U);
  for (const Cell& w : walls_in_field) {
    EXPECT_FALSE(by_centre.count(w)) << "(" << w.x << ", " << w.y << ") by its centre";
    EXPECT_TRUE(by_face.count(w)) << "(" << w.x << ", " << w.y << ") by its face";
  }
  for (const Cell& c : by_face) {
    EXPECT_TRUE(c.x >= 4 && c.x <= 6) << "(" << c.x << ", " << c.y << ") is behind a wall";
  }
}

// The face rule adds obstacles only, each beside a free cell it sees on
// the robot's side; free cells are still seen whole (Section II-B).
TEST(RangeFinderProperties, FaceSightingAddsOnlyObstaclesInFrontOfWhatItSees) {
  for (std::uint64_t seed = 0; seed < 25; ++seed) {
    const auto g =
        make_random_workspace({.width = 17, .height = 13, .obstacle_density = 0.3, .seed = seed});
    Rng rng(seed);
    const RangeFinderParams centre{.range = 2 + static_cast<int>(rng.below(5)),
                                   .fov_deg = 30.0 + 30.0 * static_cast<double>(rng.below(12))};
    RangeFinderParams face = centre;
    face.obstacles = ObstacleSighting::face;
    const RangeFinder by_centres(centre);
    const RangeFinder by_faces(face);
    for (int trial = 0; trial < 12; ++trial) {
      const auto pose = random_free_pose(g, rng);
      if (!pose) {
        continue;
      }
      const Cell at = pose->cell;
      std::vector<CellObservation> by_centre;
      std::vector<CellObservation> by_face;
      by_centres.observe(g, *pose, by_centre);
      by_faces.observe(g, *pose, by_face);
      const std::set<Cell> seen_by_centre = observed_cells(by_centre);
      const std::set<Cell> seen_by_face = observed_cells(by_face);
      for (const Cell& c : seen_by_centre) {
        EXPECT_TRUE(seen_by_face.count(c));
      }
      for (const CellObservation& o : by_face) {
        EXPECT_EQ(o.p_obstacle, g.is_free(o.cell) ? 0.0 : 1.0);
        if (seen_by_centre.count(o.cell)) {
          continue;
        }
        EXPECT_FALSE(g.is_free(o.cell));
        EXPECT_TRUE(by_centres.in_field(*pose, o.cell));
        const int sx = o.cell.x > at.x ? -1 : 1;
        const int sy = o.cell.y > at.y ? -1 : 1;
        const bool in_front = (o.cell.x != at.x && g.is_free({o.cell.x + sx, o.cell.y}) &&
                               !samples_cross_an_obstacle(g, at, {o.cell.x + sx, o.cell.y})) ||
                              (o.cell.y != at.y && g.is_free({o.cell.x, o.cell.y + sy}) &&
                               !samples_cross_an_obstacle(g, at, {o.cell.x, o.cell.y + sy}));
        EXPECT_TRUE(in_front) << "seed " << seed << " sees (" << o.cell.x << "," << o.cell.y
                              << ") from (" << at.x << "," << at.y << ") by no face";
      }
    }
  }
}

TEST(RangeFinder, NamesItsObstacleSightings) {
  for (const ObstacleSighting s : {ObstacleSighting::centre, ObstacleSighting::face}) {
    EXPECT_EQ(parse_obstacle_sighting(obstacle_sighting_name(s)), s);
  }
  EXPECT_FALSE(parse_obstacle_sighting("faces").has_value());
  EXPECT_EQ(RangeFinderParams{}.obstacles, ObstacleSighting::centre);
}

TEST(LineOfSight, ADiagonalPinchBetweenTwoObstaclesIsClosed) {
  const auto g = WorkspaceGrid::from_rows({
      ".@",
      "@.",
  });
  EXPECT_FALSE(line_of_sight(g, {0, 0}, {1, 1}));
  // One obstacle beside the corner does not: a doorway is seen from the
  // diagonal.
  const auto h = WorkspaceGrid::from_rows({
      "..",
      "@.",
  });
  EXPECT_TRUE(line_of_sight(h, {0, 0}, {1, 1}));
  EXPECT_TRUE(line_of_sight(make_empty_workspace(2, 2), {0, 0}, {1, 1}));
}

// Properties on random maps: never through an obstacle, never beyond range
// or outside the field of view, never outside the map; sight is symmetric.
TEST(RangeFinderProperties, OnRandomMaps) {
  for (std::uint64_t seed = 0; seed < 25; ++seed) {
    const auto g =
        make_random_workspace({.width = 17, .height = 13, .obstacle_density = 0.25, .seed = seed});
    Rng rng(seed);
    const int range = 1 + static_cast<int>(rng.below(6));
    const double fov = seed % 3 == 0 ? 360.0 : 45.0 + 45.0 * static_cast<double>(rng.below(6));
    const RangeFinder sensor({.range = range, .fov_deg = fov});
    for (int trial = 0; trial < 12; ++trial) {
      const auto pose = random_free_pose(g, rng);
      if (!pose) {
        continue;
      }
      const Cell at = pose->cell;
      std::vector<CellObservation> obs;
      sensor.observe(g, *pose, obs);
      EXPECT_TRUE(observed_cells(obs).count(at));
      for (const auto& o : obs) {
        ASSERT_TRUE(g.contains(o.cell));
        const int dx = o.cell.x - at.x;
        const int dy = o.cell.y - at.y;
        EXPECT_LE(dx * dx + dy * dy, range * range);
        if (o.cell != at) {
          EXPECT_LE(angle_deg(pose->heading, at, o.cell), fov / 2 + 1e-6);
        }
        EXPECT_FALSE(samples_cross_an_obstacle(g, at, o.cell))
            << "seed " << seed << " sees (" << o.cell.x << "," << o.cell.y << ") from (" << at.x
            << "," << at.y << ") through an obstacle";
        EXPECT_EQ(o.p_obstacle, g.is_free(o.cell) ? 0.0 : 1.0);
      }
    }
    for (int trial = 0; trial < 40; ++trial) {
      const Cell a{static_cast<int>(rng.below(17)), static_cast<int>(rng.below(13))};
      const Cell b{static_cast<int>(rng.below(17)), static_cast<int>(rng.below(13))};
      EXPECT_EQ(line_of_sight(g, a, b), line_of_sight(g, b, a));
      if (line_of_sight(g, a, b)) {
        EXPECT_FALSE(samples_cross_an_obstacle(g, a, b));
      }
    }
  }
}

}  // namespace
}  // namespace rhocop
