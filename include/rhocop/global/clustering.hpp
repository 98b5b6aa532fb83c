#pragma once
/// @file
/// Grouping robots for a horizon (Section IV-A): clusters by proximity,
/// the horizon length, and disjoint bounding boxes.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"

namespace rhocop {

/// IV-A1: robots are the vertices of a graph whose edges join robots at
/// Euclidean distance at most 2 L_min + 1; the connected components are
/// the clusters.
class Clusterer {
 public:
  /// Throws Error unless lmin >= 1.
  explicit Clusterer(int lmin);

  /// The clusters of the robots at `positions` that `operational` marks
  /// non-zero (all when it is empty), as indices into `positions`: each
  /// cluster sorted, clusters ordered by their first robot.
  [[nodiscard]] std::vector<std::vector<int>> cluster(
      std::span<const Cell> positions, std::span<const std::uint8_t> operational = {}) const;

  [[nodiscard]] double max_edge() const noexcept { return 2.0 * lmin_ + 1.0; }

 private:
  int lmin_;
};

/// IV-A2: L(0) = L_min; afterwards L = L_min when rho <= |C|max, else
/// L_min + rho - |C|max.
class HorizonEstimator {
 public:
  /// Throws Error unless lmin >= 1 and rho_cluster >= 1.
  HorizonEstimator(int lmin, int rho_cluster);

  [[nodiscard]] int horizon(int horizon_index, int largest_cluster) const noexcept;

 private:
  int lmin_;
  int rho_;
};

/// A cluster with its bounding box (IV-A3).
struct BoxedCluster {
  std::vector<int> robots;  ///< indices of the robots, sorted
  GridRect box;             ///< inclusive; disjoint from every other cluster's box
};

/// IV-A3: a (2 L_min + 1)-square around each robot, the smallest box around
/// a cluster's squares, clipped to the map; clusters whose boxes overlap are
/// merged until the boxes are disjoint, so that clusters cannot collide.
/// The result is ordered by each cluster's first robot.
[[nodiscard]] std::vector<BoxedCluster> bound_clusters(std::vector<std::vector<int>> clusters,
                                                       std::span<const Cell> positions, int lmin,
                                                       const GridRect& map);

/// Widens each box, one cell at a time on each side in turn, toward the
/// smallest box around its robots' (2 `radius` + 1)-squares (clipped to
/// the map), as far as it stays disjoint from every other box. With
/// `radius` the horizon length L, a robot far from the others can use its
/// whole horizon: a box of L_min around it stops it after L_min steps of
/// an L-step plan. Clusters are grown in their order, so the result is
/// deterministic. rhocop's addition (the paper's boxes are L_min-squares).
/// A cluster of more than `max_robots` robots keeps its box (the others
/// still grow round it): a larger box can make a crowd's problem one its
/// solve budget no longer finishes.
void grow_boxes(std::vector<BoxedCluster>& clusters, std::span<const Cell> positions, int radius,
                const GridRect& map,
                std::size_t max_robots = std::numeric_limits<std::size_t>::max());

/// Cuts every cluster of more than `max_robots` robots in two, again and
/// again: its box is split across its longer side (the other when every
/// robot is in one row or column) through the median robot, each robot
/// going with the half its cell is in. The halves stay inside the box, so
/// every box is still disjoint from every other. rhocop's addition: the
/// paper merges clusters without limit, and robots placed densely at
/// random over a large map merge into a few huge clusters. With
/// `across_short_side` each box is split across its shorter side first:
/// the planner does so in every other horizon while no robot moves, since
/// a cut can deadlock a dense team (the last cell on one side of it, in a
/// dead end whose only way in holds a robot of the other side). A cut
/// goes between the robots at the coordinate nearest the median, or with
/// `cut_shift` k at the k-th next nearest (cyclically): the planner moves
/// the cuts on as a stall lasts, since a dead end cut off from its way in
/// under both orientations stays cut off until a cut moves. Throws Error
/// unless max_robots >= 1 and cut_shift >= 0.
[[nodiscard]] std::vector<BoxedCluster> split_clusters(std::vector<BoxedCluster> clusters,
                                                       std::span<const Cell> positions,
                                                       int max_robots,
                                                       bool across_short_side = false,
                                                       int cut_shift = 0);

}  // namespace rhocop
