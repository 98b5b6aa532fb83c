#pragma once
// Checking that a call throws the right rhocop error with a useful message.

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace rhocop::test {

/// The what() of the E that `f` throws; a test failure (and "") when it
/// throws nothing or something else.
template <typename E, typename F>
std::string error_message(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "threw nothing";
  return {};
}

}  // namespace rhocop::test
