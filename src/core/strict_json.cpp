#include "core/strict_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "rhocop/core/error.hpp"

namespace rhocop::detail {
namespace {

using nlohmann::json;

/// A first pass over the text that builds nothing: it counts nesting and
/// remembers each open object's keys. The library's SAX parser is not
/// recursive, so hostile nesting cannot exhaust the stack here.
class StrictScan final : public json::json_sax_t {
 public:
  bool null() override { return true; }
  bool boolean(bool /*value*/) override { return true; }
  bool number_integer(number_integer_t /*value*/) override { return true; }
  bool number_unsigned(number_unsigned_t /*value*/) override { return true; }
  bool number_float(number_float_t /*value*/, const string_t& /*text*/) override { return true; }
  bool string(string_t& /*value*/) override { return true; }
  bool binary(binary_t& /*value*/) override { return true; }
  bool start_object(std::size_t /*size*/) override {
    keys_.emplace_back();
    return open();
  }
  bool key(string_t& key) override {
    if (!keys_.back().insert(key).second) {
      problem_ = fmt::format("the key \"{}\" appears twice in one object", key.substr(0, 40));
      return false;
    }
    return true;
  }
  bool end_object() override {
    keys_.pop_back();
    --depth_;
    return true;
  }
  bool start_array(std::size_t /*size*/) override { return open(); }
  bool end_array() override {
    --depth_;
    return true;
  }
  bool parse_error(std::size_t position, const std::string& /*token*/,
                   const nlohmann::detail::exception& e) override {
    position_ = position;
    problem_ = e.what();
    if (const auto at = problem_.find("error: "); at != std::string::npos) {
      problem_ = problem_.substr(at + 7);
    }
    problem_ = "malformed JSON: " + problem_;
    syntax_ = true;
    return false;
  }

  [[nodiscard]] const std::string& problem() const { return problem_; }
  [[nodiscard]] bool syntax() const { return syntax_; }
  [[nodiscard]] std::size_t position() const { return position_; }

 private:
  bool open() {
    if (++depth_ > kMaxJsonDepth) {
      problem_ = fmt::format("objects and arrays nested deeper than {} levels", kMaxJsonDepth);
      return false;
    }
    return true;
  }

  int depth_ = 0;
  std::vector<std::set<std::string>> keys_;
  std::string problem_;
  bool syntax_ = false;
  std::size_t position_ = 0;
};

}  // namespace

std::pair<int, int> line_and_column(std::string_view text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

json parse_strict_json(std::string_view text, const std::string& source) {
  return parse_strict_json(text, source, nullptr);
}

json parse_strict_json(std::string_view text, const std::string& source,
                       const json::parser_callback_t& keep) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    const auto [line, column] = line_and_column(text, nul);
    throw ParseError(source, line, column, "a NUL byte: not JSON text");
  }
  StrictScan scan;
  bool ok = false;
  try {
    ok = json::sax_parse(text, &scan);
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw ParseError(source, 1, 1, fmt::format("malformed JSON: {}", e.what()));
  }
  if (!ok) {
    // A syntax error's position is 1-based, just past the offending byte;
    // the scan is not told where a repeated key or deep nesting is.
    const std::size_t at = scan.syntax() && scan.position() > 0 ? scan.position() - 1 : 0;
    const auto [line, column] = line_and_column(text, at);
    throw ParseError(source, scan.syntax() ? line : 0, scan.syntax() ? column : 0, scan.problem());
  }
  return json::parse(text, keep);
}

std::optional<std::int64_t> json_integer(const nlohmann::json& value) {
  if (value.is_number_unsigned()) {
    const auto u = value.get<std::uint64_t>();
    if (!std::in_range<std::int64_t>(u)) {
      return std::nullopt;
    }
    return static_cast<std::int64_t>(u);
  }
  if (value.is_number_integer()) {
    return value.get<std::int64_t>();
  }
  return std::nullopt;
}

std::string brief(const json& value) {
  constexpr std::size_t kLength = 40;
  if (value.is_structured() && value.size() > kLength) {
    return value.is_array() ? fmt::format("an array of {}", value.size())
                            : fmt::format("an object of {} keys", value.size());
  }
  std::string text = value.dump();
  if (text.size() > kLength) {
    text = text.substr(0, kLength) + "...";
  }
  return text;
}

}  // namespace rhocop::detail
