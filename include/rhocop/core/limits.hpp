#pragma once
/// @file
/// Every bound on what an input can make rhocop allocate or loop over. An
/// input beyond one of them is refused with a LimitError naming it, before
/// anything is allocated.

#include <cstdint>

namespace rhocop::limits {

/// Longest side of a workspace, in cells (or pixels of a map image).
inline constexpr int kMaxMapSide = 1 << 15;
/// Most cells (or image pixels) in a workspace: 2^26, 64 MiB at a byte each.
inline constexpr std::int64_t kMaxMapCells = std::int64_t{1} << 26;
/// Largest map, image or text file read, in bytes.
inline constexpr std::int64_t kMaxFileBytes = std::int64_t{256} << 20;
/// Most robots in a starts file or a mission.
inline constexpr int kMaxRobots = 1 << 14;
/// Longest range of the range finder, in cells.
inline constexpr int kMaxSensorRange = 64;
/// Longest planning horizon L, in time steps.
inline constexpr int kMaxHorizon = 64;
/// Most robots in one cluster problem.
inline constexpr int kMaxClusterRobots = 256;

}  // namespace rhocop::limits
