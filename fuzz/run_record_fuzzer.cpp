// Fuzzes the rhocop-run/1 validator against a fixed 8 x 8 map.
#include "fuzz_target.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/generators.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rhocop::WorkspaceGrid truth = rhocop::make_empty_workspace(8, 8);
  return rhocop::fuzz::run_parser(
      data, size, [](std::string_view text) { (void)rhocop::validate_run_record(text, truth); });
}
