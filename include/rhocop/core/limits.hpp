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
/// Largest run record read (validate, render, a bench's results), in bytes:
/// a record grows with robots x steps (1024 x 1024 cells with 4096 robots
/// wrote 216 MiB), and checking one takes about 12 times its size in memory.
inline constexpr std::int64_t kMaxRecordBytes = std::int64_t{1} << 30;
/// Most robots in a starts file or a mission.
inline constexpr int kMaxRobots = 1 << 14;
/// Longest range of the range finder, in cells.
inline constexpr int kMaxSensorRange = 64;
/// Longest planning horizon L, in time steps.
inline constexpr int kMaxHorizon = 64;
/// Most robots in one cluster problem.
inline constexpr int kMaxClusterRobots = 256;
/// Most (state, step) pairs of a cluster problem: box cells x headings x
/// (L + 1). The exact planners' tables grow with it (branch and bound keeps
/// 40 bytes a pair: 2^23 pairs are 320 MiB).
inline constexpr std::int64_t kMaxPlanningStates = std::int64_t{1} << 23;
/// Most Boolean state variables the Z3 encoding may create; beyond, the
/// Z3 planner answers with an error and the all-wait plan.
inline constexpr std::int64_t kMaxZ3StateVariables = std::int64_t{1} << 20;

}  // namespace rhocop::limits
