// Fuzzes the YAML mission configuration reader.
#include "fuzz_target.hpp"
#include "rhocop/mission/mission_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rhocop::fuzz::run_parser(data, size, [](std::string_view text) {
    rhocop::MissionParams params;
    rhocop::apply_mission_config(text, "fuzz.yaml", params);
    params.planner.check();
  });
}
