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

/// Writes `content` to a file beside `path`, then renames it over `path`:
/// a reader, or another process writing the same file, sees the old
/// content or the new, never a part. Throws Error naming the file when it
/// cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// How a record written to `record` names the file `path`: relative to the
/// record's own folder when `path` is relative, so that a record and its
/// map can be moved, and read from anywhere, together; an absolute path
/// (or a name such as "<default>" that is no file) as it is.
[[nodiscard]] std::string path_for_record(const std::string& path,
                                          const std::filesystem::path& record);

/// The file a record at `record` means by `named`: relative to the
/// record's folder when that file exists, else `named` as it is (relative
/// to the working folder, as records written before path_for_record did).
[[nodiscard]] std::filesystem::path path_in_record(const std::string& named,
                                                   const std::filesystem::path& record);

/// Creates the folder `path` and its parents where missing. Throws Error
/// naming the folder when it cannot.
void create_folder(const std::filesystem::path& path);

}  // namespace rhocop
