#include <gtest/gtest.h>

#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/motion/starts.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

using test::error_message;

TEST(Starts, ParsesCellsHeadingsAndComments) {
  const auto starts = parse_starts("# team A\n1 2 E\n\n  3 4   # no heading\r\n5 6 N\n", "s.txt");
  ASSERT_EQ(starts.size(), 3U);
  EXPECT_EQ(starts[0].cell, (Cell{1, 2}));
  EXPECT_EQ(starts[0].heading, Heading::east);
  EXPECT_EQ(starts[0].line, 2);
  EXPECT_EQ(starts[1].cell, (Cell{3, 4}));
  EXPECT_FALSE(starts[1].heading.has_value());
  EXPECT_EQ(starts[2].line, 5);
}

TEST(Starts, MalformedLinesNameTheirLineAndColumn) {
  const auto check = [](const std::string& text, const std::string& where,
                        const std::string& says) {
    const std::string msg = error_message<ParseError>([&] { (void)parse_starts(text, "s.txt"); });
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(says), std::string::npos) << msg;
  };
  check("1 2\n3\n", "s.txt:2:1:", "expected 'x y [H]'");
  check("1 2\n3 4 E 5\n", "s.txt:2:1:", "4 value(s)");
  check("a 2\n", "s.txt:1:1:", "x 'a'");
  check("1 2.5\n", "s.txt:1:3:", "y '2.5'");
  check("1 2 NE\n", "s.txt:1:5:", "heading 'NE'");
  check("1 2 \x1b[2J\n", "s.txt:1:5:", "heading '\\x1b[2J'");
  check("# nothing\n\n", "s.txt:", "no robot");
  check("99999999999 1\n",
        "s.txt:1:1:", "x 99999999999 is outside every map (a side is at most 32768 cells)");
  check("1 -40000\n", "s.txt:1:3:", "y -40000 is outside every map");
  check("1 99999999999999999999\n", "s.txt:1:3:", "not an integer");
}

TEST(Starts, TooManyRobotsIsALimit) {
  std::string text;
  for (int i = 0; i <= limits::kMaxRobots; ++i) {
    text += std::to_string(i) + " 0\n";
  }
  EXPECT_NE(error_message<ParseError>([&] { (void)parse_starts(text, "s.txt"); }).find("limit"),
            std::string::npos);
}

TEST(Starts, CheckRejectsCellsOutsideOnObstaclesOrShared) {
  const auto g = WorkspaceGrid::from_rows({"..@", "?.."});
  check_starts(parse_starts("0 0\n1 1 S\n", "s"), g, "s");
  const auto fails = [&](const std::string& text, const std::string& says) {
    const std::string msg =
        error_message<ParseError>([&] { check_starts(parse_starts(text, "s"), g, "s"); });
    EXPECT_NE(msg.find(says), std::string::npos) << msg;
  };
  fails("0 0\n3 0\n", "s:2: start (3, 0) is outside the 3 x 2 map");
  fails("0 0\n-1 0\n", "outside");
  fails("2 0\n", "s:1: start (2, 0) is on an obstacle cell");
  fails("0 1\n", "on an unknown cell");
  fails("0 0\n1 0\n0 0 E\n", "s:3: start (0, 0) is also the start on line 1");
}

TEST(Starts, LoadsAFile) {
  test::TempDir dir;
  EXPECT_EQ(load_starts(dir.write("s.txt", "1 1\n")).size(), 1U);
  EXPECT_NE(
      error_message<Error>([&] { (void)load_starts(dir.path() / "none.txt"); }).find("none.txt"),
      std::string::npos);
}

}  // namespace
}  // namespace rhocop
