#include "rhocop/global/clustering.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "rhocop/core/error.hpp"

#include "core/disjoint_sets.hpp"

namespace rhocop {
namespace {

bool overlaps(const GridRect& a, const GridRect& b) {
  return !a.intersected(b).empty();
}

}  // namespace

Clusterer::Clusterer(int lmin) : lmin_(lmin) {
  if (lmin < 1) {
    throw Error(fmt::format("L_min {}: must be at least 1", lmin));
  }
}

std::vector<std::vector<int>> Clusterer::cluster(std::span<const Cell> positions,
                                                 std::span<const std::uint8_t> operational) const {
  const std::size_t n = positions.size();
  if (!operational.empty() && operational.size() != n) {
    throw Error(fmt::format("{} operational flags for {} robots", operational.size(), n));
  }
  const auto active = [&](std::size_t i) { return operational.empty() || operational[i] != 0; };
  // Robots within the edge length fall in the same or a neighbouring bucket
  // of that side, so only those pairs are measured.
  const int side = 2 * lmin_ + 1;
  const auto bucket_of = [side](Cell c) {
    const auto bx = static_cast<std::int64_t>(std::floor(static_cast<double>(c.x) / side));
    const auto by = static_cast<std::int64_t>(std::floor(static_cast<double>(c.y) / side));
    return std::pair{bx, by};
  };
  const auto key = [](std::int64_t bx, std::int64_t by) {
    return (static_cast<std::uint64_t>(bx) << 32U) ^ static_cast<std::uint64_t>(by & 0xffffffff);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> buckets;
  for (std::size_t i = 0; i < n; ++i) {
    if (active(i)) {
      const auto [bx, by] = bucket_of(positions[i]);
      buckets[key(bx, by)].push_back(i);
    }
  }
  detail::DisjointSets sets(n);
  const double limit2 = max_edge() * max_edge();
  for (std::size_t i = 0; i < n; ++i) {
    if (!active(i)) {
      continue;
    }
    const auto [bx, by] = bucket_of(positions[i]);
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const auto it = buckets.find(key(bx + dx, by + dy));
        if (it == buckets.end()) {
          continue;
        }
        for (std::size_t j : it->second) {
          const double ddx = positions[i].x - positions[j].x;
          const double ddy = positions[i].y - positions[j].y;
          if (j > i && ddx * ddx + ddy * ddy <= limit2) {
            sets.unite(i, j);
          }
        }
      }
    }
  }
  std::vector<std::vector<int>> clusters;
  std::vector<int> index_of_root(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!active(i)) {
      continue;
    }
    const std::size_t root = sets.find(i);
    if (index_of_root[root] == -1) {
      index_of_root[root] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(index_of_root[root])].push_back(static_cast<int>(i));
  }
  return clusters;
}

HorizonEstimator::HorizonEstimator(int lmin, int rho_cluster) : lmin_(lmin), rho_(rho_cluster) {
  if (lmin < 1) {
    throw Error(fmt::format("L_min {}: must be at least 1", lmin));
  }
  if (rho_cluster < 1) {
    throw Error(fmt::format("rho (cluster size threshold) {}: must be at least 1", rho_cluster));
  }
}

int HorizonEstimator::horizon(int horizon_index, int largest_cluster) const noexcept {
  if (horizon_index == 0 || rho_ <= largest_cluster) {
    return lmin_;
  }
  return lmin_ + rho_ - largest_cluster;
}

std::vector<BoxedCluster> bound_clusters(std::vector<std::vector<int>> clusters,
                                         std::span<const Cell> positions, int lmin,
                                         const GridRect& map) {
  std::vector<BoxedCluster> boxed;
  boxed.reserve(clusters.size());
  for (auto& members : clusters) {
    GridRect box;
    for (int r : members) {
      box = box.united(square_around(positions[static_cast<std::size_t>(r)], lmin));
    }
    boxed.push_back({std::move(members), box.intersected(map)});
  }
  // Merge overlapping boxes until none overlap. Each pass joins every pair
  // that overlaps (a sweep over boxes sorted by x0 finds them), then
  // replaces each group by one cluster whose box is the union of the
  // group's boxes, the smallest box around all its robots' squares; merged
  // boxes are larger and may overlap others, hence the passes.
  for (bool merged = true; merged;) {
    merged = false;
    std::sort(boxed.begin(), boxed.end(),
              [](const BoxedCluster& x, const BoxedCluster& y) { return x.box.x0 < y.box.x0; });
    detail::DisjointSets groups(boxed.size());
    for (std::size_t a = 0; a < boxed.size(); ++a) {
      for (std::size_t b = a + 1; b < boxed.size() && boxed[b].box.x0 <= boxed[a].box.x1; ++b) {
        if (overlaps(boxed[a].box, boxed[b].box)) {
          merged = groups.unite(a, b) || merged;
        }
      }
    }
    if (!merged) {
      break;
    }
    std::vector<BoxedCluster> joined;
    std::vector<std::ptrdiff_t> slot(boxed.size(), -1);
    for (std::size_t a = 0; a < boxed.size(); ++a) {
      const std::size_t root = groups.find(a);
      if (slot[root] == -1) {
        slot[root] = static_cast<std::ptrdiff_t>(joined.size());
        joined.push_back({{}, GridRect{}});
      }
      BoxedCluster& into = joined[static_cast<std::size_t>(slot[root])];
      into.box = into.box.united(boxed[a].box);
      into.robots.insert(into.robots.end(), boxed[a].robots.begin(), boxed[a].robots.end());
    }
    for (BoxedCluster& c : joined) {
      std::sort(c.robots.begin(), c.robots.end());
    }
    boxed = std::move(joined);
  }
  std::sort(boxed.begin(), boxed.end(), [](const BoxedCluster& x, const BoxedCluster& y) {
    return x.robots.front() < y.robots.front();
  });
  return boxed;
}

void grow_boxes(std::vector<BoxedCluster>& clusters, std::span<const Cell> positions, int radius,
                const GridRect& map, std::size_t max_robots) {
  const std::size_t k = clusters.size();
  std::vector<GridRect> target(k);
  for (std::size_t i = 0; i < k; ++i) {
    if (clusters[i].robots.size() > max_robots) {
      target[i] = clusters[i].box;  // it keeps its box
      continue;
    }
    for (int r : clusters[i].robots) {
      target[i] = target[i].united(square_around(positions[static_cast<std::size_t>(r)], radius));
    }
    target[i] = target[i].intersected(map).united(clusters[i].box);
  }
  // Only clusters whose targets overlap can ever block each other's growth;
  // a sweep over the targets sorted by x0 finds those pairs.
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return target[a].x0 < target[b].x0; });
  std::vector<std::vector<std::size_t>> neighbours(k);
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k && target[order[b]].x0 <= target[order[a]].x1; ++b) {
      if (overlaps(target[order[a]], target[order[b]])) {
        neighbours[order[a]].push_back(order[b]);
        neighbours[order[b]].push_back(order[a]);
      }
    }
  }
  const auto free_of_others = [&](std::size_t i, const GridRect& strip) {
    return std::none_of(neighbours[i].begin(), neighbours[i].end(),
                        [&](std::size_t j) { return overlaps(strip, clusters[j].box); });
  };
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < k; ++i) {
      GridRect& box = clusters[i].box;
      const GridRect& goal = target[i];
      if (box.x0 > goal.x0 && free_of_others(i, {box.x0 - 1, box.y0, box.x0 - 1, box.y1})) {
        --box.x0;
        grew = true;
      }
      if (box.y0 > goal.y0 && free_of_others(i, {box.x0, box.y0 - 1, box.x1, box.y0 - 1})) {
        --box.y0;
        grew = true;
      }
      if (box.x1 < goal.x1 && free_of_others(i, {box.x1 + 1, box.y0, box.x1 + 1, box.y1})) {
        ++box.x1;
        grew = true;
      }
      if (box.y1 < goal.y1 && free_of_others(i, {box.x0, box.y1 + 1, box.x1, box.y1 + 1})) {
        ++box.y1;
        grew = true;
      }
    }
  }
}

namespace {

/// Splits `c` across x (or y when `along_y`) between two robots of
/// different coordinates: at the distinct coordinate nearest the median,
/// or with `shift` the shift-th next nearest (cyclically); nullopt when
/// every robot has the same coordinate.
std::optional<std::pair<BoxedCluster, BoxedCluster>> split_across(const BoxedCluster& c,
                                                                  std::span<const Cell> positions,
                                                                  bool along_y, int shift) {
  const auto coord = [&](int r) {
    const Cell at = positions[static_cast<std::size_t>(r)];
    return along_y ? at.y : at.x;
  };
  std::vector<int> values;
  values.reserve(c.robots.size());
  for (int r : c.robots) {
    values.push_back(coord(r));
  }
  std::sort(values.begin(), values.end());
  // The places a cut can go, nearest the median first (only the nearest
  // unless shifted).
  const std::size_t mid = values.size() / 2;
  std::vector<int> cuts;
  for (std::size_t d = 0; d < values.size() && (shift > 0 || cuts.empty()); ++d) {
    // Above the median, then below: at d = 0 both are the median itself.
    for (const std::size_t k : {mid + d, mid - std::min(mid, d)}) {
      if (k > 0 && k < values.size() && values[k - 1] < values[k] &&
          (cuts.empty() || cuts.back() != values[k])) {
        cuts.push_back(values[k]);
      }
    }
  }
  if (cuts.empty()) {
    return std::nullopt;
  }
  const int cut = cuts[static_cast<std::size_t>(shift) % cuts.size()];
  BoxedCluster low{{}, c.box};
  BoxedCluster high{{}, c.box};
  (along_y ? low.box.y1 : low.box.x1) = cut - 1;
  (along_y ? high.box.y0 : high.box.x0) = cut;
  for (int r : c.robots) {
    (coord(r) < cut ? low : high).robots.push_back(r);
  }
  return std::pair{std::move(low), std::move(high)};
}

}  // namespace

std::vector<BoxedCluster> split_clusters(std::vector<BoxedCluster> clusters,
                                         std::span<const Cell> positions, int max_robots,
                                         bool across_short_side, int cut_shift) {
  if (max_robots < 1) {
    throw Error(
        fmt::format("the largest cluster must hold at least one robot, got {}", max_robots));
  }
  if (cut_shift < 0) {
    throw Error(fmt::format("a cut shift of {}: must be at least 0", cut_shift));
  }
  std::vector<BoxedCluster> done;
  while (!clusters.empty()) {
    BoxedCluster c = std::move(clusters.back());
    clusters.pop_back();
    if (c.robots.size() <= static_cast<std::size_t>(max_robots)) {
      done.push_back(std::move(c));
      continue;
    }
    const bool wide = (c.box.x1 - c.box.x0 >= c.box.y1 - c.box.y0) != across_short_side;
    auto halves = split_across(c, positions, !wide, cut_shift);
    if (!halves) {
      halves = split_across(c, positions, wide, cut_shift);
    }
    if (!halves) {  // every robot on one cell: not a state a mission reaches
      throw Error("cannot split a cluster whose robots share a cell");
    }
    clusters.push_back(std::move(halves->first));
    clusters.push_back(std::move(halves->second));
  }
  std::sort(done.begin(), done.end(),
            [](const BoxedCluster& a, const BoxedCluster& b) { return a.robots[0] < b.robots[0]; });
  return done;
}

}  // namespace rhocop
