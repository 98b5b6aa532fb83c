#include "rhocop/render/replay.hpp"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/strict_json.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/limits.hpp"

namespace rhocop {
namespace {

using json = nlohmann::json;

/// `v` as a T, when it is an integer that T holds; converting a fraction
/// or an out-of-range number would be undefined (or wrap), so it is refused.
template <typename T>
T integer(const json& v) {
  const auto i = detail::json_integer(v);
  if (!i || !std::in_range<T>(*i)) {
    throw std::invalid_argument(fmt::format("{} where an integer was expected", v.dump()));
  }
  return static_cast<T>(*i);
}

RobotState state_of(const json& s, MotionModelKind motion) {
  RobotState out{{integer<int>(s.at(0)), integer<int>(s.at(1))}, Heading::north};
  if (motion == MotionModelKind::turtlebot) {
    const auto h = parse_heading(s.at(2).get<std::string>());
    if (!h) {
      throw std::invalid_argument("a state with no valid heading: " + s.dump());
    }
    out.heading = *h;
  }
  return out;
}

void note_known(GridArray<std::uint8_t>& cells, const json& known) {
  for (const json& k : known) {
    const int x = integer<int>(k.at(0));
    const int y = integer<int>(k.at(1));
    if (x < 0 || y < 0 || x >= cells.cols() || y >= cells.rows()) {
      throw std::invalid_argument(fmt::format("known cell ({}, {}) outside the map", x, y));
    }
    auto& c = cells(y, x);
    if (c != static_cast<std::uint8_t>(ReplayCell::covered)) {
      c = static_cast<std::uint8_t>(integer<int>(k.at(2)) == 1 ? ReplayCell::obstacle
                                                               : ReplayCell::visible);
    }
  }
}

MissionReplay read(const json& doc) {
  MissionReplay r;
  r.width = integer<int>(doc.at("map").at("width"));
  r.height = integer<int>(doc.at("map").at("height"));
  if (r.width < 1 || r.height < 1 || std::int64_t{r.width} * r.height > limits::kMaxMapCells) {
    throw std::invalid_argument(fmt::format("a map of {} x {} cells", r.width, r.height));
  }
  r.reachable_free_cells = integer<std::int64_t>(doc.at("metrics").at("reachable_free_cells"));
  const json& trajectories = doc.at("trajectories");
  const std::size_t n = trajectories.size();
  // A team mission's types and clock (rhocop-run/2).
  std::vector<int> type_of(n, 0);
  std::vector<MotionModelKind> type_motions;
  if (doc.contains("team")) {
    const json& team = doc.at("team");
    for (const json& t : team.at("types")) {
      r.type_names.push_back(t.at("name").get<std::string>());
      const auto motion = parse_motion_model(t.at("motion").get<std::string>());
      if (!motion) {
        throw std::invalid_argument("a robot type of an unknown motion model");
      }
      type_motions.push_back(*motion);
    }
    for (const json& e : team.at("step_end_ticks")) {
      r.step_end_ticks.push_back(integer<std::int64_t>(e));
    }
    const json& robots = doc.at("robots");
    for (std::size_t i = 0; i < n && i < robots.size(); ++i) {
      const auto name = robots[i].at("type").get<std::string>();
      const auto it = std::find(r.type_names.begin(), r.type_names.end(), name);
      if (it == r.type_names.end()) {
        throw std::invalid_argument(fmt::format("robot {} of a type the team does not have", i));
      }
      type_of[i] = static_cast<int>(it - r.type_names.begin());
    }
  }
  // Each robot's motion model: the record's, or its type's in a team that
  // mixes them.
  const std::string model = doc.at("motion_model").get<std::string>();
  const auto motion = parse_motion_model(model);
  if (!motion && (model != "mixed" || type_motions.empty())) {
    throw std::invalid_argument("unknown motion_model");
  }
  for (std::size_t i = 0; i < n; ++i) {
    r.motions.push_back(motion ? *motion : type_motions[static_cast<std::size_t>(type_of[i])]);
    Trajectory states;
    for (const json& s : trajectories[i]) {
      states.push_back(state_of(s, r.motions[i]));
    }
    if (states.empty()) {
      throw std::invalid_argument("an empty trajectory");
    }
    r.trajectories.push_back(std::move(states));
  }
  GridArray<std::uint8_t> cells = GridArray<std::uint8_t>::Zero(r.height, r.width);
  note_known(cells, doc.at("initial_known"));
  std::int64_t covered = 0;
  auto cover_step = [&](std::size_t t) {
    for (const Trajectory& tr : r.trajectories) {
      if (t >= tr.size()) {
        throw std::invalid_argument("trajectories shorter than the horizons");
      }
      const Cell c = tr[t].cell;
      if (c.x < 0 || c.y < 0 || c.x >= r.width || c.y >= r.height) {
        throw std::invalid_argument(fmt::format("a state ({}, {}) outside the map", c.x, c.y));
      }
      auto& v = cells(c.y, c.x);
      if (v != static_cast<std::uint8_t>(ReplayCell::covered)) {
        v = static_cast<std::uint8_t>(ReplayCell::covered);
        ++covered;
      }
    }
    r.covered_at_step.push_back(covered);
  };
  cover_step(0);
  std::size_t step = 0;
  auto frame_at = [&](int index, const json* h) {
    ReplayFrame f;
    f.horizon = index;
    f.step = static_cast<int>(step);
    f.covered = covered;
    f.cells = cells;
    f.robots.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      f.robots[i].state = r.trajectories[i][step];
      f.robots[i].type = type_of[i];
    }
    if (h != nullptr) {
      f.length = integer<int>(h->at("length"));
      f.planning_time_s = h->at("planning_time_s").get<double>();
      for (const json& c : h->at("clusters")) {
        const json& b = c.at("box");
        f.boxes.push_back({integer<int>(b.at(0)), integer<int>(b.at(1)), integer<int>(b.at(2)),
                           integer<int>(b.at(3))});
        for (const json& d : c.at("dormant")) {
          f.robots.at(integer<std::size_t>(d)).role = ReplayRole::dormant;
        }
      }
      for (const json& d : h->at("dropped")) {
        f.robots.at(integer<std::size_t>(d)).role = ReplayRole::dropped;
      }
      if (h->contains("failed")) {
        for (const json& d : h->at("failed")) {
          f.robots.at(integer<std::size_t>(d)).role = ReplayRole::failed;
        }
      }
    } else if (!r.frames.empty()) {
      for (std::size_t i = 0; i < n; ++i) {  // roles at the end: as in the last horizon
        const ReplayRole last = r.frames.back().robots[i].role;
        f.robots[i].role = last == ReplayRole::dormant ? ReplayRole::active : last;
      }
    }
    r.frames.push_back(std::move(f));
  };
  int index = 0;
  for (const json& h : doc.at("horizons")) {
    frame_at(index++, &h);
    const auto length = integer<std::size_t>(h.at("length"));
    if (length < 1 || length > static_cast<std::size_t>(limits::kMaxHorizon)) {
      throw std::invalid_argument(fmt::format("horizon length {}", length));
    }
    for (std::size_t t = 1; t <= length; ++t) {
      cover_step(step + t);
    }
    step += length;
    note_known(cells, h.at("discovered"));
  }
  frame_at(index, nullptr);
  return r;
}

}  // namespace

std::int64_t MissionReplay::tick_of_step(int step) const {
  if (step_end_ticks.empty()) {
    return step;
  }
  return step <= 0 ? 0 : step_end_ticks.at(static_cast<std::size_t>(step) - 1);
}

int ReplayFrame::active_robots() const {
  return static_cast<int>(std::count_if(robots.begin(), robots.end(), [](const ReplayRobot& r) {
    return r.role == ReplayRole::active;
  }));
}

int ReplayFrame::operational_robots() const {
  return static_cast<int>(std::count_if(robots.begin(), robots.end(), [](const ReplayRobot& r) {
    return r.role == ReplayRole::active || r.role == ReplayRole::dormant;
  }));
}

MissionReplay parse_replay(std::string_view record_json) {
  try {
    return read(json::parse(record_json));
  } catch (const json::exception& e) {
    throw ParseError("record", 1, 1, fmt::format("not a rhocop-run record: {}", e.what()));
  } catch (const std::invalid_argument& e) {
    throw ParseError("record", 1, 1, fmt::format("not a rhocop-run record: {}", e.what()));
  } catch (const std::out_of_range& e) {
    throw ParseError("record", 1, 1, fmt::format("not a rhocop-run record: {}", e.what()));
  }
}

}  // namespace rhocop
