#pragma once
// The shape of every rhocop fuzz target: feed the bytes to one parser and
// accept only the errors the parser documents (rhocop::Error and its
// subclasses). Anything else escaping, or any sanitizer report, is a bug.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rhocop/core/error.hpp"

namespace rhocop::fuzz {

template <typename F>
int run_parser(const std::uint8_t* data, std::size_t size, F&& parse) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    parse(bytes);
  } catch (const rhocop::Error&) {
    // A documented rejection of bad input.
  }
  return 0;
}

}  // namespace rhocop::fuzz
