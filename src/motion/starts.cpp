#include "rhocop/motion/starts.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <unordered_map>

#include "core/text_cursor.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/core/limits.hpp"

namespace rhocop {

std::vector<StartSpec> parse_starts(std::string_view text, const std::string& source) {
  std::vector<StartSpec> starts;
  const auto lines = detail::split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    std::string_view line = lines[i];
    if (const auto hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    const auto words = detail::split_words(line);
    if (words.empty()) {
      continue;
    }
    if (words.size() < 2 || words.size() > 3) {
      throw ParseError(source, line_no, 1,
                       fmt::format("expected 'x y [H]', got {} value(s)", words.size()));
    }
    StartSpec spec;
    spec.line = line_no;
    const auto coordinate = [&](const detail::Word& word, std::string_view axis) {
      const auto value = detail::parse_integer<std::int64_t>(word.text);
      if (!value) {
        throw ParseError(
            source, line_no, word.column,
            fmt::format("{} {} is not an integer", axis, detail::quoted_text(word.text)));
      }
      if (*value < -limits::kMaxMapSide || *value >= limits::kMaxMapSide) {
        throw ParseError(source, line_no, word.column,
                         fmt::format("{} {} is outside every map (a side is at most {} cells)",
                                     axis, *value, limits::kMaxMapSide));
      }
      return static_cast<int>(*value);
    };
    const int x = coordinate(words[0], "x");
    const int y = coordinate(words[1], "y");
    spec.cell = {x, y};
    if (words.size() == 3) {
      spec.heading = parse_heading(words[2].text);
      if (!spec.heading) {
        throw ParseError(
            source, line_no, words[2].column,
            fmt::format("heading {} is not one of N, E, S, W", detail::quoted_text(words[2].text)));
      }
    }
    if (starts.size() == static_cast<std::size_t>(limits::kMaxRobots)) {
      throw ParseError(source, line_no, 1,
                       fmt::format("more than the limit of {} robots", limits::kMaxRobots));
    }
    starts.push_back(spec);
  }
  if (starts.empty()) {
    throw ParseError(source, 0, 0, "no robot: expected one 'x y [H]' line per robot");
  }
  return starts;
}

std::vector<StartSpec> load_starts(const std::filesystem::path& path) {
  return parse_starts(read_file(path, std::int64_t{16} << 20), path.string());
}

void check_starts(const std::vector<StartSpec>& starts, const WorkspaceGrid& grid,
                  const std::string& source) {
  std::unordered_map<Cell, int> taken;
  for (const StartSpec& s : starts) {
    const auto state = grid.state(s.cell);
    if (!state) {
      throw ParseError(source, s.line, 0,
                       fmt::format("start ({}, {}) is outside the {} x {} map", s.cell.x, s.cell.y,
                                   grid.width(), grid.height()));
    }
    if (*state != CellState::free) {
      throw ParseError(source, s.line, 0,
                       fmt::format("start ({}, {}) is on {} cell", s.cell.x, s.cell.y,
                                   *state == CellState::obstacle ? "an obstacle" : "an unknown"));
    }
    if (const auto [it, fresh] = taken.emplace(s.cell, s.line); !fresh) {
      throw ParseError(source, s.line, 0,
                       fmt::format("start ({}, {}) is also the start on line {}", s.cell.x,
                                   s.cell.y, it->second));
    }
  }
}

}  // namespace rhocop
