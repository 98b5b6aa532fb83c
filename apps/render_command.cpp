#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace rhocop::cli {
namespace {

struct RenderOptions {
  std::string record;
  std::string map;
  MapScale scale;
  RenderOutputs outputs;
};

int render(RenderOptions& o) {
  if (!o.outputs.any()) {
    throw Error("nothing to render: give --png, --svg, --plots or --html");
  }
  const std::string text = read_file(o.record, limits::kMaxRecordBytes);
  const std::string map = o.map.empty() ? map_of_record(text, o.record, o.scale) : o.map;
  const WorkspaceGrid truth = load_map_argument(map, o.scale);
  const auto problems = validate_run_record(text, truth);
  if (!problems.empty()) {
    throw Error(
        fmt::format("{}: not a correct record ({} problems, first: {}); rhocop validate "
                    "lists them",
                    o.record, problems.size(), problems.front()));
  }
  render_outputs(text, truth, o.outputs);
  return kExitOk;
}

}  // namespace

void add_render_options(CLI::App& app, RenderOutputs& outputs) {
  auto* group = "Pictures";
  app.add_option("--png", outputs.png_dir, "Write a PNG frame per horizon into this folder")
      ->group(group);
  app.add_option("--svg", outputs.svg_dir, "Write an SVG frame per horizon into this folder")
      ->group(group);
  app.add_option("--every", outputs.every, "Only every K-th horizon's frame (and the last)")
      ->group(group)
      ->check(CLI::Range(1, 1000000));
  app.add_option("--cell-pixels", outputs.cell_pixels, "Pixels a cell (default: fit ~1000 px)")
      ->group(group)
      ->check(CLI::Range(1, 64));
  app.add_option("--plots", outputs.plots_dir,
                 "Write coverage, robots and planning plots (PNG and SVG) into this folder")
      ->group(group);
  app.add_option("--html", outputs.html, "Write a self-contained HTML replay of the mission")
      ->group(group);
}

namespace {

// The frames an earlier render left in `dir` (frame-NNNNN.png or .svg, and
// nothing else), so that a shorter mission's frames are not followed by a
// longer one's.
void remove_frames(const std::filesystem::path& dir, const std::string& extension) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.size() == 11 + extension.size() && name.starts_with("frame-") &&
                       entry.path().extension() == extension &&
                       std::all_of(name.begin() + 6, name.begin() + 11,
                                   [](char c) { return c >= '0' && c <= '9'; });
    if (frame && entry.is_regular_file(ec)) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

}  // namespace

void render_outputs(const std::string& record_json, const WorkspaceGrid& truth,
                    const RenderOutputs& outputs) {
  const MissionReplay replay = parse_replay(record_json);
  const int px = outputs.cell_pixels.value_or(default_cell_pixels(replay));
  for (const auto& [dir, format] : {std::pair{outputs.png_dir, ImageFormat::png},
                                    std::pair{outputs.svg_dir, ImageFormat::svg}}) {
    if (dir.empty()) {
      continue;
    }
    create_folder(dir);
    remove_frames(dir, format == ImageFormat::png ? ".png" : ".svg");
    const std::size_t last = replay.frames.size() - 1;
    for (std::size_t k = 0; k <= last; ++k) {
      if (k % static_cast<std::size_t>(outputs.every) != 0 && k != last) {
        continue;
      }
      const auto file =
          std::filesystem::path(dir) /
          fmt::format("frame-{:05}.{}", k, format == ImageFormat::png ? "png" : "svg");
      write_frame(replay, truth, k, file, format, px);
    }
  }
  if (!outputs.plots_dir.empty()) {
    write_plots(replay, outputs.plots_dir);
  }
  if (!outputs.html.empty()) {
    write_file(outputs.html, replay_html(record_json, truth));
  }
}

Command add_render_command(CLI::App& parent) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* app = parent.add_subcommand(
      "render", "Draw a mission record: frames, plots and an HTML replay (docs/cli.md)");
  app->add_option("RUN", o->record, "The record (JSON)")->required();
  app->add_option("--map", o->map, "The true map (default: the record's map.source)");
  add_map_scale_options(*app, o->scale, "Coarsen a ROS map as the mission did");
  add_render_options(*app, o->outputs);
  return {app, [o] { return render(*o); }};
}

}  // namespace rhocop::cli
