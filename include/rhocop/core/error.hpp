#pragma once
/// @file
/// The exceptions the library throws. Library code never prints or exits:
/// it throws one of these, and the CLI turns it into a message and a status.

#include <stdexcept>
#include <string>

namespace rhocop {

/// Base of every error rhocop reports: bad input, an impossible parameter,
/// an unreadable file, a limit exceeded. what() is a complete, one-line
/// message that names the problem.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Malformed content of a file or text, located by source, line and column
/// (1-based; 0 when not applicable). what() reads "SOURCE:LINE:COL: message".
class ParseError : public Error {
 public:
  ParseError(std::string source, int line, int column, const std::string& message);

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] int line() const noexcept { return line_; }
  [[nodiscard]] int column() const noexcept { return column_; }
  /// The message without the location prefix.
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

 private:
  std::string source_;
  int line_;
  int column_;
  std::string detail_;
};

/// A file that cannot be opened, read, written or created (missing, a
/// folder, no permission, changed while read); the message names it.
class FileError : public Error {
 public:
  using Error::Error;
};

/// A request beyond one of the limits of <rhocop/core/limits.hpp>; the
/// message names the limit.
class LimitError : public Error {
 public:
  using Error::Error;
};

}  // namespace rhocop
