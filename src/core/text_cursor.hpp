#pragma once
// Line splitting and number parsing shared by the text loaders.

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace rhocop::detail {

/// The lines of `text`, without their '\n' or "\r\n" endings.
inline std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

/// Whitespace-separated words of a line with their 1-based columns.
struct Word {
  std::string_view text;
  int column;
};

inline std::vector<Word> split_words(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') {
      ++i;
    }
    if (i > start) {
      words.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
  }
  return words;
}

/// A decimal integer that fills the whole of `s`, else std::nullopt.
template <typename Int>
std::optional<Int> parse_integer(std::string_view s) {
  Int value{};
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ec != std::errc{} || ptr != end || s.empty()) {
    return std::nullopt;
  }
  return value;
}

/// True for a byte a message may show as it is: printable ASCII.
inline bool printable_byte(unsigned char u) {
  return u >= 0x20 && u < 0x7f;
}

/// Text read from a file, quoted for a message: printable ASCII as it is,
/// any other byte as \xNN, and at most `max_chars` characters of the text
/// before "...", so that a binary or huge token cannot garble the message.
inline std::string quoted_text(std::string_view text, std::size_t max_chars = 40) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i == max_chars) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(text[i]);
    out += printable_byte(u) ? std::string(1, text[i]) : fmt::format("\\x{:02x}", u);
  }
  return out + "'";
}

/// A printable rendering of one byte for messages: 'x' or \xNN.
inline std::string quoted_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (printable_byte(u)) {
    return fmt::format("'{}'", c);
  }
  return fmt::format("byte 0x{:02x}", u);
}

}  // namespace rhocop::detail
