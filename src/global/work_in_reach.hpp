#pragma once
/// @file
/// What the working robots can still reach: the cells worth reaching
/// (visible free cells and the frontier of the exploration), how far the
/// team stands from them, and how many it can reach. Livelock detection
/// and dropping (IV-C1) ask these.
#include <cstdint>
#include <span>

#include "rhocop/core/types.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// The robots' summed steps to their nearest cells worth reaching, through
/// known-free cells that `blocked` does not mark; a robot with none in
/// reach counts nothing.
std::int64_t distance_to_work(const GlobalView& view, std::span<const Cell> robots,
                              const GridArray<std::uint8_t>& blocked);

/// How many cells worth reaching the robots at `sources` can reach through
/// known-free cells that `blocked` does not mark.
std::int64_t reachable_worth(const GlobalView& view, std::span<const Cell> sources,
                             const GridArray<std::uint8_t>& blocked);

}  // namespace rhocop
