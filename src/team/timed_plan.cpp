#include "rhocop/team/timed_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

#include "rhocop/core/error.hpp"

namespace rhocop {

namespace {

/// Equal states under the model: a grid robot's heading means nothing.
bool same_state(const RobotState& a, const RobotState& b, MotionModelKind motion) {
  return a.cell == b.cell && (motion == MotionModelKind::grid || a.heading == b.heading);
}

}  // namespace

MissionClock run_synchronously(const RobotTeam& team, const std::vector<Trajectory>& plan,
                               std::span<const int> pause_before) {
  check_team(team);
  const std::size_t n = team.robots.size();
  if (plan.size() != n) {
    throw Error(fmt::format("{} trajectories for a team of {} robots", plan.size(), n));
  }
  const std::size_t states = plan.front().size();
  if (states == 0) {
    throw Error("a plan needs at least the robots' first states");
  }
  std::vector<MotionModel> models;
  for (std::size_t r = 0; r < n; ++r) {
    if (plan[r].size() != states) {
      throw Error(
          fmt::format("robot {}: {} states where robot 0 has {}", r, plan[r].size(), states));
    }
    models.emplace_back(team.type_of(r).motion);
  }
  if (!pause_before.empty() && pause_before.size() + 1 != states) {
    throw Error(fmt::format("{} pauses for {} steps", pause_before.size(), states - 1));
  }
  if (std::any_of(pause_before.begin(), pause_before.end(), [](int p) { return p < 0; })) {
    throw Error("a pause of fewer than 0 ticks");
  }
  MissionClock out;
  out.trajectories.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    out.trajectories[r].push_back(plan[r][0]);
  }
  std::int64_t tick = 0;
  std::vector<int> ticks(n, 1);
  for (std::size_t k = 1; k < states; ++k) {
    if (!pause_before.empty() && pause_before[k - 1] > 0) {
      const int pause = pause_before[k - 1];
      for (std::size_t r = 0; r < n; ++r) {
        out.trajectories[r].insert(out.trajectories[r].end(), static_cast<std::size_t>(pause),
                                   plan[r][k - 1]);
      }
      tick += pause;
      out.paused += pause;
    }
    int longest = 1;
    for (std::size_t r = 0; r < n; ++r) {
      const auto primitive = models[r].primitive_between(plan[r][k - 1], plan[r][k]);
      if (!primitive) {
        throw Error(fmt::format("robot {}, step {}: {} -> {} is no primitive of {}", r, k,
                                state_text(plan[r][k - 1], models[r].kind()),
                                state_text(plan[r][k], models[r].kind()),
                                motion_model_name(models[r].kind())));
      }
      ticks[r] = team.type_of(r).ticks(*primitive);
      longest = std::max(longest, ticks[r]);
      out.moving += primitive->action == Action::wait ? 0 : ticks[r];
    }
    for (std::size_t r = 0; r < n; ++r) {
      TimedTrajectory& timed = out.trajectories[r];
      timed.insert(timed.end(), static_cast<std::size_t>(ticks[r] - 1), plan[r][k - 1]);
      timed.insert(timed.end(), static_cast<std::size_t>(longest - ticks[r]) + 1, plan[r][k]);
      out.waiting_for_others += longest - ticks[r];
    }
    tick += longest;
    out.step_ends.push_back(tick);
  }
  return out;
}

std::vector<TimedPrimitive> timed_primitives(const RobotType& type, std::size_t robot,
                                             const TimedTrajectory& trajectory,
                                             std::vector<std::string>& problems) {
  const MotionModel model(type.motion);
  std::vector<TimedPrimitive> out;
  std::int64_t last_end = 0;
  for (std::size_t t = 1; t < trajectory.size(); ++t) {
    const RobotState& before = trajectory[t - 1];
    if (same_state(before, trajectory[t], type.motion)) {
      continue;
    }
    const auto tick = static_cast<std::int64_t>(t);
    const auto primitive = model.primitive_between(before, trajectory[t]);
    if (!primitive) {
      problems.push_back(fmt::format("robot {} at tick {}->{}: {} -> {} is no primitive of {}",
                                     robot, tick - 1, tick, state_text(before, type.motion),
                                     state_text(trajectory[t], type.motion),
                                     motion_model_name(type.motion)));
      last_end = tick;
      continue;
    }
    const int ticks = type.ticks(*primitive);
    if (tick - ticks < last_end) {
      problems.push_back(fmt::format(
          "robot {} ({}): {} ends at tick {} but takes {} ticks, and the robot was not in {} "
          "from tick {} on",
          robot, type.name, model.name(*primitive), tick, ticks, state_text(before, type.motion),
          tick - ticks));
    }
    out.push_back({*primitive, before, tick - ticks, tick});
    last_end = tick;
  }
  return out;
}

MissionClock run_tick_by_tick(const RobotTeam& team,
                              const std::vector<TimedTrajectory>& trajectories,
                              std::int64_t planning) {
  if (trajectories.size() != team.robots.size()) {
    throw Error(fmt::format("{} trajectories for a team of {} robots", trajectories.size(),
                            team.robots.size()));
  }
  MissionClock out;
  out.trajectories = trajectories;
  out.paused = planning;
  const std::size_t length = trajectories.empty() ? 0 : trajectories.front().size();
  for (std::size_t r = 0; r < trajectories.size(); ++r) {
    if (trajectories[r].size() != length || length == 0) {
      throw Error(fmt::format("robot {}: {} ticks where robot 0 has {}", r, trajectories[r].size(),
                              length));
    }
    std::vector<std::string> problems;
    for (const TimedPrimitive& p :
         timed_primitives(team.type_of(r), r, trajectories[r], problems)) {
      out.moving += p.primitive.action == Action::wait ? 0 : p.end - p.begin;
    }
    if (!problems.empty()) {
      throw Error(problems.front());
    }
  }
  for (std::size_t t = 1; t < length; ++t) {
    out.step_ends.push_back(static_cast<std::int64_t>(t));
  }
  return out;
}

SweptCells held_during(const MotionModel& model, const std::vector<TimedPrimitive>& primitives,
                       const TimedTrajectory& trajectory, std::int64_t tick) {
  const auto first_after = std::partition_point(
      primitives.begin(), primitives.end(), [&](const TimedPrimitive& p) { return p.end < tick; });
  if (first_after != primitives.end() && first_after->begin < tick) {
    return model.intermediate(first_after->from, first_after->primitive);
  }
  const auto at = std::min(static_cast<std::size_t>(tick), trajectory.size() - 1);
  return {{trajectory[at].cell, trajectory[at].cell}, 1};
}

std::vector<std::string> check_timed_trajectories(
    const RobotTeam& team, const std::vector<TimedTrajectory>& trajectories) {
  std::vector<std::string> problems;
  const std::size_t n = team.robots.size();
  if (trajectories.size() != n) {
    problems.push_back(fmt::format("{} trajectories for {} robots", trajectories.size(), n));
    return problems;
  }
  const std::size_t length = trajectories.front().size();
  for (std::size_t r = 0; r < n; ++r) {
    if (trajectories[r].size() != length || length == 0) {
      problems.push_back(fmt::format("robot {}: {} ticks where robot 0 has {}", r,
                                     trajectories[r].size(), length));
      return problems;
    }
    const RobotType& type = team.type_of(r);
    if (!same_state(trajectories[r][0], team.robots[r].start, type.motion)) {
      problems.push_back(fmt::format("robot {}: starts at {}, not at its start {}", r,
                                     state_text(trajectories[r][0], type.motion),
                                     state_text(team.robots[r].start, type.motion)));
    }
  }
  std::vector<std::vector<TimedPrimitive>> primitives(n);
  std::vector<MotionModel> models;
  for (std::size_t r = 0; r < n; ++r) {
    primitives[r] = timed_primitives(team.type_of(r), r, trajectories[r], problems);
    models.emplace_back(team.type_of(r).motion);
  }
  if (!problems.empty()) {
    return problems;
  }
  // Tick by tick, the cells each robot holds during (t - 1, t].
  std::unordered_map<Cell, std::size_t> holder;
  for (std::size_t r = 0; r < n; ++r) {
    if (const auto [it, fresh] = holder.emplace(trajectories[r][0].cell, r); !fresh) {
      problems.push_back(fmt::format("tick 0: robots {} and {} both start at ({}, {})", it->second,
                                     r, trajectories[r][0].cell.x, trajectories[r][0].cell.y));
    }
  }
  for (std::size_t t = 1; t < length; ++t) {
    holder.clear();
    const auto tick = static_cast<std::int64_t>(t);
    for (std::size_t r = 0; r < n; ++r) {
      const SweptCells held = held_during(models[r], primitives[r], trajectories[r], tick);
      for (const Cell& c : held.span()) {
        const auto [it, fresh] = holder.emplace(c, r);
        if (!fresh && it->second != r) {
          problems.push_back(fmt::format("tick {}->{}: robots {} and {} both hold ({}, {})",
                                         tick - 1, tick, it->second, r, c.x, c.y));
        }
      }
    }
  }
  return problems;
}

}  // namespace rhocop
