#include "global/robot_roles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

#include "global/work_in_reach.hpp"

namespace rhocop {

TeamStock take_stock(const GlobalView& view, std::span<const Cell> positions,
                     const std::vector<bool>& dropped, std::span<const int> failed) {
  const std::size_t n = positions.size();
  TeamStock team;
  // A failed robot that was dropped before stays dropped: it was still anyway.
  team.broken.assign(n, false);
  for (const int r : failed) {  // ids checked by plan()
    team.broken[static_cast<std::size_t>(r)] = !dropped[static_cast<std::size_t>(r)];
  }
  team.gone.assign(n, false);
  team.operational.assign(n, 0);
  team.blocked = GridArray<std::uint8_t>::Zero(view.height(), view.width());
  for (std::size_t r = 0; r < n; ++r) {
    team.gone[r] = dropped[r] || team.broken[r];
    team.operational[r] = team.gone[r] ? 0 : 1;
    if (team.gone[r]) {
      team.blocked(positions[r].y, positions[r].x) = 1;
    }
  }
  return team;
}

ClusterAssignment assign_roles(const BoxedCluster& c, const GlobalView& view,
                               const GridArray<double>& utility, std::span<const Cell> positions,
                               const std::vector<std::optional<Cell>>& first_step, int lmin,
                               double rho_active, int length, bool all_active) {
  const auto worth_in = [&](const GridRect& area) {
    std::int64_t count = 0;
    for (int y = area.y0; y <= area.y1; ++y) {
      for (int x = area.x0; x <= area.x1; ++x) {
        count += view.known_free({x, y}) && utility(y, x) > 0.0 ? 1 : 0;
      }
    }
    return count;
  };
  const auto nu = static_cast<double>(worth_in(c.box));
  auto wanted = static_cast<std::size_t>(
      std::min<double>(static_cast<double>(c.robots.size()), std::ceil(rho_active * nu / length)));
  // With nothing worth covering in the box (robots that see only walls and
  // unexplored cells), the paper's count is zero and nobody would ever move
  // to look around; a guided robot stays active to turn toward its path.
  const bool any_guided = std::any_of(c.robots.begin(), c.robots.end(), [&](int r) {
    return first_step[static_cast<std::size_t>(r)].has_value();
  });
  wanted = std::max<std::size_t>(wanted, any_guided ? 1 : 0);
  std::vector<std::tuple<std::int64_t, bool, int>> ranked;
  for (int r : c.robots) {
    ranked.emplace_back(
        -worth_in(square_around(positions[static_cast<std::size_t>(r)], lmin).intersected(c.box)),
        !first_step[static_cast<std::size_t>(r)].has_value(), r);
  }
  std::sort(ranked.begin(), ranked.end());
  ClusterAssignment a;
  a.robots = c.robots;
  a.box = c.box;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    (i < wanted || all_active ? a.active : a.dormant).push_back(std::get<2>(ranked[i]));
  }
  std::sort(a.active.begin(), a.active.end());
  std::sort(a.dormant.begin(), a.dormant.end());
  return a;
}

std::optional<int> safe_to_drop(const GlobalView& view, std::span<const Cell> positions,
                                const std::vector<bool>& gone,
                                const GridArray<std::uint8_t>& dropped_cells,
                                std::span<const int> candidates) {
  const std::size_t n = positions.size();
  if (std::count(gone.begin(), gone.end(), false) <= 1) {
    return std::nullopt;
  }
  GridArray<std::uint8_t> blocked = dropped_cells;
  const auto sources_without = [&](int skip) {
    std::vector<Cell> out;
    for (std::size_t r = 0; r < n; ++r) {
      if (!gone[r] && static_cast<int>(r) != skip) {
        out.push_back(positions[r]);
      }
    }
    return out;
  };
  const std::int64_t before = reachable_worth(view, sources_without(-1), blocked);
  for (int candidate : candidates) {
    const Cell at = positions[static_cast<std::size_t>(candidate)];
    blocked(at.y, at.x) = 1;
    if (reachable_worth(view, sources_without(candidate), blocked) == before) {
      return candidate;
    }
    blocked(at.y, at.x) = 0;
  }
  return std::nullopt;
}

void drop_one_dormant(const GlobalView& view, std::span<const Cell> positions, HorizonPlan& plan,
                      TeamStock& team, Rng& rng, std::vector<bool>& dropped) {
  std::vector<int> candidates;
  for (const ClusterAssignment& a : plan.clusters) {
    candidates.insert(candidates.end(), a.dormant.begin(), a.dormant.end());
  }
  std::sort(candidates.begin(), candidates.end());
  rng.shuffle(std::span<int>(candidates));
  const auto chosen = safe_to_drop(view, positions, team.gone, team.blocked, candidates);
  if (!chosen) {
    return;
  }
  const auto r = static_cast<std::size_t>(*chosen);
  dropped[r] = true;
  team.gone[r] = true;
  team.operational[r] = 0;
  team.blocked(positions[r].y, positions[r].x) = 1;
  for (ClusterAssignment& a : plan.clusters) {
    std::erase(a.robots, *chosen);
    std::erase(a.dormant, *chosen);
  }
  std::erase_if(plan.clusters, [](const ClusterAssignment& a) { return a.robots.empty(); });
}

}  // namespace rhocop
