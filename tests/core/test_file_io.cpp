#include <gtest/gtest.h>

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

using test::error_message;

TEST(ReadFile, ReturnsTheBytes) {
  test::TempDir dir;
  const auto path = dir.write("a.txt", std::string("ab\0cd", 5));
  EXPECT_EQ(read_file(path), std::string("ab\0cd", 5));
}

TEST(ReadFile, NamesAMissingFile) {
  const auto msg = error_message<Error>([] { (void)read_file("/nonexistent/x.map"); });
  EXPECT_NE(msg.find("/nonexistent/x.map"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

TEST(ReadFile, RefusesADirectory) {
  test::TempDir dir;
  const auto msg = error_message<Error>([&] { (void)read_file(dir.path()); });
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
}

TEST(ReadFile, RefusesAFileOverTheLimitBeforeReadingIt) {
  test::TempDir dir;
  const auto path = dir.write("big", std::string(100, 'x'));
  const auto msg = error_message<LimitError>([&] { (void)read_file(path, 99); });
  EXPECT_NE(msg.find("over the limit of 99 bytes"), std::string::npos) << msg;
  EXPECT_EQ(read_file(path, 100).size(), 100U);
}

TEST(ParseError, FormatsTheLocation) {
  EXPECT_STREQ(ParseError("f.map", 3, 7, "bad").what(), "f.map:3:7: bad");
  EXPECT_STREQ(ParseError("f.map", 3, 0, "bad").what(), "f.map:3: bad");
  EXPECT_STREQ(ParseError("f.map", 0, 0, "bad").what(), "f.map: bad");
  const ParseError e("f.map", 3, 7, "bad");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 7);
  EXPECT_EQ(e.detail(), "bad");
}

}  // namespace
}  // namespace rhocop
