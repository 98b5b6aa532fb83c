// Every input a fuzzer once crashed on (tests/fuzz_regressions/TARGET/),
// replayed through exactly what that fuzzer does with an input
// (fuzz/exercises.hpp): only rhocop's documented errors may come out.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "exercises.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"

namespace rhocop {
namespace {

TEST(FuzzRegressions, EveryCrashInputGivesADocumentedError) {
  const std::filesystem::path root =
      std::filesystem::path(RHOCOP_TEST_SOURCE_DIR) / "fuzz_regressions";
  int inputs = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    const std::string target = dir.path().filename().string();
    ASSERT_TRUE(fuzz::exercises().contains(target)) << "no fuzz target " << dir.path();
    for (const auto& file : std::filesystem::directory_iterator(dir.path())) {
      ++inputs;
      const std::string bytes = read_file(file.path());
      try {
        fuzz::exercises().at(target)(bytes);
      } catch (const Error&) {
        continue;  // the documented rejection
      } catch (const std::exception& e) {
        ADD_FAILURE() << file.path() << ": " << e.what();
      }
    }
  }
  EXPECT_GE(inputs, 3);
}

// The seed corpus of every target goes through its exercise too: the seeds
// are the inputs the fuzzers start from, so a finding there would be the
// first thing a fuzz run reports.
TEST(FuzzRegressions, EverySeedInputIsHandled) {
  const std::filesystem::path root =
      std::filesystem::path(RHOCOP_TEST_SOURCE_DIR).parent_path() / "fuzz" / "corpus";
  for (const auto& [target, exercise] : fuzz::exercises()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(std::filesystem::is_directory(root / target)) << "no seed corpus for " << target;
    for (const auto& file : std::filesystem::directory_iterator(root / target)) {
      try {
        exercise(read_file(file.path()));
      } catch (const Error&) {
        continue;
      } catch (const std::exception& e) {
        ADD_FAILURE() << file.path() << ": " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace rhocop
