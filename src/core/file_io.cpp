#include "rhocop/core/file_io.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "rhocop/core/error.hpp"

namespace rhocop {

std::string read_file(const std::filesystem::path& path, std::int64_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw FileError(fmt::format("{}: cannot open: no such file", name));
  }
  if (fs::is_directory(status)) {
    throw FileError(fmt::format("{}: cannot read: is a directory", name));
  }
  if (!fs::is_regular_file(status)) {
    throw FileError(fmt::format("{}: cannot read: not a regular file", name));
  }
  const auto size = fs::file_size(path, ec);
  if (ec) {
    throw FileError(fmt::format("{}: cannot read: {}", name, ec.message()));
  }
  if (size > static_cast<std::uintmax_t>(max_bytes)) {
    throw LimitError(
        fmt::format("{}: file is {} bytes, over the limit of {} bytes", name, size, max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw FileError(fmt::format("{}: cannot open: {}", name, std::strerror(errno)));
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    throw FileError(fmt::format("{}: cannot read: file changed while being read", name));
  }
  return bytes;
}

void write_file(const std::filesystem::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw FileError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
  }
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) {
    throw FileError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path part = path;
  part += fmt::format(".part-{}-{}", ::getpid(), counter++);
  write_file(part, content);
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::filesystem::remove(part, ec);
    throw FileError(fmt::format("{}: cannot write: {}", path.string(), ec.message()));
  }
}

std::string path_for_record(const std::string& path, const std::filesystem::path& record) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (path.empty() || p.is_absolute() || !std::filesystem::exists(p, ec)) {
    return path;
  }
  const auto folder = std::filesystem::absolute(record).parent_path().lexically_normal();
  const auto relative = std::filesystem::absolute(p).lexically_normal().lexically_relative(folder);
  return relative.empty() ? path : relative.generic_string();
}

std::filesystem::path path_in_record(const std::string& named,
                                     const std::filesystem::path& record) {
  std::filesystem::path p(named);
  std::error_code ec;
  if (named.empty() || p.is_absolute()) {
    return p;
  }
  const auto beside = std::filesystem::absolute(record).parent_path() / p;
  return std::filesystem::exists(beside, ec) ? beside.lexically_normal() : p;
}

void create_folder(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) {
    throw FileError(fmt::format("{}: cannot create the folder: {}", path.string(), ec.message()));
  }
}

}  // namespace rhocop
