#include "rhocop/core/error.hpp"

#include <fmt/format.h>

#include <utility>

namespace rhocop {
namespace {

std::string located(const std::string& source, int line, int column, const std::string& message) {
  if (line <= 0) {
    return fmt::format("{}: {}", source, message);
  }
  if (column <= 0) {
    return fmt::format("{}:{}: {}", source, line, message);
  }
  return fmt::format("{}:{}:{}: {}", source, line, column, message);
}

}  // namespace

ParseError::ParseError(std::string source, int line, int column, const std::string& message)
    : Error(located(source, line, column, message)),
      source_(std::move(source)),
      line_(line),
      column_(column),
      detail_(message) {}

}  // namespace rhocop
