#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "interrupt.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {
namespace {

struct RunOptions {
  std::string map;
  MapScale scale;
  std::optional<int> robots;
  std::string starts;
  std::string team;
  int plan_latency = 0;
  std::string schedule = "sync";
  std::string mode = "rhocop";
  std::optional<std::string> motion;
  std::uint64_t seed = 1;
  int threads = 0;
  std::optional<int> horizon;
  int max_horizons = 100000;
  int stall_horizons = 200;
  std::string preset;
  std::string config;
  std::string out;
  bool quiet = false;
  // Table VII and rhocop's own parameters; unset keeps the preset's value.
  std::optional<int> lmin;
  std::optional<int> rho_cluster;
  std::optional<double> rho_active;
  std::optional<double> M;
  std::optional<double> w_unexplored;
  std::optional<double> w_visible;
  std::optional<double> w_covered;
  std::optional<double> kappa;
  std::optional<int> sensor_range;
  std::optional<double> fov;
  std::optional<std::string> sight_obstacles;
  std::optional<std::string> planner;
  std::optional<std::string> guidance;
  bool no_drop = false;
  bool no_field = false;
  std::optional<double> move_cost;
  std::optional<double> rotate_cost;
  std::optional<double> wait_cost;
  std::optional<std::uint64_t> solve_budget;
  std::optional<double> solve_time_limit;
  std::vector<std::string> failures;
  RenderOutputs pictures;
};

// "ROBOT@HORIZON", both whole numbers >= 0.
RobotFailure parse_failure(const std::string& text) {
  const auto at = text.find('@');
  RobotFailure f;
  const auto whole = [](const std::string& part, int& out) {
    std::size_t used = 0;
    try {
      const long value = std::stol(part, &used);
      if (used != part.size() || value < 0 || value > 1'000'000'000) {
        return false;
      }
      out = static_cast<int>(value);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  if (at == std::string::npos || !whole(text.substr(0, at), f.robot) ||
      !whole(text.substr(at + 1), f.horizon)) {
    throw Error(fmt::format("'{}': expected ROBOT@HORIZON, e.g. 3@10", text));
  }
  return f;
}

/// `target` (a value, or an optional one) takes `value` when it is given.
template <typename T, typename Target>
void set_if(const std::optional<T>& value, Target& target) {
  if (value) {
    target = *value;
  }
}

// Where the record and pictures go, checked before the mission runs, so
// that a typo does not throw away a mission's work.
void check_output_paths(const RunOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto file_in_a_folder = [&](const std::string& path, const char* option) {
    if (path.empty()) {
      return;
    }
    const fs::path p(path);
    if (fs::is_directory(p, ec)) {
      throw Error(fmt::format("{} {}: is a folder, not a file", option, path));
    }
    const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (!fs::is_directory(folder, ec)) {
      throw Error(
          fmt::format("{} {}: the folder {} does not exist", option, path, folder.string()));
    }
  };
  const auto folder = [&](const std::string& path, const char* option) {
    if (!path.empty() && fs::exists(path, ec) && !fs::is_directory(path, ec)) {
      throw Error(fmt::format("{} {}: is a file, not a folder", option, path));
    }
  };
  file_in_a_folder(o.out, "--out");
  file_in_a_folder(o.pictures.html, "--html");
  folder(o.pictures.png_dir, "--png");
  folder(o.pictures.svg_dir, "--svg");
  folder(o.pictures.plots_dir, "--plots");
}

int run(const RunOptions& o) {
  check_output_paths(o);
  const WorkspaceGrid truth = load_map_argument(o.map, o.scale);
  const std::string source = o.map.empty() ? std::string(kDefaultWorkspaceName) : o.map;

  MissionParams params;
  params.mode = *parse_mission_mode(o.mode);
  std::optional<RobotTeam> team;
  if (!o.team.empty()) {
    team = load_team(o.team);
    for (const std::string& key : team->ignored_keys) {
      std::cerr << "warning: " << o.team << ": " << key << " is not read\n";
    }
    const MotionModelKind motion = team->type_of(0).motion;
    if (o.motion && !team->one_motion_model()) {
      throw Error(
          fmt::format("--motion {}: the team file mixes turtlebots and grid robots, each "
                      "moving by its type's model",
                      *o.motion));
    }
    if (o.motion && *parse_motion_model(*o.motion) != motion) {
      throw Error(fmt::format("--motion {}: the team file's robots move by the {} model", *o.motion,
                              motion_model_name(motion)));
    }
    params.motion = motion;
  } else {
    params.motion = *parse_motion_model(o.motion.value_or("turtlebot"));
  }
  params.seed = o.seed;
  params.threads = o.threads;
  params.max_horizons = o.max_horizons;
  params.stall_horizons = o.stall_horizons;
  if (o.preset == "paper") {
    params.planner = preset_paper();
  }
  if (!o.config.empty()) {
    load_mission_config(o.config, params);
  }
  GlobalPlannerParams& p = params.planner;
  set_if(o.lmin, p.lmin);
  set_if(o.rho_cluster, p.rho_cluster);
  set_if(o.rho_active, p.rho_active);
  set_if(o.M, p.M);
  set_if(o.w_unexplored, p.weights.unexplored);
  set_if(o.w_visible, p.weights.visible);
  set_if(o.w_covered, p.weights.covered);
  set_if(o.kappa, p.kappa);
  set_if(o.planner, p.planner);
  set_if(o.move_cost, p.costs.move);
  set_if(o.rotate_cost, p.costs.rotate);
  set_if(o.wait_cost, p.costs.wait);
  set_if(o.solve_budget, p.solve_budget);
  set_if(o.solve_time_limit, p.solve_time_limit_s);
  for (const std::string& f : o.failures) {
    params.failures.push_back(parse_failure(f));
  }
  set_if(o.horizon, p.fixed_horizon);
  if (o.guidance) {
    p.guidance = *o.guidance;
  }
  p.drop_robots = p.drop_robots && !o.no_drop;
  p.potential_field = p.potential_field && !o.no_field;
  if (o.sensor_range || o.fov || o.sight_obstacles) {
    RangeFinderParams sensor = params.sensor.value_or(default_range_finder(params.motion));
    set_if(o.sensor_range, sensor.range);
    set_if(o.fov, sensor.fov_deg);
    if (o.sight_obstacles) {
      sensor.obstacles = *parse_obstacle_sighting(*o.sight_obstacles);
    }
    params.sensor = sensor;
  }

  std::vector<RobotState> starts;
  if (team) {
    starts = team->starts();
  } else if (!o.starts.empty()) {
    const auto specs = load_starts(o.starts);
    check_starts(specs, truth, o.starts);
    for (const StartSpec& s : specs) {
      starts.push_back({s.cell, s.heading.value_or(Heading::south)});
    }
  } else {
    const int count = o.robots.value_or(params.mode == MissionMode::solo ? 1 : 4);
    starts = place_robots(truth, count, o.seed);
  }
  params.team = std::move(team);
  params.plan_latency_ticks = o.plan_latency;
  params.schedule = *parse_team_schedule(o.schedule);
  team_up_for_schedule(params, starts);

  const bool show_progress = !o.quiet && isatty(STDERR_FILENO) != 0;
  if (show_progress) {
    params.on_horizon = [](const MissionProgress& m) {
      std::cerr << fmt::format("\rhorizon {:5}  coverage {:5.1f} %  elapsed {:7.1f} s", m.horizon,
                               100.0 * static_cast<double>(m.covered) /
                                   static_cast<double>(std::max<std::int64_t>(1, m.reachable)),
                               m.elapsed_s)
                << std::flush;
    };
  }
  MissionRecord record;
  {
    const InterruptWatch interrupt;
    params.stop = interrupt.token();
    record = run_mission(truth, source, starts, params);
  }
  record.map_cell_size_m = o.scale.cell_size;
  record.map_coarsening = o.scale.policy();
  if (!o.out.empty()) {
    record.map_source = path_for_record(record.map_source, o.out);
  }
  if (show_progress) {
    std::cerr << '\n';
  }
  const std::string record_json = run_record_to_json(record);
  if (!o.out.empty()) {
    write_file(o.out, record_json);
    if (std::cmp_greater(record_json.size(), limits::kMaxRecordBytes)) {
      std::cerr << fmt::format(
          "rhocop: warning: {} is {} MiB, more than the {} MiB that rhocop validate and "
          "render read\n",
          o.out, record_json.size() >> 20, limits::kMaxRecordBytes >> 20);
    }
  }
  if (o.pictures.any()) {
    render_outputs(record_json, truth, o.pictures);
  }
  const MissionMetrics& m = record.metrics;
  const MissionBehaviour& b = m.behaviour;
  std::cout << fmt::format(
      "rhocop {} mission, {} robots ({}), {} ({} x {})\n"
      "  iterations            {}\n"
      "  planning time         {:.3f} s\n"
      "  total horizon length  {}\n"
      "  average path length   {:.2f}\n"
      "  robot-steps           {:.1f} % forward ({:.1f} % onto covered cells), {:.1f} % "
      "rotate, {:.1f} % wait\n"
      "  coverage              {} / {} cells ({:.1f} %)\n"
      "  {}\n",
      mission_mode_name(record.mode), record.starts.size(), record.motion_name(), source,
      truth.width(), truth.height(), m.iterations, m.planning_time_s, m.total_horizon_length,
      m.avg_path_length, 100.0 * b.share(b.forward_steps), 100.0 * b.forward_onto_covered_share(),
      100.0 * b.share(b.rotate_steps), 100.0 * b.share(b.wait_steps), m.covered_cells,
      m.reachable_free_cells, 100.0 * m.coverage_ratio, record.stop_reason);
  if (record.team) {
    std::cout << fmt::format(
        "  makespan              {} ticks (robots idle {:.1f} % of robot-ticks, the planner "
        "busy {:.1f} % of ticks)\n",
        m.makespan_ticks, 100.0 * m.robot_idle_share, 100.0 * m.planner_busy_share);
  }
  if (!o.out.empty()) {
    std::cout << "  record                " << o.out << '\n';
  }
  if (record.interrupted) {
    std::cerr << "rhocop: interrupted after " << record.horizons.size() << " horizons"
              << (o.out.empty() ? "" : "; the record so far is in " + o.out) << '\n';
    return InterruptWatch::exit_status();
  }
  if (!m.complete) {
    std::cerr << "rhocop: mission incomplete: " << record.stop_reason << '\n';
    return kExitNoResult;
  }
  return kExitOk;
}

}  // namespace

Command add_run_command(CLI::App& parent) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* app = parent.add_subcommand("run", "Run a coverage mission and print its summary");
  app->add_option("--map", o->map, "MovingAI .map or ROS .yaml (default: the embedded workspace)");
  add_map_scale_options(*app, o->scale, "Coarsen a ROS map to cells of this many metres");
  auto* robots = app->add_option("--robots", o->robots,
                                 "Place this many robots at random on the largest free region "
                                 "(default 4; 1 in solo mode)")
                     ->check(CLI::Range(1, limits::kMaxRobots));
  auto* starts =
      app->add_option("--starts", o->starts, "A starts file: one robot a line, 'x y [H]'")
          ->excludes(robots);
  app->add_option("--team", o->team,
                  "A team file of robot types and robots (docs/teams.md): the mission runs in "
                  "ticks, its record a rhocop-run/2")
      ->excludes(robots)
      ->excludes(starts);
  app->add_option("--plan-latency", o->plan_latency,
                  "Ticks the planner takes per plan (default 0); without --team the robots "
                  "are a team of one type")
      ->check(CLI::Range(0, 1000000));
  app->add_option("--schedule", o->schedule,
                  "sync (default; every robot waits for the slowest, then all are planned) or "
                  "async (a robot asks for a plan as its own runs out, planned around the "
                  "others' committed plans); async without --team makes the robots a team of "
                  "one type")
      ->check(one_of(team_schedule_names()));
  app->add_option("--mode", o->mode, "rhocop (default), ideal, solo or total")
      ->check(one_of(mission_mode_names()));
  app->add_option("--motion", o->motion, "turtlebot (default) or grid")
      ->check(one_of(motion_model_names()));
  app->add_option("--seed", o->seed, "Seed for robot placement and dropping (default 1)")
      ->check(seed_number());
  app->add_option("--threads", o->threads, "Threads for cluster solves (default: every core)")
      ->check(CLI::Range(0, 1024));
  app->add_option("--horizon", o->horizon,
                  "A fixed horizon length L for every horizon (total mode: default L_min)")
      ->check(CLI::Range(1, limits::kMaxHorizon));
  app->add_option("--max-horizons", o->max_horizons, "Stop, incomplete, after this many horizons")
      ->check(CLI::Range(1, 1000000));
  app->add_option(
         "--stall-horizons", o->stall_horizons,
         "Stop, incomplete, after this many horizons without progress: no new cell covered or "
         "learnt, no robot in a pose it has not held since, and the team no nearer the work "
         "(default 200)")
      ->check(CLI::Range(1, 1000000));
  app->add_option("--preset", o->preset,
                  "paper: the paper's configuration (Table VII, its "
                  "potential field) instead of rhocop's default")
      ->check(CLI::IsMember({"paper"}));
  app->add_option("--config", o->config, "A YAML configuration file (docs/cli.md)");
  app->add_option("--out", o->out, "Write the rhocop-run/1 record here");
  app->add_flag("--quiet", o->quiet, "No progress on standard error");
  auto* params = "Table VII";
  app->add_option("--lmin", o->lmin, "L_min, the shortest horizon (1; Table VII: 2)")
      ->group(params)
      ->check(CLI::Range(1, limits::kMaxHorizon));
  app->add_option("--rho-cluster", o->rho_cluster,
                  "rho, the cluster size threshold (1; Table VII: 4)")
      ->group(params)
      ->check(CLI::Range(1, limits::kMaxHorizon));
  app->add_option("--rho-active", o->rho_active, "rho for the number of active robots (1.5)")
      ->group(params)
      ->check(finite_number(0.0, 1e6, true));
  app->add_option("--M", o->M, "M, the -M utility of Eq. 9a (5; recorded, see docs)")
      ->group(params)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--w-unexplored", o->w_unexplored, "w_U of Eq. 10 (0.5)")
      ->group(params)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--w-visible", o->w_visible, "w_V of Eq. 10 (0.1)")
      ->group(params)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--w-covered", o->w_covered, "w_C of Eq. 10 (0.5)")
      ->group(params)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--kappa", o->kappa, "Threshold on the planning efficiency of Eq. 14 (0.5)")
      ->group(params)
      ->check(finite_number(0.0, 1e6));
  auto* more = "Planner";
  app->add_option("--planner", o->planner, "Cluster planner: bnb (default) or z3")
      ->group(more)
      ->check(one_of(planner_names()));
  app->add_option(
         "--guidance", o->guidance,
         "Guidance policy: shares (default: balanced shares of the remaining work, terminal "
         "values toward them), frontier (paths to the nearest frontier) or paper (isolated "
         "cells, surrounded robots)")
      ->group(more)
      ->check(one_of(guidance_names()));
  app->add_flag("--no-drop", o->no_drop, "Never drop robots (IV-C1)")->group(more);
  app->add_flag("--no-potential-field", o->no_field, "No potential field (IV-C2)")->group(more);
  app->add_option("--sensor-range", o->sensor_range, "Range finder range, cells (4)")
      ->group(more)
      ->check(CLI::Range(1, limits::kMaxSensorRange));
  app->add_option("--fov", o->fov, "Field of view, degrees (90 turtlebot, 360 grid)")
      ->group(more)
      ->check(finite_number(1.0, 360.0));
  app->add_option("--sight-obstacles", o->sight_obstacles,
                  "centre (default: an obstacle is seen when the line to its centre is clear) or "
                  "face (also when a face of it toward the robot is in sight)")
      ->group(more)
      ->check(one_of(obstacle_sighting_names()));
  app->add_option("--move-cost", o->move_cost, "Cost of a move (0.2)")
      ->group(more)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--rotate-cost", o->rotate_cost, "Cost of a rotation (0.2)")
      ->group(more)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--wait-cost", o->wait_cost, "Cost of waiting (0)")
      ->group(more)
      ->check(finite_number(0.0, 1e6));
  app->add_option("--solve-budget", o->solve_budget,
                  "Deterministic budget per cluster solve: nodes (bnb) or rlimit (z3)")
      ->group(more)
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  app->add_option("--solve-time-limit", o->solve_time_limit,
                  "Wall-clock limit per cluster solve, seconds (60); when it fires the cluster "
                  "takes the best safe plan in hand")
      ->group(more)
      ->check(finite_number(0.0, 1e6, true));
  auto* faults = "Faults";
  app->add_option("--fail", o->failures,
                  "ROBOT@HORIZON: the robot breaks down and stays where it is from that horizon "
                  "on (repeatable)")
      ->group(faults)
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            try {
              static_cast<void>(parse_failure(text));
              return {};
            } catch (const Error& e) {
              return e.what();
            }
          },
          "ROBOT@HORIZON"));
  add_render_options(*app, o->pictures);
  return {app, [o] { return run(*o); }};
}

namespace {

/// The record's top-level fields `keys`, the rest skipped as it is read (a
/// long mission's horizons and trajectories take about ten times their
/// text as a document); discarded when the text is not JSON.
nlohmann::json record_fields(const std::string& text,
                             std::initializer_list<std::string_view> keys) {
  return nlohmann::json::parse(
      text,
      [keys](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        return depth != 1 || event != nlohmann::json::parse_event_t::key ||
               std::find(keys.begin(), keys.end(), parsed.get<std::string>()) != keys.end();
      },
      false);
}

}  // namespace

Command add_validate_command(CLI::App& parent) {
  struct Options {
    std::string record;
    std::string map;
    MapScale scale;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "validate",
      "Check a rhocop-run/1 or /2 record against the true map (every rule of the format)");
  app->add_option("RUN", o->record, "The record (JSON)")->required();
  app->add_option("--map", o->map, "The true map (default: the record's map.source)");
  add_map_scale_options(*app, o->scale, "Coarsen a ROS map as the mission did");
  return {
      app, [o] {
        const std::string text = read_file(o->record, limits::kMaxRecordBytes);
        const std::string map = o->map.empty() ? map_of_record(text, o->record, o->scale) : o->map;
        const WorkspaceGrid truth = load_map_argument(map, o->scale);
        const auto problems = validate_run_record(text, truth);
        if (problems.empty()) {
          const std::string format =
              record_fields(text, {"format"}).at("format").get<std::string>();
          std::cout << "rhocop: " << o->record << ": a correct " << format << " record\n";
          return kExitOk;
        }
        for (const std::string& p : problems) {
          std::cout << o->record << ": " << p << '\n';
        }
        std::cerr << "rhocop: " << o->record << ": " << problems.size() << " problem(s) found\n";
        return kExitIncorrect;
      }};
}

std::string map_of_record(const std::string& record_json, const std::string& record,
                          MapScale& scale) {
  const auto doc = record_fields(record_json, {"map"});
  const bool named = doc.is_object() && doc.contains("map") && doc.at("map").is_object() &&
                     doc.at("map").contains("source") && doc.at("map").at("source").is_string();
  if (!named) {
    throw Error(record + ": the record names no map.source; give --map");
  }
  const auto& map = doc.at("map");
  if (!scale.cell_size && map.contains("cell_size_m") && map.at("cell_size_m").is_number()) {
    scale.cell_size = map.at("cell_size_m").get<double>();
  }
  if (!scale.occupied_fraction && map.contains("occupied_fraction") &&
      map.at("occupied_fraction").is_number()) {
    scale.occupied_fraction = map.at("occupied_fraction").get<double>();
  }
  if (!scale.unknown_pixels && map.contains("unknown_pixels") &&
      map.at("unknown_pixels").is_string()) {
    scale.unknown_pixels = map.at("unknown_pixels").get<std::string>();
  }
  const auto source = doc.at("map").at("source").get<std::string>();
  return source == kDefaultWorkspaceName ? source : path_in_record(source, record).string();
}

}  // namespace rhocop::cli
