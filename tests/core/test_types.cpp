#include <gtest/gtest.h>

#include <unordered_set>

#include "rhocop/core/types.hpp"

namespace rhocop {
namespace {

TEST(Headings, StepsFollowTheRunFormat) {
  EXPECT_EQ(step({5, 5}, Heading::north), (Cell{5, 4}));
  EXPECT_EQ(step({5, 5}, Heading::south), (Cell{5, 6}));
  EXPECT_EQ(step({5, 5}, Heading::east), (Cell{6, 5}));
  EXPECT_EQ(step({5, 5}, Heading::west), (Cell{4, 5}));
}

TEST(Headings, LeftAndRightAreInversesAndFourTurnsComeBack) {
  EXPECT_EQ(turn_left(Heading::north), Heading::west);
  EXPECT_EQ(turn_left(Heading::west), Heading::south);
  EXPECT_EQ(turn_right(Heading::north), Heading::east);
  for (Heading h : kHeadings) {
    EXPECT_EQ(turn_right(turn_left(h)), h);
    EXPECT_EQ(turn_left(turn_left(turn_left(turn_left(h)))), h);
    const Cell d = heading_offset(h);
    EXPECT_EQ(std::abs(d.x) + std::abs(d.y), 1);
  }
}

TEST(Headings, NamesRoundTrip) {
  for (Heading h : kHeadings) {
    EXPECT_EQ(parse_heading(heading_name(h)), h);
  }
  EXPECT_FALSE(parse_heading("n").has_value());
  EXPECT_FALSE(parse_heading("NE").has_value());
  EXPECT_FALSE(parse_heading("").has_value());
}

TEST(CellStateOrder, MostRestrictiveIsLargest) {
  EXPECT_LT(static_cast<int>(CellState::free), static_cast<int>(CellState::unknown));
  EXPECT_LT(static_cast<int>(CellState::unknown), static_cast<int>(CellState::obstacle));
}

TEST(GridRect, InclusiveBoundsAndSetOperations) {
  const GridRect r{2, 3, 4, 7};
  EXPECT_EQ(r.width(), 3);
  EXPECT_EQ(r.height(), 5);
  EXPECT_TRUE(r.contains({2, 3}));
  EXPECT_TRUE(r.contains({4, 7}));
  EXPECT_FALSE(r.contains({5, 7}));
  EXPECT_TRUE(GridRect{}.empty());
  EXPECT_EQ(GridRect{}.united(r), r);
  EXPECT_EQ(r.united(GridRect{0, 0, 2, 3}), (GridRect{0, 0, 4, 7}));
  EXPECT_TRUE(r.intersected(GridRect{5, 0, 9, 9}).empty());
  EXPECT_EQ(r.intersected(GridRect{3, 0, 9, 4}), (GridRect{3, 3, 4, 4}));
  EXPECT_EQ(square_around({1, 1}, 2), (GridRect{-1, -1, 3, 3}));
}

TEST(CellHash, DistinguishesNearbyCells) {
  // A set would hold 1600 cells under any hash, a constant one too: it is
  // the hash values that must differ.
  std::unordered_set<std::size_t> hashes;
  for (int y = -20; y < 20; ++y) {
    for (int x = -20; x < 20; ++x) {
      hashes.insert(std::hash<Cell>{}({x, y}));
    }
  }
  EXPECT_EQ(hashes.size(), 1600U);
}

}  // namespace
}  // namespace rhocop
