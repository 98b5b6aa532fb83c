#include <gtest/gtest.h>

#include <filesystem>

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

TEST(ReadFile, RefusesADeviceThatIsNoRegularFile) {
  const auto msg = error_message<Error>([] { (void)read_file("/dev/null"); });
  EXPECT_NE(msg.find("/dev/null: cannot read: not a regular file"), std::string::npos) << msg;
}

TEST(WriteFile, NamesTheFileAndTheSystemsReason) {
  test::TempDir dir;
  const auto path = dir.path() / "no-such-folder" / "run.json";
  const auto msg = error_message<Error>([&] { write_file(path, "{}"); });
  EXPECT_NE(msg.find(path.string() + ": cannot write: No such file or directory"),
            std::string::npos)
      << msg;
}

// The rename over a folder fails after the part file was written: the
// error names the file, and no part file is left beside it.
TEST(WriteFileAtomically, LeavesNoPartFileWhenTheRenameFails) {
  test::TempDir dir;
  const auto path = dir.path() / "taken";
  std::filesystem::create_directory(path);
  const auto msg = error_message<Error>([&] { write_file_atomically(path, "{}"); });
  EXPECT_NE(msg.find(path.string() + ": cannot write:"), std::string::npos) << msg;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    files += entry.is_regular_file() ? 1 : 0;
  }
  EXPECT_EQ(files, 0);
}

TEST(WriteFileAtomically, ReplacesTheFileWhole) {
  test::TempDir dir;
  const auto path = dir.write("run.json", "old content, longer than the new");
  write_file_atomically(path, "new");
  EXPECT_EQ(read_file(path), "new");
}

TEST(CreateFolder, NamesAFolderThatCannotBeMadeUnderAFile) {
  test::TempDir dir;
  const auto file = dir.write("plain", "x");
  const auto msg = error_message<Error>([&] { create_folder(file / "runs"); });
  EXPECT_NE(msg.find((file / "runs").string() + ": cannot create the folder:"), std::string::npos)
      << msg;
  create_folder(dir.path() / "a" / "b");
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "a" / "b"));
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
