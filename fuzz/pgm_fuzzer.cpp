// Fuzzes the PGM (P2 and P5) occupancy parser.
#include "fuzz_target.hpp"
#include "rhocop/workspace/map_loaders.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rhocop::fuzz::run_parser(data, size, [](std::string_view bytes) {
    (void)rhocop::parse_pgm_occupancy(bytes, "fuzz.pgm", rhocop::OccupancyThresholds{});
  });
}
