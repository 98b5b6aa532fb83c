#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {

Command add_info_command(CLI::App& parent) {
  struct Options {
    std::string map;
    MapScale scale;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app =
      parent.add_subcommand("info", "Print a workspace's size and cell counts as one JSON object");
  app->add_option("MAP", options->map,
                  "MovingAI .map or ROS map_server .yaml (default: the embedded workspace)");
  add_map_scale_options(*app, options->scale,
                        "Coarsen a ROS map to square cells of this many metres");
  return {app, [options] {
            const WorkspaceGrid grid = load_map_argument(options->map, options->scale);
            const WorkspaceSummary s = summarize(grid);
            nlohmann::ordered_json out{{"width", s.width},
                                       {"height", s.height},
                                       {"free_cells", s.free_cells},
                                       {"obstacle_cells", s.obstacle_cells},
                                       {"unknown_cells", s.unknown_cells},
                                       {"largest_component", s.largest_component}};
            std::cout << out.dump(2) << '\n';
            return kExitOk;
          }};
}

}  // namespace rhocop::cli
