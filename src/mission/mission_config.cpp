#include "rhocop/mission/mission_config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/yaml_reader.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/global/guidance.hpp"
#include "rhocop/planning/coverage_planner.hpp"
#include "sensing/sensor_yaml.hpp"

namespace rhocop {
namespace {

void apply_keys(const YAML::Node& root, const std::string& source, MissionParams& params) {
  const detail::YamlReader r(source);
  r.only(root, "",
         {"lmin",
          "rho_cluster",
          "rho_active",
          "M",
          "weights",
          "kappa",
          "sensor",
          "planner",
          "drop_robots",
          "potential_field",
          "guidance",
          "field_strength",
          "costs",
          "solve_budget",
          "fixed_horizon",
          "stretch_when_stalled",
          "skip_idle_steps",
          "grow_boxes",
          "max_cluster_robots",
          "solve_time_limit_s",
          "failures"});
  GlobalPlannerParams& p = params.planner;
  r.integer(root, "lmin", p.lmin);
  r.integer(root, "rho_cluster", p.rho_cluster);
  r.number(root, "rho_active", p.rho_active);
  r.number(root, "M", p.M);
  r.number(root, "kappa", p.kappa);
  r.flag(root, "drop_robots", p.drop_robots);
  r.flag(root, "potential_field", p.potential_field);
  r.flag(root, "stretch_when_stalled", p.stretch_when_stalled);
  r.flag(root, "skip_idle_steps", p.skip_idle_steps);
  r.flag(root, "grow_boxes", p.grow_boxes);
  r.number(root, "field_strength", p.field_strength);
  r.integer(root, "fixed_horizon", p.fixed_horizon);
  r.integer(root, "max_cluster_robots", p.max_cluster_robots);
  r.number(root, "solve_time_limit_s", p.solve_time_limit_s);
  if (const YAML::Node f = root["failures"]) {
    if (!f.IsSequence()) {
      r.fail(f, "failures", "expected a list of {robot: R, horizon: K}");
    }
    params.failures.clear();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const YAML::Node entry = f[i];
      const std::string where = fmt::format("failures[{}]", i);
      if (!entry.IsMap()) {
        r.fail(entry, where, "expected {robot: R, horizon: K}");
      }
      r.only(entry, where, {"robot", "horizon"});
      RobotFailure failure{-1, -1};
      r.integer(entry, "robot", failure.robot);
      r.integer(entry, "horizon", failure.horizon);
      if (failure.robot < 0 || failure.horizon < 0) {
        r.fail(entry, where, "expected a robot and a horizon, both integers >= 0");
      }
      params.failures.push_back(failure);
    }
  }
  if (const YAML::Node w = root["weights"]) {
    r.only(w, "weights", {"U", "V", "C"});
    r.number(w, "U", p.weights.unexplored);
    r.number(w, "V", p.weights.visible);
    r.number(w, "C", p.weights.covered);
  }
  if (const YAML::Node c = root["costs"]) {
    r.only(c, "costs", {"move", "rotate", "wait"});
    r.number(c, "move", p.costs.move);
    r.number(c, "rotate", p.costs.rotate);
    r.number(c, "wait", p.costs.wait);
  }
  if (const YAML::Node s = root["sensor"]) {
    r.only(s, "sensor", detail::sensor_keys());
    RangeFinderParams sensor = params.sensor.value_or(default_range_finder(params.motion));
    detail::read_sensor(r, s, sensor);
    params.sensor = sensor;
  }
  if (const auto planner = r.text(root, "planner")) {
    const auto names = planner_names();
    if (std::find(names.begin(), names.end(), *planner) == names.end()) {
      r.fail(root["planner"], "planner",
             fmt::format("{} is not {}", detail::quoted_text(*planner), fmt::join(names, ", ")));
    }
    p.planner = *planner;
  }
  if (const auto guidance = r.text(root, "guidance")) {
    const auto names = guidance_names();
    if (std::find(names.begin(), names.end(), *guidance) == names.end()) {
      r.fail(root["guidance"], "guidance",
             fmt::format("{} is not {}", detail::quoted_text(*guidance), fmt::join(names, ", ")));
    }
    p.guidance = *guidance;
  }
  if (const YAML::Node b = root["solve_budget"]) {
    unsigned long long v = 0;
    if (!b.IsScalar() || !YAML::convert<unsigned long long>::decode(b, v) || v == 0) {
      r.fail(b, "solve_budget", "expected a positive integer");
    }
    p.solve_budget = v;
  }
  try {
    p.check();
  } catch (const Error& e) {
    throw ParseError(source, 0, 0, e.what());
  }
}

}  // namespace

void apply_mission_config(std::string_view text, const std::string& source, MissionParams& params) {
  const YAML::Node root = detail::load_yaml(text, source);
  if (root.IsNull()) {
    return;
  }
  detail::read_yaml(source, [&] { apply_keys(root, source, params); });
}

void load_mission_config(const std::filesystem::path& path, MissionParams& params) {
  apply_mission_config(read_file(path, std::int64_t{1} << 20), path.string(), params);
}

}  // namespace rhocop
