// Fuzzes the map_server YAML parser.
#include "fuzz_target.hpp"
#include "rhocop/workspace/map_loaders.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rhocop::fuzz::run_parser(data, size, [](std::string_view text) {
    (void)rhocop::parse_ros_map_yaml(text, "fuzz.yaml", "maps");
  });
}
