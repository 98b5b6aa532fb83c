#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <filesystem>
#include <string>
#include <vector>

#include "rhocop/core/error.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "test_helpers/errors.hpp"
#include "test_helpers/files.hpp"

namespace rhocop {
namespace {

using test::data_file;
using test::error_message;

std::string movingai(int width, int height, const std::string& body) {
  return "type octile\nheight " + std::to_string(height) + "\nwidth " + std::to_string(width) +
         "\nmap\n" + body;
}

// ---------------------------------------------------------------- MovingAI

TEST(MovingAI, ReadsCellCharacters) {
  const auto g = parse_movingai_map(movingai(4, 2, ".GS@\nOTW.\n"), "t.map");
  EXPECT_EQ(g.width(), 4);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.count(CellState::free), 4);
  EXPECT_EQ(g.state({3, 0}), CellState::obstacle);
  EXPECT_EQ(g.state({3, 1}), CellState::free);
}

TEST(MovingAI, AcceptsCrlfMissingFinalNewlineAndTrailingBlankLines) {
  const auto a = parse_movingai_map(movingai(2, 2, "..\n.@"), "a");
  const auto b =
      parse_movingai_map("type octile\r\nheight 2\r\nwidth 2\r\nmap\r\n..\r\n.@\r\n\r\n", "b");
  EXPECT_EQ(a, b);
}

struct MalformedMap {
  std::string name;
  std::string text;
  int line;
  int column;
  std::string says;
  friend void PrintTo(const MalformedMap& m, std::ostream* os) { *os << m.name; }
};

class MovingAIMalformed : public testing::TestWithParam<MalformedMap> {};

TEST_P(MovingAIMalformed, IsRejectedWithItsLocation) {
  const MalformedMap& m = GetParam();
  try {
    (void)parse_movingai_map(m.text, "bad.map");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.source(), "bad.map");
    EXPECT_EQ(e.line(), m.line) << e.what();
    EXPECT_EQ(e.column(), m.column) << e.what();
    EXPECT_NE(e.detail().find(m.says), std::string::npos) << e.what();
    EXPECT_THAT(std::string(e.what()), testing::Not(testing::HasSubstr("\n")));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MovingAIMalformed,
    testing::Values(
        MalformedMap{"empty", "", 0, 0, "no 'map' line"},
        MalformedMap{"no_map_line", "type octile\nheight 1\nwidth 1\n", 3, 0, "no 'map' line"},
        MalformedMap{"bad_type", "type tile\nheight 1\nwidth 1\nmap\n.\n", 1, 6, "'tile'"},
        MalformedMap{"no_type", "height 1\nwidth 1\nmap\n.\n", 3, 0, "no 'type'"},
        MalformedMap{"no_width", "type octile\nheight 1\nmap\n.\n", 3, 0, "no 'width'"},
        MalformedMap{"twice", "type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n", 3, 1, "twice"},
        MalformedMap{"unknown_key", "type octile\ndepth 1\nheight 1\nwidth 1\nmap\n.\n", 2, 1,
                     "unknown header field 'depth'"},
        MalformedMap{"binary_key", "type octile\nd\xff\x01pth 1\nheight 1\nwidth 1\nmap\n.\n", 2, 1,
                     "unknown header field 'd\\xff\\x01pth'"},
        MalformedMap{"long_key",
                     "type octile\n" + std::string(100, 'k') + " 1\nheight 1\nwidth 1\nmap\n.\n", 2,
                     1, "field '" + std::string(40, 'k') + "...'"},
        MalformedMap{"negative", "type octile\nheight -3\nwidth 1\nmap\n", 2, 8,
                     "not a positive integer"},
        MalformedMap{"zero", "type octile\nheight 0\nwidth 1\nmap\n", 2, 8,
                     "not a positive integer"},
        MalformedMap{"not_number", "type octile\nheight 1\nwidth 1x\nmap\n.\n", 3, 7, "'1x'"},
        MalformedMap{"huge_side", "type octile\nheight 100000000\nwidth 100000000\nmap\n", 2, 8,
                     "limit"},
        MalformedMap{"huge_area", "type octile\nheight 30000\nwidth 30000\nmap\n", 2, 0, "limit"},
        MalformedMap{"overflow", "type octile\nheight 99999999999999999999\nwidth 1\nmap\n", 2, 8,
                     "not a positive integer"},
        MalformedMap{"header_junk", "type octile\nheight 1 2\nwidth 1\nmap\n.\n", 2, 1,
                     "expected a header line"},
        MalformedMap{"too_few_rows", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n", 7, 0,
                     "2 rows, header says height 3"},
        MalformedMap{"short_row", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n", 6, 3,
                     "row 1 has 2 cells"},
        MalformedMap{"long_row", "type octile\nheight 2\nwidth 3\nmap\n....\n...\n", 5, 4,
                     "row 0 has 4 cells"},
        MalformedMap{"bad_char", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n", 6, 2,
                     "'x' is not a MovingAI cell"},
        MalformedMap{"binary_char", std::string("type octile\nheight 1\nwidth 2\nmap\n.\0\n", 36),
                     5, 2, "byte 0x00"},
        MalformedMap{"tab_in_row", "type octile\nheight 1\nwidth 2\nmap\n.\t\n", 5, 2, "byte 0x09"},
        MalformedMap{"trailing_text", "type octile\nheight 1\nwidth 1\nmap\n.\n.\n", 6, 1,
                     "after the 1 rows"}),
    [](const testing::TestParamInfo<MalformedMap>& case_info) { return case_info.param.name; });

TEST(MovingAI, ShippedMapsHaveTheirDocumentedFreeCounts) {
  // Counts from data/maps/SOURCES.md (shared/maps/SOURCES.md upstream).
  const std::vector<std::pair<std::string, std::int64_t>> maps{
      {"den312d.map", 2445},     {"empty-8-8.map", 64},        {"empty-16-16.map", 256},
      {"empty-32-32.map", 1024}, {"random-32-32-10.map", 922}, {"room-32-32-4.map", 682},
      {"maze-32-32-4.map", 790}};
  for (const auto& [name, free] : maps) {
    const auto g = load_movingai_map(data_file("maps/movingai/" + name));
    EXPECT_EQ(g.count(CellState::free), free) << name;
    EXPECT_EQ(g.count(CellState::unknown), 0) << name;
  }
  const auto den = load_movingai_map(data_file("maps/movingai/den312d.map"));
  EXPECT_EQ(den.width(), 65);
  EXPECT_EQ(den.height(), 81);
}

// ---------------------------------------------------------------- PGM

std::string p2(int width, int height, int maxval, const std::vector<int>& values) {
  std::string s = "P2\n# a comment\n" + std::to_string(width) + " " + std::to_string(height) +
                  "\n" + std::to_string(maxval) + "\n";
  for (int v : values) {
    s += std::to_string(v) + " ";
  }
  return s + "\n";
}

std::string p5(int width, int height, const std::vector<int>& values) {
  std::string s = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  for (int v : values) {
    s.push_back(static_cast<char>(v));
  }
  return s;
}

TEST(Pgm, AppliesMapServerThresholds) {
  // p = (255 - v) / 255: 0 is black (occupied), 254 white (free), 205 grey.
  const std::vector<int> values{0, 254, 205, 89, 90, 255};
  const OccupancyThresholds t{.negate = false, .occupied_thresh = 0.65, .free_thresh = 0.196};
  const auto g = parse_pgm_occupancy(p5(6, 1, values), "m.pgm", t);
  EXPECT_EQ(g.state({0, 0}), CellState::obstacle);
  EXPECT_EQ(g.state({1, 0}), CellState::free);
  EXPECT_EQ(g.state({2, 0}), CellState::unknown);   // p = 0.19608 > 0.196
  EXPECT_EQ(g.state({3, 0}), CellState::obstacle);  // p = 0.6510 > 0.65
  EXPECT_EQ(g.state({4, 0}), CellState::unknown);   // p = 0.6471
  EXPECT_EQ(g.state({5, 0}), CellState::free);
  EXPECT_EQ(parse_pgm_occupancy(p2(6, 1, 255, values), "m.pgm", t), g);
}

TEST(Pgm, ThresholdsAreStrict) {
  // p exactly at a threshold is neither free nor occupied.
  const std::vector<int> values{0, 255};
  const auto g = parse_pgm_occupancy(p2(2, 1, 255, values), "m.pgm",
                                     {.negate = false, .occupied_thresh = 1.0, .free_thresh = 0.0});
  EXPECT_EQ(g.count(CellState::unknown), 2);
}

TEST(Pgm, NegateInvertsTheMeaningOfValues) {
  const std::vector<int> values{0, 255};
  const auto g =
      parse_pgm_occupancy(p2(2, 1, 255, values), "m.pgm",
                          {.negate = true, .occupied_thresh = 0.65, .free_thresh = 0.196});
  EXPECT_EQ(g.state({0, 0}), CellState::free);
  EXPECT_EQ(g.state({1, 0}), CellState::obstacle);
}

TEST(Pgm, ImageRowZeroIsYZero) {
  const auto g = parse_pgm_occupancy(p2(2, 2, 255, {0, 255, 255, 255}), "m.pgm", {});
  EXPECT_EQ(g.state({0, 0}), CellState::obstacle);
  EXPECT_EQ(g.count(CellState::obstacle), 1);
}

TEST(Pgm, SixteenBitRaster) {
  std::string s = "P5 2 1 65535\n";
  s += std::string("\x00\x00\xff\xff", 4);
  const auto g = parse_pgm_occupancy(s, "m.pgm", {});
  EXPECT_EQ(g.state({0, 0}), CellState::obstacle);
  EXPECT_EQ(g.state({1, 0}), CellState::free);
}

struct MalformedPgm {
  std::string name;
  std::string bytes;
  std::string says;
  friend void PrintTo(const MalformedPgm& m, std::ostream* os) { *os << m.name; }
};

class PgmMalformed : public testing::TestWithParam<MalformedPgm> {};

TEST_P(PgmMalformed, IsRejected) {
  const std::string msg =
      error_message<ParseError>([&] { (void)parse_pgm_occupancy(GetParam().bytes, "m.pgm", {}); });
  EXPECT_NE(msg.find("m.pgm"), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().says), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PgmMalformed,
    testing::Values(
        MalformedPgm{"png", "\x89PNG\r\n", "not a PGM image"},
        MalformedPgm{"empty", "", "not a PGM image"},
        MalformedPgm{"p6", "P6 1 1 255\n", "not a PGM image"},
        MalformedPgm{"no_height", "P2 4", "before its height"},
        MalformedPgm{"letters", "P2 4 x 255", "expected the height"},
        MalformedPgm{"zero", "P2 0 4 255\n", "empty"},
        MalformedPgm{"huge", "P5 100000000 100000000 255\n", "exceeds the limits"},
        MalformedPgm{"big_number", "P5 99999999999 1 255\n", "too large"},
        MalformedPgm{"maxval", "P2 1 1 0\n0\n", "maximum value 0"},
        MalformedPgm{"short_raster", "P5 4 4 255\nabc", "raster has 3 bytes"},
        MalformedPgm{"no_separator", "P5 1 1 255", "one whitespace byte"},
        MalformedPgm{"p2_missing", "P2 2 2 255\n1 2 3\n", "before its next pixel value"},
        MalformedPgm{"p2_too_short", "P2 5000 5000 255\n0 0 0\n", "too few for 5000 x 5000"},
        MalformedPgm{"p2_not_number", "P2 2 1 255\n1 x  \n", "expected the next pixel value"},
        MalformedPgm{"p2_over", "P2 1 1 10\n11\n", "above the maximum value"},
        MalformedPgm{"p5_over", std::string("P5 1 1 10\n\x0b", 11), "above the maximum value"}),
    [](const testing::TestParamInfo<MalformedPgm>& case_info) { return case_info.param.name; });

// ---------------------------------------------------------------- ROS YAML

TEST(RosMap, WillowCountsMatchMapServer) {
  const RosMap m = load_ros_map(data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml"));
  EXPECT_EQ(m.grid.width(), 566);
  EXPECT_EQ(m.grid.height(), 608);
  EXPECT_EQ(m.grid.count(CellState::free), 109207);
  EXPECT_EQ(m.grid.count(CellState::obstacle), 544);
  EXPECT_EQ(m.grid.count(CellState::unknown), 234377);
  EXPECT_DOUBLE_EQ(m.metadata.resolution, 0.1);
  EXPECT_EQ(m.metadata.mode, "trinary");
}

std::string yaml(const std::string& image, const std::string& extra = "") {
  return "image: " + image +
         "\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
         "free_thresh: 0.196\n" +
         extra;
}

TEST(RosMap, ResolvesTheImageNextToTheYaml) {
  test::TempDir dir;
  dir.write("img.pgm", p2(3, 1, 255, {0, 255, 205}));
  const RosMap m = load_ros_map(dir.write("m.yaml", yaml("img.pgm", "mode: scale\n")));
  EXPECT_EQ(m.grid.count(CellState::free), 1);
  EXPECT_EQ(m.grid.count(CellState::obstacle), 1);
  EXPECT_EQ(m.grid.count(CellState::unknown), 1);
  EXPECT_EQ(m.metadata.origin[1], 2.0);
  EXPECT_EQ(m.metadata.mode, "scale");
}

// ---------------------------------------------------------------- PNG

/// A PNG image of `pixels` in libpng's `format` (PNG_FORMAT_GRAY, _GA,
/// _RGB, ...), written by libpng itself.
std::string png(int width, int height, png_uint_32 format, const std::vector<png_byte>& pixels) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  png_alloc_size_t size = 0;
  EXPECT_NE(png_image_write_get_memory_size(image, size, 0, pixels.data(), 0, nullptr), 0);
  std::string out(size, '\0');
  EXPECT_NE(png_image_write_to_memory(&image, out.data(), &size, 0, pixels.data(), 0, nullptr), 0)
      << image.message;
  out.resize(size);
  return out;
}

TEST(Png, AGreyImageReadsAsTheSamePgm) {
  const std::vector<int> values{0, 254, 205, 89, 90, 255};
  const std::vector<png_byte> bytes(values.begin(), values.end());
  const OccupancyThresholds t;
  EXPECT_EQ(parse_png_occupancy(png(6, 1, PNG_FORMAT_GRAY, bytes), "m.png", t),
            parse_pgm_occupancy(p5(6, 1, values), "m.pgm", t));
  const auto negated = OccupancyThresholds{.negate = true};
  EXPECT_EQ(parse_png_occupancy(png(6, 1, PNG_FORMAT_GRAY, bytes), "m.png", negated),
            parse_pgm_occupancy(p5(6, 1, values), "m.pgm", negated));
}

TEST(Png, AColourPixelIsTheMeanOfItsChannels) {
  // Means 85 (p 0.667: occupied), 170 (p 0.333: unknown), 254 (free); row
  // 1 holds one black pixel, as image row 1 is y 1.
  const auto g = parse_png_occupancy(
      png(3, 2, PNG_FORMAT_RGB,
          {255, 0, 0, 255, 255, 0, 254, 254, 254, 255, 255, 255, 0, 0, 0, 255, 255, 255}),
      "m.png", {});
  EXPECT_EQ(g.state({0, 0}), CellState::obstacle);
  EXPECT_EQ(g.state({1, 0}), CellState::unknown);
  EXPECT_EQ(g.state({2, 0}), CellState::free);
  EXPECT_EQ(g.state({1, 1}), CellState::obstacle);
  EXPECT_EQ(g.count(CellState::obstacle), 2);
}

TEST(Png, ATransparentPixelIsUnknownOnlyInScaleMode) {
  // White and opaque, white and transparent, black and transparent.
  const std::string image = png(3, 1, PNG_FORMAT_GA, {255, 255, 255, 0, 0, 0});
  const auto trinary = parse_png_occupancy(image, "m.png", {});
  EXPECT_EQ(trinary.state({1, 0}), CellState::free);
  EXPECT_EQ(trinary.state({2, 0}), CellState::obstacle);
  const auto scale =
      parse_png_occupancy(image, "m.png", OccupancyThresholds{.transparent_unknown = true});
  EXPECT_EQ(scale.state({0, 0}), CellState::free);
  EXPECT_EQ(scale.state({1, 0}), CellState::unknown);
  EXPECT_EQ(scale.state({2, 0}), CellState::unknown);
}

TEST(Png, ARosMapMayUseAPngImage) {
  test::TempDir dir;
  dir.write("img.png", png(3, 1, PNG_FORMAT_GA, {0, 255, 255, 255, 255, 0}));
  const RosMap trinary = load_ros_map(dir.write("t.yaml", yaml("img.png")));
  EXPECT_EQ(trinary.grid.count(CellState::free), 2);
  EXPECT_EQ(trinary.grid.count(CellState::obstacle), 1);
  const RosMap scale = load_ros_map(dir.write("s.yaml", yaml("img.png", "mode: scale\n")));
  EXPECT_EQ(scale.grid.count(CellState::free), 1);
  EXPECT_EQ(scale.grid.count(CellState::unknown), 1);
  EXPECT_EQ(load_workspace(dir.path() / "t.yaml").grid, trinary.grid);
}

TEST(Png, BadImagesAreRejectedNamingTheFile) {
  const std::string whole = png(2, 2, PNG_FORMAT_GRAY, {0, 255, 255, 0});
  const auto says = [](const std::string& bytes) {
    return error_message<ParseError>([&] { (void)parse_occupancy_image(bytes, "m.png", {}); });
  };
  EXPECT_THAT(says(whole.substr(0, 8)), testing::HasSubstr("m.png"));
  EXPECT_THAT(says(whole.substr(0, 8)), testing::HasSubstr("not a readable PNG image"));
  EXPECT_THAT(says(whole.substr(0, whole.size() - 20)), testing::HasSubstr("m.png"));
  EXPECT_THAT(says("\xff\xd8\xff\xe0 a JPEG"), testing::HasSubstr("map images must be PGM or PNG"));
  // A header that claims 8000 x 8000 pixels over a 1 x 1 image's data is
  // refused before the raster is allocated (its CRC made good again).
  std::string claims = png(1, 1, PNG_FORMAT_GRAY, {0});
  const auto put = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      claims[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
    }
  };
  put(16, 8000);  // IHDR's width and height
  put(20, 8000);
  put(29,
      static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(claims.data() + 12), 17)));
  EXPECT_THAT(says(claims), testing::HasSubstr("8000 x 8000 pixels in"));
  EXPECT_EQ(parse_occupancy_image(whole, "m.png", {}).count(CellState::obstacle), 2);
  EXPECT_EQ(parse_occupancy_image(p2(1, 1, 255, {0}), "m.pgm", {}).count(CellState::obstacle), 1);
}

struct MalformedYaml {
  std::string name;
  std::string text;
  std::string says;
  friend void PrintTo(const MalformedYaml& m, std::ostream* os) { *os << m.name; }
};

class RosMapMalformed : public testing::TestWithParam<MalformedYaml> {};

TEST_P(RosMapMalformed, IsRejectedNamingTheField) {
  test::TempDir dir;
  dir.write("img.pgm", p2(1, 1, 255, {255}));
  const auto path = dir.write("m.yaml", GetParam().text);
  const std::string msg = error_message<ParseError>([&] { (void)load_ros_map(path); });
  EXPECT_NE(msg.find(GetParam().says), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

std::string without(const std::string& text, const std::string& key) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    if (line.rfind(key + ":", 0) != 0) {
      out += line + "\n";
    }
    start = end + 1;
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RosMapMalformed,
    testing::Values(
        MalformedYaml{"syntax", "image: [unclosed\n", "m.yaml:"},
        MalformedYaml{"scalar", "just text\n", "expected a map_server YAML mapping"},
        MalformedYaml{"no_image", without(yaml("img.pgm"), "image"), "field 'image' is missing"},
        MalformedYaml{"no_resolution", without(yaml("img.pgm"), "resolution"),
                      "field 'resolution' is missing"},
        MalformedYaml{"no_negate", without(yaml("img.pgm"), "negate"), "field 'negate' is missing"},
        MalformedYaml{"bad_resolution",
                      "image: img.pgm\nresolution: fast\norigin: [0,0,0]\nnegate: 0\n"
                      "occupied_thresh: 0.65\nfree_thresh: 0.2\n",
                      "m.yaml:2:13: field 'resolution': expected a number"},
        MalformedYaml{"zero_resolution",
                      "image: img.pgm\nresolution: 0\norigin: [0,0,0]\nnegate: 0\n"
                      "occupied_thresh: 0.65\nfree_thresh: 0.2\n",
                      "field 'resolution': must be positive"},
        MalformedYaml{"short_origin",
                      "image: img.pgm\nresolution: 1\norigin: [0,0]\nnegate: 0\n"
                      "occupied_thresh: 0.65\nfree_thresh: 0.2\n",
                      "field 'origin'"},
        MalformedYaml{"negate_two",
                      "image: img.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 2\n"
                      "occupied_thresh: 0.65\nfree_thresh: 0.2\n",
                      "field 'negate'"},
        MalformedYaml{"thresh_range",
                      "image: img.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 0\n"
                      "occupied_thresh: 1.65\nfree_thresh: 0.2\n",
                      "field 'occupied_thresh': 1.65 is outside 0..1"},
        MalformedYaml{"thresh_order",
                      "image: img.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 0\n"
                      "occupied_thresh: 0.3\nfree_thresh: 0.6\n",
                      "above occupied_thresh"},
        MalformedYaml{"raw_mode", yaml("img.pgm", "mode: raw\n"), "'raw' is not supported"},
        MalformedYaml{"escape_mode", yaml("img.pgm", "mode: \"\\e[2J\"\n"),
                      "'\\x1b[2J' is not supported"}),
    [](const testing::TestParamInfo<MalformedYaml>& case_info) { return case_info.param.name; });

TEST(RosMap, MissingImageIsAnErrorNamingTheImage) {
  test::TempDir dir;
  const auto path = dir.write("m.yaml", yaml("nothere.pgm"));
  const std::string msg = error_message<Error>([&] { (void)load_ros_map(path); });
  EXPECT_NE(msg.find("nothere.pgm"), std::string::npos) << msg;
}

// ---------------------------------------------------------------- coarsening

TEST(Coarsen, ObstacleBeatsUnknownBeatsFreeAndEdgesAreDropped) {
  const auto fine = WorkspaceGrid::from_rows({
      "..?.@.@",
      "......@",
      "....?.@",
      "......@",
      "@@@@@@@",
  });
  const auto coarse = coarsen(fine, 2);
  ASSERT_EQ(coarse.width(), 3);
  ASSERT_EQ(coarse.height(), 2);
  EXPECT_EQ(coarse.state({0, 0}), CellState::free);
  EXPECT_EQ(coarse.state({1, 0}), CellState::unknown);
  EXPECT_EQ(coarse.state({2, 0}), CellState::obstacle);
  EXPECT_EQ(coarse.state({0, 1}), CellState::free);
  EXPECT_EQ(coarse.state({1, 1}), CellState::free);
  EXPECT_EQ(coarse.state({2, 1}), CellState::unknown);
  EXPECT_EQ(coarsen(fine, 1), fine);
  EXPECT_FALSE(error_message<Error>([&] { (void)coarsen(fine, 6); }).empty());
  EXPECT_FALSE(error_message<Error>([&] { (void)coarsen(fine, 0); }).empty());
}

// A costmap user's policy: a cell stays free while few enough of its pixels
// are not, and unknown pixels may count as free or as obstacles.
TEST(Coarsen, AnOccupiedFractionAndAnUnknownPixelPolicy) {
  const auto fine = WorkspaceGrid::from_rows({
      "@...@@..??",
      "....@@..??",
      "..........",
      "..?@......",
  });
  const CoarseningPolicy quarter{.occupied_fraction = 0.25};
  const auto coarse = coarsen(fine, 2, quarter);
  ASSERT_EQ(coarse.width(), 5);
  EXPECT_EQ(coarse.state({0, 0}), CellState::free);      // 1 of 4 pixels: not above a quarter
  EXPECT_EQ(coarse.state({2, 0}), CellState::obstacle);  // 2 of 4 obstacles
  EXPECT_EQ(coarse.state({4, 0}), CellState::unknown);   // 4 unknown, no obstacle
  EXPECT_EQ(coarse.state({1, 1}), CellState::unknown);   // 1 unknown + 1 obstacle of 4
  const auto as_free = coarsen(fine, 2, {.occupied_fraction = 0.25, .unknown_as = CellState::free});
  EXPECT_EQ(as_free.state({4, 0}), CellState::free);
  EXPECT_EQ(as_free.state({1, 1}), CellState::free);
  const auto as_obstacle = coarsen(fine, 2, {.unknown_as = CellState::obstacle});
  EXPECT_EQ(as_obstacle.state({4, 0}), CellState::obstacle);
  EXPECT_EQ(coarsen(fine, 2, {}), coarsen(fine, 2));
  EXPECT_NE(error_message<Error>([&] {
              (void)coarsen(fine, 2, {.occupied_fraction = 1.0});
            }).find("occupied fraction 1"),
            std::string::npos);
}

TEST(Coarsen, FactorIsTheRoundedRatio) {
  EXPECT_EQ(coarsening_factor(1.0, 0.1), 10);
  EXPECT_EQ(coarsening_factor(0.5, 0.05), 10);
  EXPECT_EQ(coarsening_factor(0.26, 0.1), 3);
  EXPECT_EQ(coarsening_factor(0.05, 0.1), 1);
  EXPECT_NE(error_message<Error>([] { (void)coarsening_factor(0.04, 0.1); }).find("0.04"),
            std::string::npos);
  EXPECT_FALSE(error_message<Error>([] { (void)coarsening_factor(-1.0, 0.1); }).empty());
  EXPECT_FALSE(error_message<Error>([] { (void)coarsening_factor(1.0, 0.0); }).empty());
}

TEST(LoadWorkspace, DispatchesOnTheExtensionAndCoarsensRosMaps) {
  const auto den = load_workspace(data_file("maps/movingai/den312d.map"));
  EXPECT_EQ(den.grid.count(CellState::free), 2445);
  EXPECT_FALSE(den.cell_size_m.has_value());
  const auto willow = load_workspace(data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml"), 1.0);
  EXPECT_EQ(willow.grid.width(), 56);
  EXPECT_EQ(willow.grid.height(), 60);
  EXPECT_DOUBLE_EQ(*willow.cell_size_m, 1.0);
  EXPECT_GT(willow.grid.count(CellState::free), 0);
  EXPECT_NE(error_message<Error>([] {
              (void)load_workspace(data_file("maps/movingai/den312d.map"), 1.0);
            }).find("only to a ROS map"),
            std::string::npos);
  EXPECT_NE(
      error_message<Error>([] { (void)load_workspace("map.png"); }).find("unknown map format"),
      std::string::npos);
}

TEST(LoadWorkspace, CoarseCellsFollowTheRuleOnARealMap) {
  const RosMap fine = load_ros_map(data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml"));
  const int k = 5;
  const WorkspaceGrid coarse = coarsen(fine.grid, k);
  for (int y = 0; y < coarse.height(); ++y) {
    for (int x = 0; x < coarse.width(); ++x) {
      bool any_obstacle = false;
      bool any_unknown = false;
      for (int dy = 0; dy < k; ++dy) {
        for (int dx = 0; dx < k; ++dx) {
          const auto s = *fine.grid.state({x * k + dx, y * k + dy});
          any_obstacle |= s == CellState::obstacle;
          any_unknown |= s == CellState::unknown;
        }
      }
      const CellState want = any_obstacle  ? CellState::obstacle
                             : any_unknown ? CellState::unknown
                                           : CellState::free;
      ASSERT_EQ(coarse.state({x, y}), want) << x << "," << y;
    }
  }
}

// map_server's files are as often .yml as .yaml: both load alike.
TEST(LoadWorkspace, ReadsARosMapNamedYml) {
  const test::TempDir dir;
  const auto yaml = data_file("maps/ros/willow/willow-2010-02-18-0.10.yaml");
  const RosMap original = load_ros_map(yaml);
  // The image is resolved against the YAML's folder: both are copied.
  std::filesystem::copy_file(original.metadata.image,
                             dir.path() / original.metadata.image.filename());
  std::filesystem::copy_file(yaml, dir.path() / "willow.yml");
  const auto loaded = load_workspace(dir.path() / "willow.yml");
  EXPECT_TRUE((loaded.grid.raw() == original.grid.raw()).all());
  EXPECT_DOUBLE_EQ(*loaded.cell_size_m, original.metadata.resolution);
}

}  // namespace
}  // namespace rhocop
