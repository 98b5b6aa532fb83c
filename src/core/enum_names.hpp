#pragma once
/// @file
/// An enumeration's names in one table, from which its name, its parse
/// and the list of its names (for command-line choices, and for messages
/// through fmt::join) all come: a value added to the table is known
/// everywhere at once.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace rhocop::detail {

template <typename Enum, std::size_t N>
class EnumNames {
 public:
  using Entry = std::pair<Enum, std::string_view>;

  constexpr explicit EnumNames(std::array<Entry, N> table) : table_(table) {}

  /// The value's name; every value is in the table, the last entry's
  /// name stands for one that is not (a cast from a bad integer).
  [[nodiscard]] constexpr std::string_view name(Enum value) const noexcept {
    for (const auto& [v, n] : table_) {
      if (v == value) {
        return n;
      }
    }
    return table_.back().second;
  }

  /// The value called `name`; std::nullopt for any other text.
  [[nodiscard]] constexpr std::optional<Enum> parse(std::string_view name) const noexcept {
    for (const auto& [v, n] : table_) {
      if (n == name) {
        return v;
      }
    }
    return std::nullopt;
  }

  /// The names in the table's order.
  [[nodiscard]] std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    out.reserve(N);
    for (const auto& entry : table_) {
      out.push_back(entry.second);
    }
    return out;
  }

 private:
  std::array<Entry, N> table_;
};

}  // namespace rhocop::detail
