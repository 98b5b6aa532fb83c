// The libFuzzer entry of every target: fuzz/CMakeLists.txt builds it once
// per target with RHOCOP_FUZZ_EXERCISE naming that target's function in
// fuzz/exercises.hpp. A target accepts only the errors the library
// documents (rhocop::Error and its subclasses); anything else escaping, or
// any sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "exercises.hpp"
#include "rhocop/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    rhocop::fuzz::RHOCOP_FUZZ_EXERCISE(bytes);
  } catch (const rhocop::Error&) {
    // A documented rejection of bad input.
  }
  return 0;
}
