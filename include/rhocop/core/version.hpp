#pragma once
/// @file
/// The library's version, as set in the top-level CMakeLists.txt.

#include <string_view>

namespace rhocop {

/// The version string "X.Y.Z" of the linked library.
[[nodiscard]] std::string_view version() noexcept;

}  // namespace rhocop
