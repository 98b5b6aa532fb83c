#include "rhocop/render/render.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"

namespace rhocop {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

void set_rgb(cairo_t* cr, std::uint32_t rgb, double alpha = 1.0) {
  cairo_set_source_rgba(cr, ((rgb >> 16) & 0xFF) / 255.0, ((rgb >> 8) & 0xFF) / 255.0,
                        (rgb & 0xFF) / 255.0, alpha);
}

/// A drawing target of `width` x `height` pixels: an image surface written
/// as PNG, or an SVG file written as it is drawn.
class Canvas {
 public:
  Canvas(const std::filesystem::path& file, ImageFormat format, int width, int height)
      : file_(file), format_(format) {
    if (format == ImageFormat::svg) {
      surface_.reset(cairo_svg_surface_create(file.c_str(), width, height));
    } else {
      surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
    }
    if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
      throw Error(fmt::format("{}: cannot draw: {}", file.string(),
                              cairo_status_to_string(cairo_surface_status(surface_.get()))));
    }
    cr_.reset(cairo_create(surface_.get()));
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  ~Canvas() = default;

  [[nodiscard]] cairo_t* cr() const { return cr_.get(); }

  /// Writes the file (PNG) or finishes it (SVG); throws Error on failure.
  void finish() {
    cr_.reset();
    cairo_status_t status = CAIRO_STATUS_SUCCESS;
    if (format_ == ImageFormat::png) {
      status = cairo_surface_write_to_png(surface_.get(), file_.c_str());
    } else {
      cairo_surface_finish(surface_.get());
      status = cairo_surface_status(surface_.get());
    }
    if (status != CAIRO_STATUS_SUCCESS) {
      throw Error(
          fmt::format("{}: cannot write: {}", file_.string(), cairo_status_to_string(status)));
    }
  }

 private:
  std::filesystem::path file_;
  ImageFormat format_;
  Surface surface_;
  Context cr_;
};

std::uint32_t role_colour(ReplayRole role) {
  switch (role) {
    case ReplayRole::active: return palette::kActive;
    case ReplayRole::dormant: return palette::kDormant;
    case ReplayRole::dropped: return palette::kDropped;
    case ReplayRole::failed: return palette::kFailed;
  }
  return palette::kActive;
}

/// A robot's outline by its type: a disc for the first type (every robot
/// of a rhocop-run/1 record), then a square, a diamond and a hexagon, in
/// turn; the caller fills it.
void robot_shape(cairo_t* cr, int type, double cx, double cy, double px) {
  const int corners = std::array{0, 4, 4, 6}[static_cast<std::size_t>(type % 4)];
  if (corners == 0) {
    cairo_arc(cr, cx, cy, 0.42 * px, 0, 2 * std::numbers::pi);
    return;
  }
  // The square stands on a side, the diamond on a corner.
  const double turn = type % 4 == 1 ? std::numbers::pi / 4 : 0.0;
  const double radius = type % 4 == 1 ? 0.58 * px : 0.48 * px;
  for (int k = 0; k < corners; ++k) {
    const double a = turn + 2 * std::numbers::pi * k / corners;
    cairo_line_to(cr, cx + radius * std::cos(a), cy + radius * std::sin(a));
  }
  cairo_close_path(cr);
}

double heading_angle(Heading h) {
  // y grows downward in the image, as in the grid: south is +y.
  switch (h) {
    case Heading::east: return 0.0;
    case Heading::south: return std::numbers::pi / 2;
    case Heading::west: return std::numbers::pi;
    case Heading::north: return -std::numbers::pi / 2;
  }
  return 0.0;
}

void draw_text(cairo_t* cr, double x, double y, double size, const std::string& text) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

}  // namespace

int default_cell_pixels(const MissionReplay& replay) noexcept {
  const int side = std::max(replay.width, replay.height);
  return std::clamp(1000 / std::max(1, side), 2, 24);
}

void write_frame(const MissionReplay& replay, const WorkspaceGrid& truth, std::size_t frame,
                 const std::filesystem::path& file, ImageFormat format, int cell_pixels) {
  if (frame >= replay.frames.size()) {
    throw Error(fmt::format("frame {}: the record has {} frames", frame, replay.frames.size()));
  }
  if (truth.width() != replay.width || truth.height() != replay.height) {
    throw Error(fmt::format("the map is {} x {}, the record's {} x {}", truth.width(),
                            truth.height(), replay.width, replay.height));
  }
  if (cell_pixels < 1 || cell_pixels > 64) {
    throw Error(fmt::format("{} pixels a cell: must be 1 to 64", cell_pixels));
  }
  const ReplayFrame& f = replay.frames[frame];
  const double px = cell_pixels;
  const int width = replay.width * cell_pixels;
  const int height = replay.height * cell_pixels + kCaptionPixels;
  Canvas canvas(file, format, width, height);
  cairo_t* cr = canvas.cr();
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (int y = 0; y < replay.height; ++y) {
    for (int x = 0; x < replay.width; ++x) {
      std::uint32_t colour = palette::kUnexplored;
      switch (static_cast<ReplayCell>(f.cells(y, x))) {
        case ReplayCell::unexplored:
          colour = truth.is_free({x, y}) ? palette::kUnexplored : palette::kUnexploredObstacle;
          break;
        case ReplayCell::visible: colour = palette::kVisible; break;
        case ReplayCell::obstacle: colour = palette::kObstacle; break;
        case ReplayCell::covered: colour = palette::kCovered; break;
      }
      set_rgb(cr, colour);
      cairo_rectangle(cr, x * px, y * px, px, px);
      cairo_fill(cr);
    }
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  set_rgb(cr, palette::kBox);
  cairo_set_line_width(cr, std::max(1.0, px / 8));
  for (const GridRect& b : f.boxes) {
    cairo_rectangle(cr, b.x0 * px + 0.5, b.y0 * px + 0.5, (b.x1 - b.x0 + 1) * px - 1,
                    (b.y1 - b.y0 + 1) * px - 1);
    cairo_stroke(cr);
  }
  for (std::size_t i = 0; i < f.robots.size(); ++i) {
    const ReplayRobot& r = f.robots[i];
    const double cx = (r.state.cell.x + 0.5) * px;
    const double cy = (r.state.cell.y + 0.5) * px;
    set_rgb(cr, role_colour(r.role));
    robot_shape(cr, r.type, cx, cy, px);
    cairo_fill(cr);
    if (replay.motions[i] == MotionModelKind::turtlebot && px >= 6) {
      const double a = heading_angle(r.state.heading);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_move_to(cr, cx + 0.40 * px * std::cos(a), cy + 0.40 * px * std::sin(a));
      cairo_line_to(cr, cx + 0.15 * px * std::cos(a + 2.3), cy + 0.15 * px * std::sin(a + 2.3));
      cairo_line_to(cr, cx + 0.15 * px * std::cos(a - 2.3), cy + 0.15 * px * std::sin(a - 2.3));
      cairo_close_path(cr);
      cairo_fill(cr);
    }
  }
  set_rgb(cr, 0xFFFFFF);
  cairo_rectangle(cr, 0, replay.height * px, width, kCaptionPixels);
  cairo_fill(cr);
  set_rgb(cr, 0x000000);
  const std::string tick =
      replay.step_end_ticks.empty() ? "" : fmt::format(", tick {}", replay.tick_of_step(f.step));
  const std::string caption =
      f.length > 0
          ? fmt::format("horizon {}, L {}{}, covered {} / {}, active {}", f.horizon, f.length, tick,
                        f.covered, replay.reachable_free_cells, f.active_robots())
          : fmt::format("end after {} horizons{}, covered {} / {}", f.horizon, tick, f.covered,
                        replay.reachable_free_cells);
  draw_text(cr, 4, replay.height * px + kCaptionPixels - 9, 13, caption);
  canvas.finish();
}

namespace {

struct Series {
  std::vector<std::pair<double, double>> points;
  std::uint32_t colour;
  std::string label;
};

/// A tick spacing of 1, 2 or 5 times a power of ten giving about five ticks
/// up to `max`.
double tick_step(double max) {
  const double rough = max / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= rough) {
      return m * power;
    }
  }
  return 10.0 * power;
}

/// A line plot with axes, ticks, labels and a legend.
void plot(const std::filesystem::path& file, ImageFormat format, const std::string& title,
          const std::string& x_label, const std::string& y_label,
          const std::vector<Series>& series) {
  constexpr int kWidth = 720;
  constexpr int kHeight = 440;
  constexpr double kLeft = 80;
  constexpr double kRight = 24;
  constexpr double kBottom = 55;
  // The title, then the legend, one line a series, above the plot area.
  const double kTop = 44.0 + 18.0 * static_cast<double>(series.size());
  double x_max = 1e-9;
  double y_max = 1e-9;
  for (const Series& s : series) {
    for (const auto& [x, y] : s.points) {
      x_max = std::max(x_max, x);
      y_max = std::max(y_max, y);
    }
  }
  Canvas canvas(file, format, kWidth, kHeight);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double x_step = tick_step(x_max);
  const double y_step = tick_step(y_max * 1.02);  // headroom: a line at the maximum shows
  x_max = std::ceil(x_max / x_step) * x_step;
  y_max = std::ceil(y_max * 1.02 / y_step) * y_step;
  const double w = kWidth - kLeft - kRight;
  const double h = kHeight - kTop - kBottom;
  const auto sx = [&](double x) { return kLeft + w * x / x_max; };
  const auto sy = [&](double y) { return kTop + h * (1.0 - y / y_max); };
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, kLeft, kTop);
  cairo_line_to(cr, kLeft, kTop + h);
  cairo_line_to(cr, kLeft + w, kTop + h);
  cairo_stroke(cr);
  const auto x_ticks = static_cast<int>(std::lround(x_max / x_step));
  const auto y_ticks = static_cast<int>(std::lround(y_max / y_step));
  for (int k = 0; k <= x_ticks; ++k) {
    const double fx = k * x_step;
    cairo_move_to(cr, sx(fx), kTop + h);
    cairo_line_to(cr, sx(fx), kTop + h + 5);
    cairo_stroke(cr);
    draw_text(cr, sx(fx) - 8, kTop + h + 18, 11, fmt::format("{:.4g}", fx));
  }
  for (int k = 0; k <= y_ticks; ++k) {
    const double fy = k * y_step;
    cairo_move_to(cr, kLeft - 5, sy(fy));
    cairo_line_to(cr, kLeft, sy(fy));
    cairo_stroke(cr);
    const std::string tick = fmt::format("{:.4g}", fy);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, tick.c_str(), &extents);
    draw_text(cr, kLeft - 9 - extents.x_advance, sy(fy) + 4, 11, tick);
  }
  draw_text(cr, kLeft, 24, 15, title);
  draw_text(cr, kLeft + w / 2 - 40, kHeight - 12, 12, x_label);
  cairo_save(cr);
  cairo_translate(cr, 16, kTop + h / 2 + 40);
  cairo_rotate(cr, -std::numbers::pi / 2);
  draw_text(cr, 0, 0, 12, y_label);
  cairo_restore(cr);
  double legend_y = 46;
  for (const Series& s : series) {
    set_rgb(cr, s.colour);
    cairo_set_line_width(cr, 2);
    bool first = true;
    for (const auto& [x, y] : s.points) {
      if (first) {
        cairo_move_to(cr, sx(x), sy(y));
        first = false;
      } else {
        cairo_line_to(cr, sx(x), sy(y));
      }
    }
    cairo_stroke(cr);
    cairo_rectangle(cr, kLeft, legend_y - 6, 18, 4);
    cairo_fill(cr);
    set_rgb(cr, 0x000000);
    draw_text(cr, kLeft + 24, legend_y, 12, s.label);
    legend_y += 18;
  }
  canvas.finish();
}

}  // namespace

void write_plots(const MissionReplay& replay, const std::filesystem::path& dir) {
  create_folder(dir);
  Series coverage{{}, palette::kActive, "covered cells"};
  for (std::size_t t = 0; t < replay.covered_at_step.size(); ++t) {
    coverage.points.emplace_back(static_cast<double>(t),
                                 static_cast<double>(replay.covered_at_step[t]));
  }
  Series reachable{{{0.0, static_cast<double>(replay.reachable_free_cells)},
                    {static_cast<double>(replay.covered_at_step.size() - 1),
                     static_cast<double>(replay.reachable_free_cells)}},
                   palette::kDropped,
                   "reachable free cells"};
  Series robots{{}, palette::kDormant, "operational robots"};
  Series active{{}, palette::kActive, "active robots"};
  Series planning{{}, palette::kBox, "planning time (ms)"};
  for (const ReplayFrame& f : replay.frames) {
    robots.points.emplace_back(static_cast<double>(f.covered), f.operational_robots());
    if (f.length > 0) {
      active.points.emplace_back(static_cast<double>(f.covered), f.active_robots());
      planning.points.emplace_back(f.horizon, 1000.0 * f.planning_time_s);
    }
  }
  for (const auto& [format, ext] :
       {std::pair{ImageFormat::png, ".png"}, std::pair{ImageFormat::svg, ".svg"}}) {
    plot(dir / (std::string("coverage") + ext), format, "Coverage over time", "time step", "cells",
         {coverage, reachable});
    plot(dir / (std::string("robots") + ext), format, "Operational robots against covered cells",
         "covered cells", "robots", {robots, active});
    plot(dir / (std::string("planning") + ext), format, "Planning time per horizon", "horizon",
         "milliseconds", {planning});
  }
}

}  // namespace rhocop
