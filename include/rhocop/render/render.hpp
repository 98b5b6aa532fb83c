#pragma once
/// @file
/// Pictures of a mission (the paper's Fig. 5-7): a frame per horizon, the
/// plots of coverage over time, and a self-contained HTML page that replays
/// the mission. Drawn with cairo.

#include <filesystem>
#include <string>
#include <string_view>

#include "rhocop/render/replay.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

enum class ImageFormat : std::uint8_t { png, svg };

/// The colours frames use, as 0xRRGGBB; the tests look for them.
namespace palette {
inline constexpr std::uint32_t kUnexplored = 0x9E9E9E;
inline constexpr std::uint32_t kUnexploredObstacle = 0x858585;  ///< a true obstacle not yet seen
inline constexpr std::uint32_t kVisible = 0xFAFAFA;
inline constexpr std::uint32_t kObstacle = 0x202020;
inline constexpr std::uint32_t kCovered = 0x8FD18F;
inline constexpr std::uint32_t kActive = 0x1F5FD0;
inline constexpr std::uint32_t kDormant = 0xF08C00;
inline constexpr std::uint32_t kDropped = 0x707070;
inline constexpr std::uint32_t kFailed = 0xD0202A;
inline constexpr std::uint32_t kBox = 0x8E44AD;
}  // namespace palette

/// Pixels per cell that keep a frame of `replay` within about 1000 pixels a
/// side (at least 2, at most 24).
[[nodiscard]] int default_cell_pixels(const MissionReplay& replay) noexcept;

/// Height of the caption band under a frame, in pixels.
inline constexpr int kCaptionPixels = 28;

/// Frame `frame` of `replay` (cells by state over the true obstacles,
/// robots with their headings coloured by role, cluster boxes, a caption
/// with horizon, L, covered cells and active robots), width x cell_pixels
/// by height x cell_pixels + kCaptionPixels. Throws Error when the file
/// cannot be written or `frame` is out of range.
void write_frame(const MissionReplay& replay, const WorkspaceGrid& truth, std::size_t frame,
                 const std::filesystem::path& file, ImageFormat format, int cell_pixels);

/// Three plots, each as PNG and SVG in `dir`: `coverage` (covered cells
/// against time steps), `robots` (operational robots against covered
/// cells, Fig. 6) and `planning` (planning time per horizon).
void write_plots(const MissionReplay& replay, const std::filesystem::path& dir);

/// One HTML page, with the record and the true map inside and no request
/// to anything outside it, that replays the mission on a canvas: play,
/// pause, step, a timeline slider, speed and the metrics. Opening it with
/// `#frame=last` shows the last frame.
[[nodiscard]] std::string replay_html(std::string_view record_json, const WorkspaceGrid& truth);

}  // namespace rhocop
