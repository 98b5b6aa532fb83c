#include "rhocop/mission/run_record.hpp"

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rhocop/core/version.hpp"
#include "rhocop/global/global_planner.hpp"

namespace rhocop {
namespace {

using ordered = nlohmann::ordered_json;

ordered state_json(const RobotState& s, MotionModelKind motion) {
  if (motion == MotionModelKind::grid) {
    return ordered::array({s.cell.x, s.cell.y});
  }
  return ordered::array({s.cell.x, s.cell.y, std::string(heading_name(s.heading))});
}

ordered costs_json(const PrimitiveCosts& c) {
  return {{"move", c.move}, {"rotate", c.rotate}, {"wait", c.wait}};
}

ordered known_json(const std::vector<KnownCell>& cells) {
  ordered out = ordered::array();
  for (const KnownCell& k : cells) {
    out.push_back({k.cell.x, k.cell.y, k.obstacle ? 1 : 0});
  }
  return out;
}

ordered behaviour_json(const MissionBehaviour& b) {
  return {{"wait_steps", b.wait_steps},
          {"rotate_steps", b.rotate_steps},
          {"forward_steps", b.forward_steps},
          {"forward_onto_covered", b.forward_onto_covered},
          {"horizons_without_gain", b.horizons_without_gain},
          {"dropped_robots", b.dropped_robots},
          {"dropped_robot_steps", b.dropped_robot_steps},
          {"wait_share", b.share(b.wait_steps)},
          {"rotate_share", b.share(b.rotate_steps)},
          {"forward_share", b.share(b.forward_steps)},
          {"forward_onto_covered_share", b.forward_onto_covered_share()}};
}

/// A range finder's `sensor`: its range and field of view, and `obstacles`
/// when it sights obstacles by their faces (absent: by their centres, as
/// every record before the key).
ordered sensor_json(const RangeFinderParams& sensor) {
  ordered out = {{"range", sensor.range}, {"fov_deg", sensor.fov_deg}};
  if (sensor.obstacles != ObstacleSighting::centre) {
    out["obstacles"] = obstacle_sighting_name(sensor.obstacles);
  }
  return out;
}

/// A team mission's `team`: the schedule, the latency, the types and the
/// tick at which every step ends.
ordered team_json(const MissionRecord& r) {
  ordered types = ordered::array();
  for (const RobotType& t : r.team->types) {
    const RangeFinderParams sensor = t.range_finder();
    ordered durations = ordered::object();
    for (const auto& [name, ticks] : t.named_durations()) {
      durations[std::string(name)] = ticks;
    }
    types.push_back({{"name", t.name},
                     {"motion", motion_model_name(t.motion)},
                     {"durations", std::move(durations)},
                     {"sensor", sensor_json(sensor)}});
    if (t.costs) {
      types.back()["costs"] = costs_json(*t.costs);
    }
  }
  return {{"schedule", team_schedule_name(r.schedule)},
          {"plan_latency_ticks", r.plan_latency_ticks},
          {"types", std::move(types)},
          {"step_end_ticks", r.clock.step_ends}};
}

/// Per robot its timed trajectory as [tick, x, y, "H"] (or [tick, x, y]):
/// tick 0 and every tick at which its state changes.
ordered timeline_json(const MissionRecord& r) {
  ordered out = ordered::array();
  for (std::size_t robot = 0; robot < r.clock.trajectories.size(); ++robot) {
    const TimedTrajectory& t = r.clock.trajectories[robot];
    ordered changes = ordered::array();
    for (std::size_t tick = 0; tick < t.size(); ++tick) {
      if (tick == 0 || t[tick] != t[tick - 1]) {
        ordered entry = state_json(t[tick], r.motion_of(robot));
        entry.insert(entry.begin(), tick);
        changes.push_back(std::move(entry));
      }
    }
    out.push_back(std::move(changes));
  }
  return out;
}

}  // namespace

std::string run_record_to_json(const MissionRecord& r) {
  const GlobalPlannerParams& p = r.planner;
  ordered doc;
  doc["format"] = r.team ? "rhocop-run/2" : "rhocop-run/1";
  doc["rhocop_version"] = version();
  doc["mode"] = mission_mode_name(r.mode);
  doc["motion_model"] = r.motion_name();
  doc["seed"] = r.seed;
  doc["map"] = {{"width", r.map_width}, {"height", r.map_height}, {"source", r.map_source}};
  if (r.map_cell_size_m) {
    doc["map"]["cell_size_m"] = *r.map_cell_size_m;
    if (!r.map_coarsening.is_default()) {
      constexpr std::array<const char*, 3> kNames{"free", "unknown", "obstacle"};
      doc["map"]["occupied_fraction"] = r.map_coarsening.occupied_fraction;
      doc["map"]["unknown_pixels"] = kNames[static_cast<std::size_t>(r.map_coarsening.unknown_as)];
    }
  }
  doc["config"] = {
      {"lmin", p.lmin},
      {"rho_cluster", p.rho_cluster},
      {"rho_active", p.rho_active},
      {"M", p.M},
      {"weights",
       {{"U", p.weights.unexplored}, {"V", p.weights.visible}, {"C", p.weights.covered}}},
      {"kappa", p.kappa},
      {"sensor", sensor_json(r.sensor)},
      {"planner", p.planner},
      {"drop_robots", p.drop_robots},
      {"potential_field", p.potential_field},
      {"guidance", p.guidance},
      {"field_strength", p.field_strength},
      {"costs", costs_json(p.costs)},
      {"fixed_horizon", p.fixed_horizon},
      {"stretch_when_stalled", p.stretch_when_stalled},
      {"skip_idle_steps", p.skip_idle_steps},
      {"grow_boxes", p.grow_boxes},
      {"max_cluster_robots", p.max_cluster_robots},
      {"solve_budget", effective_solve_budget(p)},
      {"solve_time_limit_s", p.solve_time_limit_s}};
  if (!r.failures.empty()) {
    ordered failures = ordered::array();
    for (const RobotFailure& f : r.failures) {
      failures.push_back({{"robot", f.robot}, {"horizon", f.horizon}});
    }
    doc["config"]["failures"] = std::move(failures);
  }
  ordered robots = ordered::array();
  for (std::size_t i = 0; i < r.starts.size(); ++i) {
    robots.push_back({{"id", i}, {"start", state_json(r.starts[i], r.motion_of(i))}});
    if (r.team) {
      robots.back()["type"] = r.team->type_of(i).name;
    }
  }
  if (r.team) {
    doc["team"] = team_json(r);
  }
  doc["robots"] = std::move(robots);
  doc["initial_known"] = known_json(r.initial_known);
  ordered horizons = ordered::array();
  for (const HorizonRecord& h : r.horizons) {
    ordered clusters = ordered::array();
    for (const ClusterAssignment& c : h.clusters) {
      clusters.push_back({{"robots", c.robots},
                          {"box", {c.box.x0, c.box.y0, c.box.x1, c.box.y1}},
                          {"active", c.active},
                          {"dormant", c.dormant},
                          {"status", plan_status_name(c.status)}});
    }
    ordered horizon = {{"index", h.index},
                       {"length", h.length},
                       {"clusters", std::move(clusters)},
                       {"dropped", h.dropped}};
    if (!h.failed.empty()) {
      horizon["failed"] = h.failed;
    }
    if (r.team && r.schedule == TeamSchedule::async) {
      horizon["continuing"] = h.continuing;
      horizon["plan_start_tick"] = h.plan_start_tick;
    }
    horizon["planning_time_s"] = h.planning_time_s;
    horizon["covered_cells"] = h.covered_cells;
    horizon["discovered"] = known_json(h.discovered);
    horizon["fallbacks"] = h.fallbacks;
    horizons.push_back(std::move(horizon));
  }
  doc["horizons"] = std::move(horizons);
  ordered trajectories = ordered::array();
  for (std::size_t i = 0; i < r.trajectories.size(); ++i) {
    ordered states = ordered::array();
    for (const RobotState& s : r.trajectories[i]) {
      states.push_back(state_json(s, r.motion_of(i)));
    }
    trajectories.push_back(std::move(states));
  }
  doc["trajectories"] = std::move(trajectories);
  if (r.team) {
    doc["timeline"] = timeline_json(r);
  }
  const MissionMetrics& m = r.metrics;
  doc["metrics"] = {{"iterations", m.iterations},
                    {"planning_time_s", m.planning_time_s},
                    {"total_horizon_length", m.total_horizon_length},
                    {"avg_path_length", m.avg_path_length},
                    {"total_path_length", m.total_path_length},
                    {"covered_cells", m.covered_cells},
                    {"reachable_free_cells", m.reachable_free_cells},
                    {"coverage_ratio", m.coverage_ratio},
                    {"complete", m.complete},
                    {"behaviour", behaviour_json(m.behaviour)}};
  if (r.team) {
    doc["metrics"]["makespan_ticks"] = m.makespan_ticks;
    doc["metrics"]["robot_idle_share"] = m.robot_idle_share;
    doc["metrics"]["planner_busy_share"] = m.planner_busy_share;
  }
  doc["stop_reason"] = r.stop_reason;
  if (r.interrupted) {
    doc["interrupted"] = true;
  }
  return doc.dump() + "\n";
}

}  // namespace rhocop
