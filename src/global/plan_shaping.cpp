#include "global/plan_shaping.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace rhocop {

void turn_idle_toward_paths(HorizonPlan& plan, const std::vector<std::optional<Cell>>& first_step,
                            std::span<const MotionModelKind> motions,
                            std::span<const PrimitiveDurations> durations) {
  for (const ClusterAssignment& a : plan.clusters) {
    for (int r : a.active) {
      if (motions[static_cast<std::size_t>(r)] != MotionModelKind::turtlebot) {
        continue;
      }
      Trajectory& tr = plan.trajectories[static_cast<std::size_t>(r)];
      const bool idle = std::all_of(tr.begin(), tr.end(),
                                    [&](const RobotState& x) { return x.cell == tr[0].cell; });
      if (!idle || !first_step[static_cast<std::size_t>(r)]) {
        continue;
      }
      const Cell next = *first_step[static_cast<std::size_t>(r)];
      Heading want = tr[0].heading;
      for (Heading h : kHeadings) {
        want = step(tr[0].cell, h) == next ? h : want;
      }
      const int turn_ticks = durations.empty() ? 1 : durations[static_cast<std::size_t>(r)].rotate;
      RobotState at = tr[0];
      int turning = 0;
      for (std::size_t t = 1; t < tr.size(); ++t) {
        if (at.heading != want && ++turning == turn_ticks) {
          at.heading = turn_left(at.heading) == want ? want : turn_right(at.heading);
          turning = 0;
        }
        tr[t] = at;
      }
    }
  }
}

void compact_idle_steps(std::vector<Trajectory>& trajectories) {
  const auto idle_at = [&](std::size_t t) {
    return std::all_of(trajectories.begin(), trajectories.end(),
                       [&](const Trajectory& tr) { return tr[t] == tr[t - 1]; });
  };
  const std::size_t states = trajectories.front().size();
  std::size_t kept = 1;  // slices [0, kept) are the compacted plan
  for (std::size_t t = 1; t < states; ++t) {
    if (idle_at(t)) {
      continue;
    }
    for (Trajectory& tr : trajectories) {
      tr[kept] = tr[t];
    }
    ++kept;
  }
  for (Trajectory& tr : trajectories) {
    std::fill(tr.begin() + static_cast<std::ptrdiff_t>(kept), tr.end(), tr[kept - 1]);
  }
}

std::vector<Trajectory> trajectories_of(const HorizonPlan& plan, std::span<const int> robots) {
  std::vector<Trajectory> out;
  for (const int r : robots) {
    out.push_back(plan.trajectories[static_cast<std::size_t>(r)]);
  }
  return out;
}

void put_trajectories(HorizonPlan& plan, std::span<const int> robots,
                      std::vector<Trajectory> trajectories) {
  for (std::size_t j = 0; j < robots.size(); ++j) {
    plan.trajectories[static_cast<std::size_t>(robots[j])] = std::move(trajectories[j]);
  }
}

void move_idle_steps_to_end(HorizonPlan& plan) {
  for (const ClusterAssignment& a : plan.clusters) {
    if (!a.active.empty()) {
      std::vector<Trajectory> active = trajectories_of(plan, a.active);
      compact_idle_steps(active);
      put_trajectories(plan, a.active, std::move(active));
    }
  }
}

void trim_idle_tail(HorizonPlan& plan) {
  int last = 0;
  for (const Trajectory& tr : plan.trajectories) {
    for (int t = plan.length; t > last; --t) {
      if (tr[static_cast<std::size_t>(t)] != tr[static_cast<std::size_t>(t) - 1]) {
        last = t;
        break;
      }
    }
  }
  if (last == 0 || last == plan.length) {
    return;
  }
  plan.length = last;
  for (Trajectory& tr : plan.trajectories) {
    tr.resize(static_cast<std::size_t>(last) + 1);
  }
}

void end_plans_robot_by_robot(HorizonPlan& plan, const PlanRequest& request, bool trim) {
  std::vector<bool> asked(plan.trajectories.size(), false);
  for (const int r : request.asking) {
    asked[static_cast<std::size_t>(r)] = true;
  }
  int longest = 0;
  for (std::size_t r = 0; r < plan.trajectories.size(); ++r) {
    Trajectory& tr = plan.trajectories[r];
    if (!asked[r]) {
      tr.clear();
      continue;
    }
    std::size_t last = tr.size() - 1;
    if (trim) {
      while (last > 0 && tr[last] == tr[last - 1]) {
        --last;
      }
      last = last == 0 ? 1 : last;
    }
    tr.resize(last + 1);
    longest = std::max(longest, static_cast<int>(last));
  }
  plan.length = longest;
}

}  // namespace rhocop
