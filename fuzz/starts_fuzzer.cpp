// Fuzzes the starts-file parser and the check of starts against a map.
#include "fuzz_target.hpp"
#include "rhocop/motion/starts.hpp"
#include "rhocop/workspace/default_workspace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rhocop::WorkspaceGrid grid = rhocop::default_workspace();
  return rhocop::fuzz::run_parser(data, size, [](std::string_view text) {
    const auto starts = rhocop::parse_starts(text, "fuzz.starts");
    rhocop::check_starts(starts, grid, "fuzz.starts");
  });
}
