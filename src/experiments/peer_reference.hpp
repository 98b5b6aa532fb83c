#pragma once
/// @file
/// The online peer planner's configurations: its own starts and its
/// numbers on them (the `peer` suite of `rhocop bench`, issue 11).

#include <span>

#include "rhocop/experiments/suites.hpp"

namespace rhocop::peer {

struct PeerConfiguration {
  const char* map = "";
  int robots = 0;
  PeerRow numbers;
  const char* starts = "";  ///< a starts file's text, one robot a line
};

[[nodiscard]] std::span<const PeerConfiguration> configurations() noexcept;

}  // namespace rhocop::peer
