#pragma once
/// @file
/// Reading whole input files with the size checked before anything is read.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "rhocop/core/limits.hpp"

namespace rhocop {

/// The bytes of `path`. Throws Error naming the file when it cannot be
/// opened, is not a regular file or cannot be read, and LimitError when it
/// is larger than `max_bytes`.
[[nodiscard]] std::string read_file(const std::filesystem::path& path,
                                    std::int64_t max_bytes = limits::kMaxFileBytes);

/// Writes `content` to `path`, replacing it. Throws Error naming the file
/// when it cannot be written.
void write_file(const std::filesystem::path& path, std::string_view content);

/// Creates the folder `path` and its parents where missing. Throws Error
/// naming the folder when it cannot.
void create_folder(const std::filesystem::path& path);

}  // namespace rhocop
