// Fuzzes the MovingAI .map parser.
#include "fuzz_target.hpp"
#include "rhocop/workspace/map_loaders.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rhocop::fuzz::run_parser(data, size, [](std::string_view text) {
    const rhocop::WorkspaceGrid grid = rhocop::parse_movingai_map(text, "fuzz.map");
    (void)rhocop::parse_movingai_map(rhocop::format_movingai_map(grid), "round trip");
  });
}
