#pragma once
// A range finder's keys in rhocop's YAML files (a configuration's `sensor`,
// a team type's `sensor`), read one way for both.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "core/yaml_reader.hpp"
#include "rhocop/sensing/range_finder.hpp"

namespace rhocop::detail {

/// The keys a sensor mapping may hold.
inline const std::set<std::string>& sensor_keys() {
  static const std::set<std::string> keys{"range", "fov_deg", "obstacles"};
  return keys;
}

/// Reads the keys of the sensor mapping `s` that are there over `sensor`.
inline void read_sensor(const YamlReader& r, const YAML::Node& s, RangeFinderParams& sensor) {
  r.integer(s, "range", sensor.range);
  r.number(s, "fov_deg", sensor.fov_deg);
  if (const auto name = r.text(s, "obstacles")) {
    const auto sighting = parse_obstacle_sighting(*name);
    if (!sighting) {
      r.fail(s["obstacles"], "obstacles",
             fmt::format("{} is not {}", quoted_text(*name),
                         fmt::join(obstacle_sighting_names(), " or ")));
    }
    sensor.obstacles = *sighting;
  }
}

}  // namespace rhocop::detail
