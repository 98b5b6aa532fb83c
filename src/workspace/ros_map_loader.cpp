#include <fmt/format.h>
#include <png.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/text_cursor.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {
namespace {

/// Reads the header of a PGM image: tokens separated by whitespace, with
/// '#' comments to the end of a line, tracking lines and columns.
class PgmHeaderReader {
 public:
  PgmHeaderReader(std::string_view bytes, const std::string& source)
      : bytes_(bytes), source_(source) {}

  /// The next decimal token as an unsigned number; `what` names it.
  std::int64_t number(std::string_view what) {
    skip_space_and_comments();
    const int line = line_;
    const int column = column_;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_])) != 0) {
      advance();
      if (pos_ - start > 9) {
        throw ParseError(source_, line, column, fmt::format("{} is too large", what));
      }
    }
    if (pos_ == start) {
      throw ParseError(source_, line, column,
                       pos_ < bytes_.size() ? fmt::format("expected the {}, got {}", what,
                                                          detail::quoted_char(bytes_[pos_]))
                                            : fmt::format("image ends before its {}", what));
    }
    return *detail::parse_integer<std::int64_t>(bytes_.substr(start, pos_ - start));
  }

  /// After the last header value: exactly one whitespace byte.
  void single_whitespace() {
    if (pos_ >= bytes_.size() || std::isspace(static_cast<unsigned char>(bytes_[pos_])) == 0) {
      throw ParseError(source_, line_, column_, "expected one whitespace byte before the raster");
    }
    advance();
  }

  [[nodiscard]] std::size_t position() const { return pos_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') {
          advance();
        }
      } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        advance();
      } else {
        break;
      }
    }
  }
  void advance() {
    if (bytes_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

 private:
  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 2;  // past the magic number
  int line_ = 1;
  int column_ = 3;
};

/// Throws when an image of width x height pixels (PGM or PNG) is larger
/// than a map may be; `line` is where its header says so (0: unknown).
void check_image_size(const std::string& source, int line, std::int64_t width,
                      std::int64_t height) {
  if (width > limits::kMaxMapSide || height > limits::kMaxMapSide ||
      width * height > limits::kMaxMapCells) {
    throw ParseError(source, line, 0,
                     fmt::format("image of {} x {} pixels exceeds the limits of {} per side and "
                                 "{} in all",
                                 width, height, limits::kMaxMapSide, limits::kMaxMapCells));
  }
}

CellState classify(std::int64_t value, std::int64_t maxval, const OccupancyThresholds& t) {
  const double v = static_cast<double>(value) / static_cast<double>(maxval);
  const double p = t.negate ? v : 1.0 - v;
  if (p > t.occupied_thresh) {
    return CellState::obstacle;
  }
  if (p < t.free_thresh) {
    return CellState::free;
  }
  return CellState::unknown;
}

}  // namespace

WorkspaceGrid parse_pgm_occupancy(std::string_view bytes, const std::string& source,
                                  const OccupancyThresholds& thresholds) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw ParseError(source, 1, 1,
                     "not a PGM image (magic number P5 or P2); map images must be PGM or PNG");
  }
  const bool binary = bytes[1] == '5';
  PgmHeaderReader reader(bytes, source);
  const int width_line = (reader.skip_space_and_comments(), reader.line());
  const std::int64_t width = reader.number("width");
  const std::int64_t height = reader.number("height");
  if (width < 1 || height < 1) {
    throw ParseError(source, width_line, 0,
                     fmt::format("image of {} x {} pixels is empty", width, height));
  }
  check_image_size(source, width_line, width, height);
  const int maxval_line = (reader.skip_space_and_comments(), reader.line());
  const std::int64_t maxval = reader.number("maximum value");
  if (maxval < 1 || maxval > 65535) {
    throw ParseError(source, maxval_line, 0,
                     fmt::format("maximum value {} is outside 1..65535", maxval));
  }
  const auto pixels = static_cast<std::size_t>(width * height);
  if (binary) {
    reader.single_whitespace();
  }
  // The raster must be there before the grid is allocated: a binary pixel
  // takes one or two bytes, a plain one a digit and a separator.
  const std::size_t bytes_per_pixel = !binary ? 2 : maxval < 256 ? 1 : 2;
  const std::size_t need = binary ? pixels * bytes_per_pixel : 2 * pixels - 1;
  const std::size_t have = bytes.size() - reader.position();
  if (have < need) {
    throw ParseError(
        source, 0, 0,
        binary
            ? fmt::format("raster has {} bytes, {} x {} pixels of {} byte(s) need {}", have, width,
                          height, bytes_per_pixel, need)
            : fmt::format("raster has {} bytes, too few for {} x {} values", have, width, height));
  }
  WorkspaceGrid grid(static_cast<int>(width), static_cast<int>(height));
  if (binary) {
    const auto* raster = reinterpret_cast<const unsigned char*>(bytes.data() + reader.position());
    for (std::size_t i = 0; i < pixels; ++i) {
      std::int64_t v = raster[i * bytes_per_pixel];
      if (bytes_per_pixel == 2) {
        v = (v << 8) | raster[i * bytes_per_pixel + 1];
      }
      if (v > maxval) {
        throw ParseError(
            source, 0, 0,
            fmt::format("pixel {} has value {}, above the maximum value {}", i, v, maxval));
      }
      grid.set({static_cast<int>(i % static_cast<std::size_t>(width)),
                static_cast<int>(i / static_cast<std::size_t>(width))},
               classify(v, maxval, thresholds));
    }
    return grid;
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    reader.skip_space_and_comments();
    const int line = reader.line();
    const int column = reader.column();
    const std::int64_t v = reader.number("next pixel value");
    if (v > maxval) {
      throw ParseError(source, line, column,
                       fmt::format("pixel value {} is above the maximum value {}", v, maxval));
    }
    grid.set({static_cast<int>(i % static_cast<std::size_t>(width)),
              static_cast<int>(i / static_cast<std::size_t>(width))},
             classify(v, maxval, thresholds));
  }
  return grid;
}

namespace {

/// Reads the fields of a map_server YAML document, each error naming the
/// field and where it stands.
class YamlFields {
 public:
  YamlFields(const YAML::Node& root, const std::string& source) : root_(root), source_(source) {}

  YAML::Node required(const char* key) const {
    const YAML::Node node = root_[key];
    if (!node) {
      throw ParseError(source_, 0, 0, fmt::format("field '{}' is missing", key));
    }
    return node;
  }

  [[noreturn]] void fail(const YAML::Node& node, const char* key, std::string_view what) const {
    const YAML::Mark mark = node.Mark();
    throw ParseError(source_, mark.line + 1, mark.column + 1,
                     fmt::format("field '{}': {}", key, what));
  }

  double number(const char* key) const {
    const YAML::Node node = required(key);
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(node, key, "expected a number");
    }
    return value;
  }

  double fraction(const char* key) const {
    const double value = number(key);
    if (value < 0.0 || value > 1.0) {
      fail(root_[key], key, fmt::format("{} is outside 0..1", value));
    }
    return value;
  }

  std::string text(const char* key) const {
    const YAML::Node node = required(key);
    if (!node.IsScalar() || node.Scalar().empty()) {
      fail(node, key, "expected a non-empty string");
    }
    return node.Scalar();
  }

  bool flag(const char* key) const {
    const YAML::Node node = required(key);
    if (node.IsScalar()) {
      const std::string& s = node.Scalar();
      if (s == "0" || s == "false") {
        return false;
      }
      if (s == "1" || s == "true") {
        return true;
      }
    }
    fail(node, key, "expected 0, 1, true or false");
  }

  std::array<double, 3> triple(const char* key) const {
    const YAML::Node node = required(key);
    std::array<double, 3> out{};
    if (!node.IsSequence() || node.size() != 3) {
      fail(node, key, "expected a list of three numbers [x, y, yaw]");
    }
    for (std::size_t i = 0; i < 3; ++i) {
      if (!node[i].IsScalar() || !YAML::convert<double>::decode(node[i], out[i]) ||
          !std::isfinite(out[i])) {
        fail(node, key, "expected a list of three numbers [x, y, yaw]");
      }
    }
    return out;
  }

  [[nodiscard]] bool has(const char* key) const { return static_cast<bool>(root_[key]); }

 private:
  const YAML::Node& root_;
  const std::string& source_;
};

constexpr std::string_view kPngSignature = "\x89PNG\r\n\x1a\n";

/// libpng's simplified reader, freed however the read ends.
struct PngReader {
  png_image image{};
  PngReader() { image.version = PNG_IMAGE_VERSION; }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
  ~PngReader() { png_image_free(&image); }
};

}  // namespace

WorkspaceGrid parse_png_occupancy(std::string_view bytes, const std::string& source,
                                  const OccupancyThresholds& thresholds) {
  PngReader png;
  if (png_image_begin_read_from_memory(&png.image, bytes.data(), bytes.size()) == 0) {
    throw ParseError(source, 0, 0, fmt::format("not a readable PNG image: {}", png.image.message));
  }
  const std::int64_t width = png.image.width;
  const std::int64_t height = png.image.height;
  check_image_size(source, 0, width, height);
  // The raster must be there before it is allocated: deflate shrinks data
  // by at most 1032:1, and a row holds a filter byte and at least a bit a
  // pixel.
  const std::int64_t smallest = height * (1 + (width + 7) / 8) / 1032;
  if (std::cmp_less(bytes.size(), smallest)) {
    throw ParseError(source, 0, 0,
                     fmt::format("PNG image of {} x {} pixels in {} bytes: its pixels need at "
                                 "least {}",
                                 width, height, bytes.size(), smallest));
  }
  const bool alpha = (png.image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> rgba(PNG_IMAGE_SIZE(png.image));
  if (png_image_finish_read(&png.image, nullptr, rgba.data(), 0, nullptr) == 0) {
    throw ParseError(source, 0, 0, fmt::format("PNG image cannot be read: {}", png.image.message));
  }
  WorkspaceGrid grid(static_cast<int>(width), static_cast<int>(height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const png_byte* p = &rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                     static_cast<std::size_t>(x))];
      const bool transparent = alpha && p[3] == 0;
      // map_server's integer mean of the colour channels.
      const std::int64_t v = (std::int64_t{p[0]} + p[1] + p[2]) / 3;
      grid.set({x, y}, transparent && thresholds.transparent_unknown
                           ? CellState::unknown
                           : classify(v, 255, thresholds));
    }
  }
  return grid;
}

WorkspaceGrid parse_occupancy_image(std::string_view bytes, const std::string& source,
                                    const OccupancyThresholds& thresholds) {
  return bytes.starts_with(kPngSignature) ? parse_png_occupancy(bytes, source, thresholds)
                                          : parse_pgm_occupancy(bytes, source, thresholds);
}

RosMapMetadata parse_ros_map_yaml(std::string_view text, const std::string& source,
                                  const std::filesystem::path& folder) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
  if (!root.IsMap()) {
    throw ParseError(source, 1, 1, "expected a map_server YAML mapping (image, resolution, ...)");
  }
  const YamlFields fields(root, source);
  RosMapMetadata meta;
  meta.image = fields.text("image");
  if (meta.image.is_relative()) {
    meta.image = folder / meta.image;
  }
  meta.resolution = fields.number("resolution");
  if (meta.resolution <= 0.0) {
    fields.fail(root["resolution"], "resolution", "must be positive");
  }
  meta.origin = fields.triple("origin");
  meta.thresholds.negate = fields.flag("negate");
  meta.thresholds.occupied_thresh = fields.fraction("occupied_thresh");
  meta.thresholds.free_thresh = fields.fraction("free_thresh");
  if (meta.thresholds.free_thresh > meta.thresholds.occupied_thresh) {
    fields.fail(root["free_thresh"], "free_thresh",
                fmt::format("{} is above occupied_thresh {}", meta.thresholds.free_thresh,
                            meta.thresholds.occupied_thresh));
  }
  if (fields.has("mode")) {
    meta.mode = fields.text("mode");
    if (meta.mode != "trinary" && meta.mode != "scale") {
      fields.fail(
          root["mode"], "mode",
          fmt::format("{} is not supported (trinary or scale)", detail::quoted_text(meta.mode)));
    }
  }
  meta.thresholds.transparent_unknown = meta.mode == "scale";
  return meta;
}

RosMap load_ros_map(const std::filesystem::path& yaml_path) {
  const RosMapMetadata meta = parse_ros_map_yaml(read_file(yaml_path, std::int64_t{1} << 20),
                                                 yaml_path.string(), yaml_path.parent_path());
  const std::string image_name = meta.image.string();
  std::string image;
  try {
    image = read_file(meta.image);
  } catch (const FileError& e) {
    throw FileError(fmt::format("{}: its image: {}", yaml_path.string(), e.what()));
  }
  return {meta, parse_occupancy_image(image, image_name, meta.thresholds)};
}

GridFrame frame_of(const RosMap& map) {
  GridFrame frame;
  frame.width = map.grid.width();
  frame.height = map.grid.height();
  frame.resolution = map.metadata.resolution;
  frame.origin = {map.metadata.origin[0], map.metadata.origin[1]};
  frame.origin_yaw = map.metadata.origin[2];
  return frame;
}

}  // namespace rhocop
