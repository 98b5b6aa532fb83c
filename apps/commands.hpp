#pragma once
// The subcommands of the rhocop CLI. Each registers its options on the
// parent app and returns what to run when it is the one chosen.

#include <CLI/CLI.hpp>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/default_workspace.hpp"
#include "rhocop/workspace/map_loaders.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rhocop::cli {

/// Exit statuses of the CLI (docs/cli.md lists them).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;       ///< an input or parameter rhocop refuses
inline constexpr int kExitUsage = 2;          ///< bad command line
inline constexpr int kExitNoResult = 3;       ///< a mission ended incomplete, a solve found no plan
inline constexpr int kExitIncorrect = 4;      ///< validate: the record breaks the run format
inline constexpr int kExitFile = 5;           ///< a file could not be read or written
inline constexpr int kExitInternal = 70;      ///< a bug in rhocop (sysexits' EX_SOFTWARE)
inline constexpr int kExitInterrupted = 130;  ///< SIGINT, as a shell reports it

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Accepts one of the library's names for something (a mode, a planner, a
/// suite), in the order it lists them.
inline CLI::IsMember one_of(const std::vector<std::string_view>& names) {
  return CLI::IsMember(std::vector<std::string>(names.begin(), names.end()));
}

/// Accepts a finite number of metres above zero.
inline CLI::Validator positive_metres() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !(value > 0.0) || value > 1e6) {
          return "must be a positive number of metres, got '" + text + "'";
        }
        return {};
      },
      "METRES>0");
}

/// Accepts a finite number from `low` to `high` (above `low` when `above`
/// is set); NaN and the infinities are out of range like any other value.
inline CLI::Validator finite_number(double low, double high, bool above = false) {
  const std::string range = fmt::format("{} {} to {}", above ? "above" : "from", low, high);
  return CLI::Validator(
      [=](const std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < low ||
            (above && value <= low) || value > high) {
          return fmt::format("'{}' is not a number {}", text, range);
        }
        return {};
      },
      fmt::format("FLOAT {}", range));
}

/// Accepts a whole number from 0 to 2^64 - 1 written in decimal digits:
/// "-1", "1e23" and 2^64 are refused rather than wrapped or rounded.
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
          return fmt::format("'{}' is not a whole number from 0 to 2^64 - 1", text);
        }
        return {};
      },
      "0..2^64-1");
}

/// Refuses an empty value: `--out ""` would otherwise mean "no output".
inline CLI::Validator non_empty() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return text.empty() ? std::string("must not be empty") : std::string();
      },
      "");
}

/// How a command coarsens a ROS map: --cell-size, --occupied-fraction and
/// --unknown-pixels (run, info, validate and render alike).
struct MapScale {
  std::optional<double> cell_size;
  std::optional<double> occupied_fraction;
  std::optional<std::string> unknown_pixels;  ///< unknown, free or obstacle

  [[nodiscard]] CoarseningPolicy policy() const {
    CoarseningPolicy p;
    p.occupied_fraction = occupied_fraction.value_or(0.0);
    if (unknown_pixels) {
      p.unknown_as = *unknown_pixels == "free"       ? CellState::free
                     : *unknown_pixels == "obstacle" ? CellState::obstacle
                                                     : CellState::unknown;
    }
    return p;
  }
};

/// Adds --cell-size (described by `cell_size_help`), --occupied-fraction
/// and --unknown-pixels to `app`.
inline void add_map_scale_options(CLI::App& app, MapScale& scale,
                                  const std::string& cell_size_help) {
  app.add_option("--cell-size", scale.cell_size, cell_size_help)->check(positive_metres());
  app.add_option("--occupied-fraction", scale.occupied_fraction,
                 "Coarsening: a cell is free while at most this fraction of its pixels is not, "
                 "else an obstacle if its obstacle pixels alone exceed it (default 0: any pixel)")
      ->check(finite_number(0.0, 0.999));
  app.add_option("--unknown-pixels", scale.unknown_pixels,
                 "Coarsening: unknown pixels count as unknown (default), free or obstacle")
      ->check(CLI::IsMember({"unknown", "free", "obstacle"}));
}

/// The workspace a command's MAP argument names: a map file, or the
/// embedded default workspace when it is empty or "<default>" (which a
/// cell size cannot coarsen: it has no resolution).
inline WorkspaceGrid load_map_argument(const std::string& map, const MapScale& scale) {
  if (!map.empty() && map != kDefaultWorkspaceName) {
    if (!scale.cell_size && (scale.occupied_fraction || scale.unknown_pixels)) {
      throw Error("--occupied-fraction and --unknown-pixels apply only with --cell-size");
    }
    return load_workspace(map, scale.cell_size, scale.policy()).grid;
  }
  if (scale.cell_size) {
    throw Error("--cell-size needs a ROS map (YAML): the default workspace has no resolution");
  }
  return default_workspace();
}

/// The map a record's `map.source` names, for commands given no --map; the
/// record's `map.cell_size_m`, `occupied_fraction` and `unknown_pixels`
/// fill what `scale` does not set already.
std::string map_of_record(const std::string& record_json, const std::string& record,
                          MapScale& scale);

/// `rhocop info [MAP] [--cell-size M]`: the counts of a workspace as JSON.
Command add_info_command(CLI::App& parent);

/// `rhocop solve PROBLEM.json [--out PLAN.json] [--planner NAME]
/// [--time-limit S] [--resource-limit N]`: one cluster problem, one plan.
Command add_solve_command(CLI::App& parent);

/// `rhocop run [...]`: a whole mission, its summary, and its record.
Command add_run_command(CLI::App& parent);

/// `rhocop validate RUN.json [--map MAP]`: the record against the map.
Command add_validate_command(CLI::App& parent);

/// `rhocop bench --suite paper|maps|scale [...]`: a suite of missions.
Command add_bench_command(CLI::App& parent);

/// What `render` (and `run`, after its mission) draws.
struct RenderOutputs {
  std::string png_dir;
  std::string svg_dir;
  std::string plots_dir;
  std::string html;
  int every = 1;
  std::optional<int> cell_pixels;
  [[nodiscard]] bool any() const {
    return !png_dir.empty() || !svg_dir.empty() || !plots_dir.empty() || !html.empty();
  }
};

/// Registers --png, --svg, --every, --cell-pixels, --plots and --html.
void add_render_options(CLI::App& app, RenderOutputs& outputs);

/// Draws what `outputs` asks for from a correct record and its map.
void render_outputs(const std::string& record_json, const WorkspaceGrid& truth,
                    const RenderOutputs& outputs);

/// `rhocop render RUN.json [--map MAP] [pictures]`: frames, plots, a replay.
Command add_render_command(CLI::App& parent);

}  // namespace rhocop::cli
