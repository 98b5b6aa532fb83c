#include "rhocop/team/robot_team.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "core/yaml_reader.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/core/limits.hpp"
#include "sensing/sensor_yaml.hpp"

namespace rhocop {

int RobotType::ticks(Primitive p) const noexcept {
  return durations.ticks(p);
}

std::vector<std::pair<std::string_view, int>> RobotType::named_durations() const {
  if (motion == MotionModelKind::grid) {
    return {{"move", durations.forward}, {"wait", durations.wait}};
  }
  return {{"forward", durations.forward}, {"rotate", durations.rotate}, {"wait", durations.wait}};
}

std::vector<RobotState> RobotTeam::starts() const {
  std::vector<RobotState> out;
  out.reserve(robots.size());
  for (const TeamRobot& r : robots) {
    out.push_back(r.start);
  }
  return out;
}

RobotTeam team_of_one_type(std::span<const RobotState> starts, MotionModelKind motion,
                           std::optional<RangeFinderParams> sensor) {
  RobotTeam team;
  team.types.push_back({.name = "robot",
                        .motion = motion,
                        .durations = {},
                        .sensor = sensor,
                        .costs = std::nullopt});
  for (const RobotState& start : starts) {
    team.robots.push_back({.start = start, .type = 0});
  }
  return team;
}

bool RobotTeam::one_motion_model() const noexcept {
  return std::all_of(robots.begin(), robots.end(), [&](const TeamRobot& r) {
    return types[static_cast<std::size_t>(r.type)].motion ==
           types[static_cast<std::size_t>(robots.front().type)].motion;
  });
}

std::vector<MotionModelKind> RobotTeam::motions() const {
  std::vector<MotionModelKind> out;
  out.reserve(robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r) {
    out.push_back(type_of(r).motion);
  }
  return out;
}

void check_robot_type(const RobotType& type) {
  const auto fail = [&](const std::string& what) {
    throw Error(fmt::format("robot type {}: {}", detail::quoted_text(type.name), what));
  };
  if (type.name.empty()) {
    throw Error("a robot type needs a name");
  }
  for (const auto& [what, ticks] :
       {std::pair{"forward", type.durations.forward}, std::pair{"rotate", type.durations.rotate},
        std::pair{"wait", type.durations.wait}}) {
    if (ticks < 1 || ticks > kMaxPrimitiveTicks) {
      fail(fmt::format("{} takes {} ticks: must be 1..{}", what, ticks, kMaxPrimitiveTicks));
    }
  }
  if (type.sensor) {
    if (type.sensor->range < 1 || type.sensor->range > limits::kMaxSensorRange) {
      fail(fmt::format("sensor range {}: must be 1..{} cells", type.sensor->range,
                       limits::kMaxSensorRange));
    }
    if (!std::isfinite(type.sensor->fov_deg) || type.sensor->fov_deg <= 0.0 ||
        type.sensor->fov_deg > 360.0) {
      fail(fmt::format("field of view {} degrees: must be above 0, at most 360",
                       type.sensor->fov_deg));
    }
    try {
      check_sensor_fits_motion(type.motion, *type.sensor);
    } catch (const Error& e) {
      fail(e.what());
    }
  }
  if (type.costs) {
    for (const auto& [what, cost] :
         {std::pair{"move", type.costs->move}, std::pair{"rotate", type.costs->rotate},
          std::pair{"wait", type.costs->wait}}) {
      if (!std::isfinite(cost) || cost < 0.0) {
        fail(fmt::format("{} cost {}: must be a number >= 0", what, cost));
      }
    }
  }
}

void check_team(const RobotTeam& team) {
  if (team.types.empty()) {
    throw Error("a team needs at least one robot type");
  }
  std::set<std::string> names;
  for (const RobotType& t : team.types) {
    check_robot_type(t);
    if (!names.insert(t.name).second) {
      throw Error(fmt::format("two robot types are called {}", detail::quoted_text(t.name)));
    }
  }
  if (team.robots.empty()) {
    throw Error("a team needs at least one robot");
  }
  if (team.robots.size() > static_cast<std::size_t>(limits::kMaxRobots)) {
    throw Error(fmt::format("{} robots: at most {}", team.robots.size(), limits::kMaxRobots));
  }
  for (std::size_t i = 0; i < team.robots.size(); ++i) {
    const int type = team.robots[i].type;
    if (type < 0 || static_cast<std::size_t>(type) >= team.types.size()) {
      throw Error(
          fmt::format("robot {}: type {} does not exist ({} types)", i, type, team.types.size()));
    }
  }
}

void check_team_on(const RobotTeam& team, const WorkspaceGrid& grid) {
  check_team(team);
  std::unordered_map<Cell, std::size_t> taken;
  for (std::size_t i = 0; i < team.robots.size(); ++i) {
    const Cell c = team.robots[i].start.cell;
    if (!grid.contains(c)) {
      throw Error(fmt::format("robot {} starts at ({}, {}), outside the {} x {} map", i, c.x, c.y,
                              grid.width(), grid.height()));
    }
    if (!grid.is_free(c)) {
      throw Error(
          fmt::format("robot {} starts at ({}, {}), which is not a free cell", i, c.x, c.y));
    }
    if (const auto [it, fresh] = taken.emplace(c, i); !fresh) {
      throw Error(fmt::format("robots {} and {} both start at ({}, {})", it->second, i, c.x, c.y));
    }
  }
}

namespace {

/// Notes every key of `map` outside `keys` in `ignored`, with its line.
void note_unknown(const YAML::Node& map, const std::set<std::string>& keys,
                  const std::string& where, std::vector<std::string>& ignored) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (!keys.contains(key)) {
      ignored.push_back(fmt::format("line {}: {}{}", entry.first.Mark().line + 1,
                                    where.empty() ? "" : where + ".", key));
    }
  }
}

void expect_map(const detail::YamlReader& r, const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) {
    r.fail(node, where, "expected a mapping");
  }
}

/// A tick count: an integer 1..kMaxPrimitiveTicks.
void read_ticks(const detail::YamlReader& r, const YAML::Node& map, const std::string& key,
                int& out) {
  r.integer(map, key, out);
  if (out < 1 || out > kMaxPrimitiveTicks) {
    r.fail(map[key], key,
           fmt::format("expected a whole number of ticks, 1..{}", kMaxPrimitiveTicks));
  }
}

RobotType read_type(const detail::YamlReader& r, const std::string& name, const YAML::Node& node,
                    std::vector<std::string>& ignored) {
  const std::string where = "types." + name;
  expect_map(r, node, where);
  note_unknown(node, {"motion", "durations", "sensor", "costs"}, where, ignored);
  RobotType type;
  type.name = name;
  const auto motion = r.text(node, "motion");
  if (!motion) {
    r.fail(node, where, fmt::format("needs a motion: {}", fmt::join(motion_model_names(), " or ")));
  }
  const auto kind = parse_motion_model(*motion);
  if (!kind) {
    r.fail(node["motion"], "motion",
           fmt::format("{} is not {}", detail::quoted_text(*motion),
                       fmt::join(motion_model_names(), " or ")));
  }
  type.motion = *kind;
  if (const YAML::Node d = node["durations"]) {
    expect_map(r, d, where + ".durations");
    if (type.motion == MotionModelKind::grid) {
      note_unknown(d, {"move", "wait"}, where + ".durations", ignored);
      if (d["forward"] || d["rotate"]) {
        r.fail(d, "durations", "a grid robot's durations are move and wait");
      }
      read_ticks(r, d, "move", type.durations.forward);
    } else {
      note_unknown(d, {"forward", "rotate", "wait"}, where + ".durations", ignored);
      if (d["move"]) {
        r.fail(d["move"], "move", "a turtlebot's durations are forward, rotate and wait");
      }
      read_ticks(r, d, "forward", type.durations.forward);
      read_ticks(r, d, "rotate", type.durations.rotate);
    }
    read_ticks(r, d, "wait", type.durations.wait);
  }
  if (const YAML::Node s = node["sensor"]) {
    expect_map(r, s, where + ".sensor");
    note_unknown(s, detail::sensor_keys(), where + ".sensor", ignored);
    RangeFinderParams sensor = default_range_finder(type.motion);
    detail::read_sensor(r, s, sensor);
    type.sensor = sensor;
  }
  if (const YAML::Node c = node["costs"]) {
    expect_map(r, c, where + ".costs");
    note_unknown(c, {"move", "rotate", "wait"}, where + ".costs", ignored);
    PrimitiveCosts costs;
    r.number(c, "move", costs.move);
    r.number(c, "rotate", costs.rotate);
    r.number(c, "wait", costs.wait);
    type.costs = costs;
  }
  try {
    check_robot_type(type);
  } catch (const Error& e) {
    r.fail(node, where, e.what());
  }
  return type;
}

TeamRobot read_robot(const detail::YamlReader& r, const YAML::Node& node, std::size_t index,
                     const RobotTeam& team, std::vector<std::string>& ignored) {
  const std::string where = fmt::format("robots[{}]", index);
  expect_map(r, node, where);
  note_unknown(node, {"x", "y", "heading", "type"}, where, ignored);
  for (const char* key : {"x", "y", "type"}) {
    if (!node[key]) {
      r.fail(node, where, fmt::format("needs '{}'", key));
    }
  }
  TeamRobot robot;
  r.integer(node, "x", robot.start.cell.x);
  r.integer(node, "y", robot.start.cell.y);
  const std::string type = *r.text(node, "type");
  const auto it = std::find_if(team.types.begin(), team.types.end(),
                               [&](const RobotType& t) { return t.name == type; });
  if (it == team.types.end()) {
    r.fail(node["type"], "type",
           fmt::format("{} is not a type of this file", detail::quoted_text(type)));
  }
  robot.type = static_cast<int>(it - team.types.begin());
  robot.start.heading = Heading::south;
  if (const auto heading = r.text(node, "heading")) {
    const auto h = parse_heading(*heading);
    if (!h) {
      r.fail(node["heading"], "heading",
             fmt::format("{} is not N, E, S or W", detail::quoted_text(*heading)));
    }
    robot.start.heading = *h;
  }
  return robot;
}

}  // namespace

RobotTeam parse_team(std::string_view text, const std::string& source) {
  const YAML::Node root = detail::load_yaml(text, source);
  const detail::YamlReader r(source);
  RobotTeam team;
  detail::read_yaml(source, [&] {
    if (!root.IsMap()) {
      r.fail(root, "team", "expected a mapping with 'types' and 'robots'");
    }
    note_unknown(root, {"types", "robots"}, "", team.ignored_keys);
    const YAML::Node types = root["types"];
    if (!types || !types.IsMap() || types.size() == 0) {
      r.fail(types ? types : root, "types", "expected a mapping of type names to robot types");
    }
    for (const auto& entry : types) {
      team.types.push_back(
          read_type(r, entry.first.as<std::string>(), entry.second, team.ignored_keys));
    }
    const YAML::Node robots = root["robots"];
    if (!robots || !robots.IsSequence() || robots.size() == 0) {
      r.fail(robots ? robots : root, "robots", "expected a list of robots");
    }
    if (robots.size() > static_cast<std::size_t>(limits::kMaxRobots)) {
      r.fail(robots, "robots",
             fmt::format("{} robots: at most {}", robots.size(), limits::kMaxRobots));
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      team.robots.push_back(read_robot(r, robots[i], i, team, team.ignored_keys));
    }
  });
  check_team(team);
  return team;
}

RobotTeam load_team(const std::filesystem::path& path) {
  return parse_team(read_file(path, std::int64_t{1} << 20), path.string());
}

}  // namespace rhocop
