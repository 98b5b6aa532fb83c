#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {

namespace {

/// The team's robots and, per type, what it is and how many robots have it.
nlohmann::ordered_json describe_team(const RobotTeam& team) {
  nlohmann::ordered_json types = nlohmann::ordered_json::array();
  for (std::size_t t = 0; t < team.types.size(); ++t) {
    const RobotType& type = team.types[t];
    const RangeFinderParams sensor = type.range_finder();
    const auto count =
        std::count_if(team.robots.begin(), team.robots.end(),
                      [&](const TeamRobot& r) { return static_cast<std::size_t>(r.type) == t; });
    nlohmann::ordered_json durations = nlohmann::ordered_json::object();
    for (const auto& [name, ticks] : type.named_durations()) {
      durations[std::string(name)] = ticks;
    }
    types.push_back({{"name", type.name},
                     {"motion", motion_model_name(type.motion)},
                     {"robots", count},
                     {"durations", durations},
                     {"sensor",
                      {{"range", sensor.range},
                       {"fov_deg", sensor.fov_deg},
                       {"obstacles", obstacle_sighting_name(sensor.obstacles)}}}});
  }
  return {{"robots", team.robots.size()}, {"types", types}};
}

}  // namespace

Command add_info_command(CLI::App& parent) {
  struct Options {
    std::string map;
    MapScale scale;
    std::string team;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app =
      parent.add_subcommand("info", "Print a workspace's size and cell counts as one JSON object");
  app->add_option("MAP", options->map,
                  "MovingAI .map or ROS map_server .yaml (default: the embedded workspace)");
  add_map_scale_options(*app, options->scale,
                        "Coarsen a ROS map to square cells of this many metres");
  app->add_option("--team", options->team,
                  "A team file (docs/teams.md): check it on the map and describe its types");
  return {app, [options] {
            const WorkspaceGrid grid = load_map_argument(options->map, options->scale);
            const WorkspaceSummary s = summarize(grid);
            nlohmann::ordered_json out{{"width", s.width},
                                       {"height", s.height},
                                       {"free_cells", s.free_cells},
                                       {"obstacle_cells", s.obstacle_cells},
                                       {"unknown_cells", s.unknown_cells},
                                       {"largest_component", s.largest_component}};
            if (!options->team.empty()) {
              const RobotTeam team = load_team(options->team);
              for (const std::string& key : team.ignored_keys) {
                std::cerr << "warning: " << options->team << ": " << key << " is not read\n";
              }
              check_team_on(team, grid);
              out["team"] = describe_team(team);
            }
            std::cout << out.dump(2) << '\n';
            return kExitOk;
          }};
}

}  // namespace rhocop::cli
