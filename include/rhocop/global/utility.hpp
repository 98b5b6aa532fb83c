#pragma once
/// @file
/// What a cell is worth to the planner in a horizon: Eq. 9-10 and the
/// potential field of Section IV-C2.

#include <optional>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// The weights of Eq. 10 (Table IV's strategies; MLM, the paper's default,
/// is w_U = 0.5, w_V = 0.1, w_C = 0.5).
struct UtilityWeights {
  double unexplored = 0.5;  ///< w_U
  double visible = 0.1;     ///< w_V
  double covered = 0.5;     ///< w_C
};

/// Eq. 9-10 over the whole map, indexed (y, x): 0 for a covered cell
/// (9b); for a visible free cell (9c), u_w = w_U n_U + w_V n_V + w_C n_C
/// over its 8 neighbours in the map, n_V counting visible free cells and
/// known obstacles counting nothing; 0 elsewhere. Unexplored and obstacle
/// cells (9a) are not priced at -M but forbidden when the cluster problem is
/// built, which is the limit M -> infinity and keeps robots off them.
[[nodiscard]] GridArray<double> cell_utilities(const GlobalView& view,
                                               const UtilityWeights& weights);

/// How many of the 8 neighbours of `c` lie beyond the map or are known
/// obstacles: the boundary that a sweep can follow.
[[nodiscard]] int boundary_neighbours(const GlobalView& view, Cell c) noexcept;

/// An isolated cell: visible, free, and every free 4-neighbour covered.
[[nodiscard]] bool is_isolated(const GlobalView& view, Cell c) noexcept;

/// A surrounded robot: every known-free 4-neighbour of its cell covered.
[[nodiscard]] bool is_surrounded(const GlobalView& view, Cell robot) noexcept;

/// IV-C2, isolated cells: a circular field of radius `radius` around each
/// isolated cell raises every covered cell within it to at least
/// strength * (1 - d / (radius + 1)), d the Euclidean distance, and the
/// isolated cell itself to at least strength * (radius + 1), so that the
/// field peaks on the cell (docs/paper-mapping.md).
void add_isolated_cell_fields(const GlobalView& view, GridArray<double>& utility, int radius,
                              double strength);

/// What a guided robot heads for.
enum class GuidanceTarget : std::uint8_t {
  visible,   ///< the nearest visible free cell (the paper's surrounded robots)
  frontier,  ///< the nearest visible free cell or unexplored cell
};

/// The shortest 4-connected paths from `from` through known-free cells that
/// `blocked` does not mark (indexed (y, x), or empty) to its `count`
/// nearest target cells, nearest first; an unexplored target is entered
/// from a known-free neighbour. Each path excludes `from` and ends at its
/// target.
[[nodiscard]] std::vector<std::vector<Cell>> paths_to_nearest_targets(
    const GlobalView& view, Cell from, GuidanceTarget target,
    const GridArray<std::uint8_t>& blocked, std::size_t count);

/// Guidance for a horizon: for each robot that `guided` marks, a path to a
/// target. With `exclusive`, robot-target pairs are taken in order of path
/// length, each robot and target at most once, a robot's target of the last
/// horizon (`previous`, may be empty) counting as 30 % nearer so that
/// assignments do not flip back and forth; a robot left without a target
/// of its own heads for its nearest. Without `exclusive`, every robot heads
/// for its nearest target.
[[nodiscard]] std::vector<std::optional<std::vector<Cell>>> assign_guidance(
    const GlobalView& view, std::span<const Cell> positions, std::span<const std::uint8_t> guided,
    GuidanceTarget target, const GridArray<std::uint8_t>& blocked,
    std::span<const std::optional<Cell>> previous, bool exclusive);

/// IV-C2, surrounded robots: raises the first `horizon` covered cells of
/// `path` to at least strength * (1 + k / horizon), k = 1, 2, ... along
/// it, so that every step along the path pays for its motion and going
/// further pays more.
void add_path_field(const GlobalView& view, GridArray<double>& utility, std::span<const Cell> path,
                    int horizon, double strength);

}  // namespace rhocop
