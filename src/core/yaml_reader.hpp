#pragma once
// Reading rhocop's YAML files (configurations, team files) with errors that
// name the file, the line and the key; yaml-cpp stays private to src/.

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "core/text_cursor.hpp"
#include "rhocop/core/error.hpp"

namespace rhocop::detail {

/// Parses `text`, a YAML error becoming a ParseError at its line.
inline YAML::Node load_yaml(std::string_view text, const std::string& source) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

/// Runs `read`, turning what yaml-cpp throws while reading (a key that is
/// not text, say) into a ParseError.
template <typename Read>
void read_yaml(const std::string& source, const Read& read) {
  try {
    read();
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

/// Typed look-ups of a mapping's keys, each failing with the key's place.
class YamlReader {
 public:
  explicit YamlReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    const YAML::Mark mark = node.Mark();
    throw ParseError(source_, mark.line + 1, mark.column + 1,
                     fmt::format("{}: {}", detail::quoted_text(key), what));
  }

  void only(const YAML::Node& map, const std::string& where,
            const std::set<std::string>& keys) const {
    if (!map.IsMap()) {
      fail(map, where, "expected a mapping");
    }
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!keys.contains(key)) {
        fail(entry.first, key, fmt::format("unknown key{}", where.empty() ? "" : " in " + where));
      }
    }
  }

  void number(const YAML::Node& map, const std::string& key, double& out) const {
    if (const YAML::Node node = map[key]) {
      double v = 0.0;
      if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v)) {
        fail(node, key, "expected a number");
      }
      out = v;
    }
  }

  void integer(const YAML::Node& map, const std::string& key, int& out) const {
    if (const YAML::Node node = map[key]) {
      long long v = 0;
      if (!node.IsScalar() || !YAML::convert<long long>::decode(node, v)) {
        fail(node, key, "expected an integer");
      }
      if (v < -(1LL << 30) || v > (1LL << 30)) {
        fail(node, key, fmt::format("{} is out of range (-2^30 to 2^30)", v));
      }
      out = static_cast<int>(v);
    }
  }

  void flag(const YAML::Node& map, const std::string& key, bool& out) const {
    if (const YAML::Node node = map[key]) {
      bool v = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
        fail(node, key, "expected true or false");
      }
      out = v;
    }
  }

  [[nodiscard]] std::optional<std::string> text(const YAML::Node& map,
                                                const std::string& key) const {
    if (const YAML::Node node = map[key]) {
      if (!node.IsScalar()) {
        fail(node, key, "expected a string");
      }
      return node.Scalar();
    }
    return std::nullopt;
  }

 private:
  const std::string& source_;
};

}  // namespace rhocop::detail
