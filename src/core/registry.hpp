#pragma once
/// @file
/// Named factories: the planners and guidance policies a mission can be
/// given by name, rhocop's own and those a host program registers.

#include <fmt/format.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rhocop/core/error.hpp"

namespace rhocop::detail {

template <typename T>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>()>;

  /// `what` names the kind in messages ("planner", "guidance"); `builtins`
  /// are rhocop's own, in the order names() lists them.
  Registry(std::string what, std::vector<std::pair<std::string, Factory>> builtins)
      : what_(std::move(what)) {
    for (auto& [name, factory] : builtins) {
      add(std::move(name), std::move(factory));
    }
  }

  /// Throws Error for an empty factory, a name already taken, or a name
  /// that is not 1-64 letters, digits, '-' and '_' (names travel through
  /// configuration files, command lines and records).
  void add(std::string name, Factory factory) {
    if (!factory) {
      throw Error(fmt::format("{} '{}': no factory given", what_, name));
    }
    const bool well_formed =
        !name.empty() && name.size() <= 64 &&
        name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") ==
            std::string::npos;
    if (!well_formed) {
      throw Error(fmt::format("{} name '{}': expected 1-64 letters, digits, '-' or '_'", what_,
                              name.substr(0, 64)));
    }
    const std::scoped_lock lock(mutex_);
    if (factories_.contains(name)) {
      throw Error(fmt::format("{} '{}' is already registered", what_, name));
    }
    order_.push_back(name);
    factories_.emplace(std::move(name), std::move(factory));
  }

  /// The names in the order they were added. Names are never removed, so
  /// the views stay valid for the life of the program.
  [[nodiscard]] std::vector<std::string_view> names() const {
    const std::scoped_lock lock(mutex_);
    std::vector<std::string_view> out;
    for (const std::string& name : order_) {
      out.push_back(factories_.find(name)->first);
    }
    return out;
  }

  /// A new object from the factory called `name`; throws Error naming the
  /// known names when there is none, and when the factory returns nothing.
  [[nodiscard]] std::unique_ptr<T> make(std::string_view name) const {
    Factory factory;
    {
      const std::scoped_lock lock(mutex_);
      const auto it = factories_.find(name);
      if (it == factories_.end()) {
        std::string known;
        for (const std::string& n : order_) {
          known += known.empty() ? n : ", " + n;
        }
        throw Error(fmt::format("unknown {} '{}': expected one of {}", what_, name, known));
      }
      factory = it->second;
    }
    std::unique_ptr<T> made = factory();
    if (!made) {
      throw Error(fmt::format("the factory of {} '{}' returned nothing", what_, name));
    }
    return made;
  }

 private:
  std::string what_;
  mutable std::mutex mutex_;
  std::map<std::string, Factory, std::less<>> factories_;
  std::vector<std::string> order_;
};

}  // namespace rhocop::detail
