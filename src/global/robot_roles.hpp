#pragma once
/// @file
/// Which robots move: who can still work (the team's stock), the active and
/// dormant robots of a cluster (IV-A4), and dropping (IV-C1, Eq. 14).
#include <optional>
#include <span>
#include <vector>

#include "rhocop/core/random.hpp"
#include "rhocop/core/types.hpp"
#include "rhocop/global/clustering.hpp"
#include "rhocop/global/global_planner.hpp"
#include "rhocop/views/global_view.hpp"

namespace rhocop {

/// Who can still work this horizon.
struct TeamStock {
  std::vector<bool> broken;               ///< failed now and not dropped before
  std::vector<bool> gone;                 ///< dropped or failed
  std::vector<std::uint8_t> operational;  ///< 1 for neither
  /// Cells of dropped and failed robots: obstacles for good, for paths and
  /// clusters alike.
  GridArray<std::uint8_t> blocked;
};

/// The team as a horizon finds it: the robots `failed` now and not
/// `dropped` before are broken, both kinds gone, the cells of the gone
/// blocked.
TeamStock take_stock(const GlobalView& view, std::span<const Cell> positions,
                     const std::vector<bool>& dropped, std::span<const int> failed);

/// IV-A4: of a cluster's robots, N = ceil(rho_active nu / L) are active,
/// nu being the cells of the box worth something; those with most such
/// cells in their (2 L_min + 1)-square first, ties to the lower id.
ClusterAssignment assign_roles(const BoxedCluster& c, const GlobalView& view,
                               const GridArray<double>& utility, std::span<const Cell> positions,
                               const std::vector<std::optional<Cell>>& first_step, int lmin,
                               double rho_active, int length, bool all_active);

/// IV-C1: the first of `candidates` whose cell, held still for good, cuts
/// no other operational robot off from a cell still worth reaching; none
/// when every candidate would, or when only one robot is left (`gone`:
/// robots already dropped or failed).
std::optional<int> safe_to_drop(const GlobalView& view, std::span<const Cell> positions,
                                const std::vector<bool>& gone,
                                const GridArray<std::uint8_t>& dropped_cells,
                                std::span<const int> candidates);

/// IV-C1, Eq. 14 (the caller checks kappa): one dormant robot, drawn from
/// the seeded generator, is dropped for good if holding it still cuts
/// nobody off (safe_to_drop).
void drop_one_dormant(const GlobalView& view, std::span<const Cell> positions, HorizonPlan& plan,
                      TeamStock& team, Rng& rng, std::vector<bool>& dropped);

}  // namespace rhocop
