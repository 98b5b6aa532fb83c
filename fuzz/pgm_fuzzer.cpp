// libFuzzer entry for the pgm target: fuzz/exercises.hpp says what is done
// with each input.
#include "exercises.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rhocop::fuzz::run_parser(data, size, rhocop::fuzz::exercise_pgm);
}
