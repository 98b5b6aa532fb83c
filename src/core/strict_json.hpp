#pragma once
/// @file
/// Reading JSON as the run format's rule 6 wants it: strict, shallow, and
/// with messages that quote a value briefly.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rhocop::detail {

/// Objects and arrays nest at most this deep in the files rhocop reads
/// (a record needs five levels, a cluster problem four).
inline constexpr int kMaxJsonDepth = 32;

/// Parses `text` (named `source` in messages) as one JSON document. Throws
/// ParseError at the line and column of a syntax error, a NUL byte, a key
/// that appears twice in one object, or nesting deeper than kMaxJsonDepth;
/// JSON has no NaN or Infinity, so neither is ever a number here.
[[nodiscard]] nlohmann::json parse_strict_json(std::string_view text, const std::string& source);

/// parse_strict_json, building the document through `keep`, the JSON
/// library's parser callback: a value it declines is left out, so that a
/// reader can take a long list one element at a time.
[[nodiscard]] nlohmann::json parse_strict_json(std::string_view text, const std::string& source,
                                               const nlohmann::json::parser_callback_t& keep);

/// `value` when it is a JSON integer that std::int64_t holds, else
/// nullopt: a fraction, an unsigned value past INT64_MAX or no number at
/// all, which a plain get<>() would truncate, wrap or convert undefinedly.
[[nodiscard]] std::optional<std::int64_t> json_integer(const nlohmann::json& value);

/// `value` as JSON text, cut to about 40 characters: for messages.
[[nodiscard]] std::string brief(const nlohmann::json& value);

/// 1-based line and column of a byte offset in `text`.
[[nodiscard]] std::pair<int, int> line_and_column(std::string_view text, std::size_t offset);

}  // namespace rhocop::detail
