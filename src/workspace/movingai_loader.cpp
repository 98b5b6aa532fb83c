#include <fmt/format.h>

#include <cctype>
#include <string>

#include "core/text_cursor.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop {
namespace {

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

std::optional<CellState> movingai_cell(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S': return CellState::free;
    case '@':
    case 'O':
    case 'T':
    case 'W': return CellState::obstacle;
    default: return std::nullopt;
  }
}

struct HeaderValue {
  int value = 0;
  int line = 0;
};

int parse_side(const detail::Word& word, std::string_view key, const std::string& source,
               int line) {
  const auto value = detail::parse_integer<std::int64_t>(word.text);
  if (!value || *value < 1) {
    throw ParseError(
        source, line, word.column,
        fmt::format("{} {} is not a positive integer", key, detail::quoted_text(word.text)));
  }
  if (*value > limits::kMaxMapSide) {
    throw ParseError(source, line, word.column,
                     fmt::format("{} {} exceeds the limit of {} cells per side", key, *value,
                                 limits::kMaxMapSide));
  }
  return static_cast<int>(*value);
}

}  // namespace

WorkspaceGrid parse_movingai_map(std::string_view text, const std::string& source) {
  const std::vector<std::string_view> lines = detail::split_lines(text);
  std::optional<HeaderValue> width;
  std::optional<HeaderValue> height;
  bool have_type = false;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const auto words = detail::split_words(lines[i]);
    if (words.empty()) {
      continue;
    }
    const std::string key = lowered(words[0].text);
    if (key == "map" && words.size() == 1) {
      break;
    }
    if (words.size() != 2) {
      throw ParseError(source, line_no, 1,
                       fmt::format("expected a header line 'type', 'height', 'width' or 'map', "
                                   "got {}",
                                   detail::quoted_text(lines[i])));
    }
    if (key == "type") {
      if (have_type) {
        throw ParseError(source, line_no, 1, "'type' given twice");
      }
      if (lowered(words[1].text) != "octile") {
        throw ParseError(source, line_no, words[1].column,
                         fmt::format("map type {} is not supported, expected 'octile'",
                                     detail::quoted_text(words[1].text)));
      }
      have_type = true;
    } else if (key == "height" || key == "width") {
      auto& slot = key == "height" ? height : width;
      if (slot) {
        throw ParseError(source, line_no, 1, fmt::format("'{}' given twice", key));
      }
      slot = HeaderValue{parse_side(words[1], key, source, line_no), line_no};
    } else {
      throw ParseError(source, line_no, 1,
                       fmt::format("unknown header field {}", detail::quoted_text(words[0].text)));
    }
  }
  const int map_line = static_cast<int>(i) + 1;
  if (i == lines.size()) {
    throw ParseError(source, static_cast<int>(lines.size()), 0,
                     "no 'map' line: not a MovingAI map");
  }
  for (const auto& [present, name] :
       {std::pair{have_type, "type"}, std::pair{height.has_value(), "height"},
        std::pair{width.has_value(), "width"}}) {
    if (!present) {
      throw ParseError(source, map_line, 0, fmt::format("header has no '{}' line", name));
    }
  }
  if (std::int64_t{width->value} * height->value > limits::kMaxMapCells) {
    throw ParseError(source, height->line, 0,
                     fmt::format("{} x {} cells exceeds the limit of {} cells", width->value,
                                 height->value, limits::kMaxMapCells));
  }
  const std::size_t first_row = i + 1;
  const std::size_t rows_present = lines.size() - first_row;
  if (rows_present < static_cast<std::size_t>(height->value)) {
    throw ParseError(
        source, static_cast<int>(lines.size()) + 1, 0,
        fmt::format("map has {} rows, header says height {}", rows_present, height->value));
  }
  WorkspaceGrid grid(width->value, height->value);
  for (int y = 0; y < height->value; ++y) {
    const std::size_t index = first_row + static_cast<std::size_t>(y);
    const std::string_view row = lines[index];
    const int line_no = static_cast<int>(index) + 1;
    const auto row_width = static_cast<int>(row.size());  // bounded by limits::kMaxFileBytes
    for (int x = 0; x < std::min(row_width, width->value); ++x) {
      const auto state = movingai_cell(row[static_cast<std::size_t>(x)]);
      if (!state) {
        throw ParseError(source, line_no, x + 1,
                         fmt::format("{} is not a MovingAI cell (free: . G S; blocked: @ O T W)",
                                     detail::quoted_char(row[static_cast<std::size_t>(x)])));
      }
      grid.set({x, y}, *state);
    }
    if (row_width != width->value) {
      throw ParseError(
          source, line_no, std::min(row_width, width->value) + 1,
          fmt::format("row {} has {} cells, header says width {}", y, row.size(), width->value));
    }
  }
  for (std::size_t k = first_row + static_cast<std::size_t>(height->value); k < lines.size(); ++k) {
    if (!is_blank(lines[k])) {
      throw ParseError(source, static_cast<int>(k) + 1, 1,
                       fmt::format("unexpected text after the {} rows of the map", height->value));
    }
  }
  return grid;
}

WorkspaceGrid load_movingai_map(const std::filesystem::path& path) {
  return parse_movingai_map(read_file(path), path.string());
}

std::string format_movingai_map(const WorkspaceGrid& grid) {
  std::string text =
      fmt::format("type octile\nheight {}\nwidth {}\nmap\n", grid.height(), grid.width());
  text.reserve(text.size() + static_cast<std::size_t>(grid.height()) *
                                 (static_cast<std::size_t>(grid.width()) + 1));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      switch (*grid.state({x, y})) {
        case CellState::free: text += '.'; break;
        case CellState::obstacle: text += '@'; break;
        case CellState::unknown: text += 'T'; break;
      }
    }
    text += '\n';
  }
  return text;
}

}  // namespace rhocop
