#include "rhocop/mission/run_record.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/strict_json.hpp"
#include "rhocop/core/error.hpp"

// validate_run_record: the run format's referee (docs/run-record.md), kept
// apart from the writer in run_record.cpp.

namespace rhocop {
namespace {

/// The keys of a primitive-cost object.
constexpr std::array<const char*, 3> kCostKeys{"move", "rotate", "wait"};

using nlohmann::json;
using ordered = nlohmann::ordered_json;

// The run format's own definitions (its headings, rule 2 and
// reachable_free_cells), written here from the specification rather than
// borrowed from the mission's motion models and searches: the referee does
// not share the code it referees.
constexpr std::string_view kHeadingLetters = "NESW";
constexpr std::array<Cell, 4> kAhead{Cell{0, -1}, Cell{1, 0}, Cell{0, 1}, Cell{-1, 0}};

/// Robot `robot` holds `from` and `to` (a move's two cells; a turn's or a
/// wait's one, named once) in `holder`; `clash(other, cell)` for each cell
/// another robot holds already.
template <typename Clash>
void hold_cells(std::unordered_map<Cell, std::size_t>& holder, Cell from, Cell to,
                std::size_t robot, const Clash& clash) {
  const std::array<Cell, 2> cells{from, to};
  for (std::size_t k = 0; k < (from == to ? 1U : 2U); ++k) {
    const auto [it, fresh] = holder.emplace(cells[k], robot);
    if (!fresh && it->second != robot) {
      clash(it->second, cells[k]);
    }
  }
}

std::optional<Heading> heading_of_letter(const std::string& letter) {
  const auto at = kHeadingLetters.find(letter);
  if (letter.size() != 1 || at == std::string_view::npos) {
    return std::nullopt;
  }
  return static_cast<Heading>(at);
}

/// The robots' cells over steps [from, to], in square buckets of the
/// radius's side, so that "is this cell within the radius of some robot"
/// looks at nine buckets rather than at every robot and step.
class NearbyRobots {
 public:
  NearbyRobots(const std::vector<Trajectory>& paths, std::size_t from, std::size_t to,
               double radius)
      : radius_(radius), side_(std::max<std::int64_t>(1, std::llround(std::ceil(radius)))) {
    for (const Trajectory& t : paths) {
      for (std::size_t k = from; k <= to; ++k) {
        if (k == from || t[k].cell != t[k - 1].cell) {
          buckets_[key(bucket(t[k].cell.x), bucket(t[k].cell.y))].push_back(t[k].cell);
        }
      }
    }
  }

  [[nodiscard]] bool near(Cell c) const {
    const std::int64_t bx = bucket(c.x);
    const std::int64_t by = bucket(c.y);
    for (std::int64_t y = by - 1; y <= by + 1; ++y) {
      for (std::int64_t x = bx - 1; x <= bx + 1; ++x) {
        const auto it = buckets_.find(key(x, y));
        if (it == buckets_.end()) {
          continue;
        }
        for (const Cell& p : it->second) {
          const double dx = static_cast<double>(p.x) - c.x;
          const double dy = static_cast<double>(p.y) - c.y;
          if (dx * dx + dy * dy <= radius_ * radius_) {
            return true;
          }
        }
      }
    }
    return false;
  }

 private:
  [[nodiscard]] std::int64_t bucket(std::int64_t v) const {
    return v >= 0 ? v / side_ : -((-v + side_ - 1) / side_);
  }
  static std::int64_t key(std::int64_t bx, std::int64_t by) {
    return bx * (std::int64_t{1} << 33) + by;
  }

  double radius_;
  std::int64_t side_;
  std::unordered_map<std::int64_t, std::vector<Cell>> buckets_;
};

/// Called with each horizon of a record and its index, as it is read.
using HorizonVisit = std::function<void(const json&, std::size_t)>;

/// A parser callback that leaves each element of the record's top-level
/// `horizons` list out of the document, handing it to `visit` as soon as
/// it is read; with `rest` false it leaves everything else out too. A long
/// mission's record is mostly horizons, which as a document tree take
/// about ten times their text: read this way, one is held at a time.
json::parser_callback_t horizons_apart(bool rest, HorizonVisit visit) {
  struct Place {
    std::string key;  ///< the top-level key being read
    bool in_horizons = false;
    std::size_t next = 0;  ///< the index of the next horizon
  };
  auto place = std::make_shared<Place>();
  return
      [place, rest, visit = std::move(visit)](int depth, json::parse_event_t event, json& parsed) {
        using Event = json::parse_event_t;
        if (depth == 1) {
          if (event == Event::key) {
            place->key = parsed.get<std::string>();
            return rest || place->key == "horizons";
          }
          if (event == Event::array_start || event == Event::array_end) {
            place->in_horizons = event == Event::array_start && place->key == "horizons";
          }
          return true;
        }
        if (depth == 2 && place->in_horizons &&
            (event == Event::object_end || event == Event::array_end || event == Event::value)) {
          visit(parsed, place->next++);
          return false;
        }
        return true;
      };
}

/// The referee of the run format, in C++. Each rule adds a line per
/// violation found (at most a few per rule, so that a broken record gives
/// a readable list).
class RecordChecker {
 public:
  RecordChecker(std::string_view text, const WorkspaceGrid& truth) : text_(text), truth_(truth) {}

  /// Parses the record strictly, each horizon checked for its shape and
  /// its length kept as it is read, and then let go (horizons_apart).
  /// Throws Error for text that is not strict JSON.
  void read() {
    run_ = detail::parse_strict_json(
        text_, "the record",
        horizons_apart(true, [this](const json& h, std::size_t k) { read_horizon(h, k); }));
  }

  std::vector<std::string> check() {
    check_types();
    if (!problems_.empty()) {
      return problems_;  // the rules below read these fields as what they must be
    }
    const std::string format = run_.value("format", std::string{});
    if (format != "rhocop-run/1" && format != "rhocop-run/2") {
      fail("format is not \"rhocop-run/1\" or \"rhocop-run/2\"");
    }
    const bool timed = format == "rhocop-run/2";
    if (!timed && (run_.contains("team") || run_.contains("timeline"))) {
      fail("a rhocop-run/1 record has no team and no timeline (those are rhocop-run/2's)");
    }
    if (timed) {
      const json& team = field(run_, "team");
      async_ = field(team, "schedule") == "async";
      const json& latency = field(team, "plan_latency_ticks");
      latency_ = is_int(latency) ? std::max<std::int64_t>(0, latency.get<std::int64_t>()) : 0;
    }
    const json& map = run_.at("map");
    if (map.at("width").get<int>() != truth_.width() ||
        map.at("height").get<int>() != truth_.height()) {
      fail(
          fmt::format("record map is {} x {}, the true map {} x {}: not the map of this "
                      "record (or not coarsened as it was)",
                      detail::brief(map.at("width")), detail::brief(map.at("height")),
                      truth_.width(), truth_.height()));
      return problems_;
    }
    if (!parse_mission_mode(run_.at("mode").get<std::string>())) {
      fail(fmt::format("unknown mode {}", detail::brief(run_.at("mode"))));
    }
    read_trajectories();
    if (paths_.empty() || paths_.size() != run_.at("robots").size()) {
      return problems_;  // nothing more can be checked without every trajectory
    }
    if (!check_states_and_steps()) {
      return problems_;  // the rules below index the map by the robots' cells
    }
    check_collisions();
    check_horizons();
    check_metrics();
    if (run_.at("metrics").contains("behaviour")) {
      check_behaviour(run_.at("metrics").at("behaviour"));
    }
    if (timed && problems_.empty()) {
      check_clock();
    }
    return problems_;
  }

 private:
  void fail(const std::string& what) {
    if (problems_.size() < 100) {
      problems_.push_back(what);
    }
  }

  // Rule 6 and the shapes the other rules rely on: every count,
  // coordinate, id, length and index a JSON integer within 32 bits, cell
  // states 0 or 1, states [x, y] (grid) or [x, y, H] (turtlebot), boxes of
  // four integers, times finite and non-negative, no list of robots naming
  // one twice, horizons indexed 0, 1, 2, ... A reader that truncated 12.9
  // to 12 or wrapped 2^40 would certify what the record does not say.
  static bool is_int(const json& v) {
    const auto i = detail::json_integer(v);
    return i && *i > -(std::int64_t{1} << 31) && *i < (std::int64_t{1} << 31);
  }
  /// A sensor's optional `obstacles`: absent, "centre" or "face".
  static bool sighting_ok(const json& v) {
    return v.is_null() || (v.is_string() && parse_obstacle_sighting(v.get<std::string>()));
  }
  static const json& field(const json& object, const char* key) {
    static const json missing;
    return object.is_object() && object.contains(key) ? object.at(key) : missing;
  }
  bool ints(const json& v, const std::string& what, std::size_t size = 0) {
    if (!v.is_array() || (size != 0 && v.size() != size) ||
        !std::all_of(v.begin(), v.end(), [](const json& x) { return is_int(x); })) {
      fail(fmt::format("{} is {}, not a list of {}integers", what, detail::brief(v),
                       size != 0 ? fmt::format("{} ", size) : std::string()));
      return false;
    }
    return true;
  }
  void robot_list(const json& v, const std::string& what) {
    if (ints(v, what) && std::set<std::int64_t>(v.begin(), v.end()).size() != v.size()) {
      fail(fmt::format("{} lists a robot twice", what));
    }
  }
  void integer(const json& v, const std::string& what) {
    if (!is_int(v)) {
      fail(fmt::format("{} is {}, not an integer", what, detail::brief(v)));
    }
  }
  void time(const json& v, const std::string& what) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0) {
      fail(fmt::format("{} is {}, not a finite non-negative number", what, detail::brief(v)));
    }
  }
  void known_cells(const json& v, const std::string& what) {
    if (!v.is_array()) {
      fail(fmt::format("{} is {}, not a list", what, detail::brief(v)));
      return;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = fmt::format("{}[{}]", what, i);
      if (ints(v[i], at, 3) && v[i][2] != 0 && v[i][2] != 1) {
        fail(fmt::format("{} has state {}, not 0 or 1", at, detail::brief(v[i][2])));
      }
    }
  }
  void state(const json& s, std::size_t robot, const std::string& what) {
    const std::size_t width = turtlebot_[robot] != 0 ? 3 : 2;
    const bool shaped =
        s.is_array() && s.size() == width && is_int(s[0]) && is_int(s[1]) &&
        (width == 2 || (s[2].is_string() && heading_of_letter(s[2].get<std::string>())));
    if (!shaped) {
      fail(fmt::format("{}: state {} is not {}", what, detail::brief(s),
                       width == 2 ? "[x, y] of 32-bit integers"
                                  : "[x, y, H] of 32-bit integers and H one of N, E, S, W"));
    }
  }

  // Each robot's motion model: the record's motion_model, or for "mixed"
  // (a rhocop-run/2 team of turtlebots and grid robots) its type's. False,
  // having said why, when they cannot be told.
  bool read_motion_models() {
    const json& motion = run_.at("motion_model");
    const json& robots = run_.at("robots");
    if (motion == "grid" || motion == "turtlebot") {
      turtlebot_.assign(robots.size(), motion == "turtlebot" ? 1 : 0);
      return true;
    }
    if (motion != "mixed") {
      fail(fmt::format("unknown motion_model {}", detail::brief(motion)));
      return false;
    }
    std::unordered_map<std::string, std::uint8_t> turtlebot_type;
    if (const json& types = field(field(run_, "team"), "types"); types.is_array()) {
      for (const json& t : types) {
        const json& name = field(t, "name");
        const json& model = field(t, "motion");
        if (name.is_string() && (model == "turtlebot" || model == "grid")) {
          turtlebot_type.emplace(name.get<std::string>(), model == "turtlebot" ? 1 : 0);
        }
      }
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const json& type = field(robots[i], "type");
      const auto it =
          type.is_string() ? turtlebot_type.find(type.get<std::string>()) : turtlebot_type.end();
      if (it == turtlebot_type.end()) {
        fail(fmt::format(
            "motion_model is \"mixed\" but robots[{}].type is {}, not a type of team.types "
            "with a motion model",
            i, detail::brief(type)));
        return false;
      }
      turtlebot_.push_back(it->second);
    }
    return true;
  }

  // Horizon k as the record is read: its shape, and its length, against
  // which the trajectories are measured before the horizons are read
  // again (check_horizons).
  void read_horizon(const json& h, std::size_t k) {
    if (horizon_problems_.size() < 20) {
      std::vector<std::string> found;
      problems_.swap(found);
      check_horizon_types(h, k);
      problems_.swap(found);
      if (!found.empty()) {
        horizon_problems_.push_back(std::move(found));
      }
    }
    const json& length = field(h, "length");
    lengths_.push_back(is_int(length) ? length.get<std::int64_t>() : 0);
  }

  // Calls visit(h, k) for each horizon, in order, reading the record again.
  void for_each_horizon(const HorizonVisit& visit) const {
    [[maybe_unused]] const json nothing_else = json::parse(text_, horizons_apart(false, visit));
  }

  // The shapes of horizon k.
  void check_horizon_types(const json& h, std::size_t k) {
    const std::string at = fmt::format("horizon {}", k);
    if (!h.is_object()) {
      fail(at + " is not an object");
      return;
    }
    if (!is_int(field(h, "index")) ||
        field(h, "index").get<std::int64_t>() != static_cast<std::int64_t>(k)) {
      fail(fmt::format("horizons[{}].index is {}", k, detail::brief(field(h, "index"))));
    }
    if (!is_int(field(h, "length")) || field(h, "length").get<std::int64_t>() < 1) {
      fail(fmt::format("{}: length is {}, not a positive integer", at,
                       detail::brief(field(h, "length"))));
    }
    integer(field(h, "covered_cells"), at + ": covered_cells");
    if (h.contains("fallbacks") &&
        (!is_int(h.at("fallbacks")) || h.at("fallbacks").get<std::int64_t>() < 0)) {
      fail(fmt::format("{}: fallbacks is {}", at, detail::brief(h.at("fallbacks"))));
    }
    time(field(h, "planning_time_s"), at + ": planning_time_s");
    robot_list(field(h, "dropped"), at + ": dropped");
    if (h.contains("failed")) {
      robot_list(h.at("failed"), at + ": failed");
    }
    if (!field(h, "clusters").is_array()) {
      fail(fmt::format("{}: clusters is {}, not a list", at, detail::brief(field(h, "clusters"))));
    } else {
      for (const json& c : h.at("clusters")) {
        if (!field(c, "robots").is_array() || field(c, "robots").empty()) {
          fail(at + ": a cluster without robots");
        }
        ints(field(c, "box"), at + ": a cluster's box", 4);
        for (const char* key : {"robots", "active", "dormant"}) {
          robot_list(field(c, key), fmt::format("{}: a cluster's {}", at, key));
        }
      }
    }
    known_cells(field(h, "discovered"), at + ": discovered");
  }

  void check_types() {
    if (!run_.is_object()) {
      fail("the record is not a JSON object");
      return;
    }
    for (const char* key : {"format", "mode", "motion_model"}) {
      if (!field(run_, key).is_string()) {
        fail(fmt::format("{} is {}, not a string", key, detail::brief(field(run_, key))));
      }
    }
    for (const char* key : {"map", "config", "metrics"}) {
      if (!field(run_, key).is_object()) {
        fail(fmt::format("{} is {}, not an object", key, detail::brief(field(run_, key))));
      }
    }
    for (const char* key : {"robots", "trajectories", "horizons", "initial_known"}) {
      if (!field(run_, key).is_array()) {
        fail(fmt::format("{} is {}, not a list", key, detail::brief(field(run_, key))));
      }
    }
    if (!problems_.empty() || !read_motion_models()) {
      return;
    }
    const json& map = run_.at("map");
    integer(field(map, "width"), "map.width");
    integer(field(map, "height"), "map.height");
    const json& robots = run_.at("robots");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      integer(field(robots[i], "id"), fmt::format("robots[{}].id", i));
      state(field(robots[i], "start"), i, fmt::format("robots[{}].start", i));
    }
    const json& trajectories = run_.at("trajectories");
    for (std::size_t i = 0; i < trajectories.size() && problems_.size() < 20; ++i) {
      if (i >= turtlebot_.size()) {
        break;  // more trajectories than robots: read_trajectories() says so
      }
      if (!trajectories[i].is_array()) {
        fail(fmt::format("trajectories[{}] is not a list", i));
        continue;
      }
      for (std::size_t t = 0; t < trajectories[i].size(); ++t) {
        const std::size_t before = problems_.size();
        state(trajectories[i][t], i, fmt::format("robot {} at t={}", i, t));
        if (problems_.size() != before) {
          break;
        }
      }
    }
    known_cells(run_.at("initial_known"), "initial_known");
    // The horizons were checked as they were read (read_horizon).
    for (const std::vector<std::string>& found : horizon_problems_) {
      if (problems_.size() >= 20) {
        break;
      }
      for (const std::string& p : found) {
        fail(p);
      }
    }
    const json& range = field(field(run_.at("config"), "sensor"), "range");
    if (!is_int(range) || range.get<std::int64_t>() < 1) {
      fail(fmt::format("config.sensor.range is {}, not a positive integer", detail::brief(range)));
    }
    if (const json& sighting = field(field(run_.at("config"), "sensor"), "obstacles");
        !sighting_ok(sighting)) {
      fail(fmt::format("config.sensor.obstacles is {}, not \"centre\" or \"face\"",
                       detail::brief(sighting)));
    }
    const json& m = run_.at("metrics");
    for (const char* key : {"iterations", "total_horizon_length", "total_path_length",
                            "covered_cells", "reachable_free_cells"}) {
      integer(field(m, key), fmt::format("metrics.{}", key));
    }
    if (!field(m, "complete").is_boolean()) {
      fail(fmt::format("metrics.complete is {}, not true or false",
                       detail::brief(field(m, "complete"))));
    }
    time(field(m, "planning_time_s"), "metrics.planning_time_s");
    for (const char* key : {"avg_path_length", "coverage_ratio"}) {
      if (!field(m, key).is_number() || !std::isfinite(field(m, key).get<double>())) {
        fail(fmt::format("metrics.{} is {}, not a number", key, detail::brief(field(m, key))));
      }
    }
    if (m.contains("behaviour") && !m.at("behaviour").is_object()) {
      fail(fmt::format("metrics.behaviour is {}, not an object", detail::brief(m.at("behaviour"))));
    }
  }

  // Robot `robot`'s state, which check_types has found well shaped for its
  // motion model; a grid robot's heading is north.
  RobotState state_of(const json& s, std::size_t robot) const {
    RobotState out{{s.at(0).get<int>(), s.at(1).get<int>()}, Heading::north};
    if (turtlebot_[robot] != 0) {
      out.heading = *heading_of_letter(s.at(2).get<std::string>());
    }
    return out;
  }

  void read_trajectories() {
    const json& robots = run_.at("robots");
    const json& trajectories = run_.at("trajectories");
    if (robots.empty() || robots.size() != trajectories.size()) {
      fail(fmt::format("{} robots but {} trajectories", robots.size(), trajectories.size()));
      return;
    }
    total_ = 0;
    for (const std::int64_t length : lengths_) {
      total_ += length;
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (robots[i].at("id").get<std::size_t>() != i) {
        fail(fmt::format("robots[{}].id is {}", i, detail::brief(robots[i].at("id"))));
      }
      Trajectory t;
      for (const json& s : trajectories[i]) {
        t.push_back(state_of(s, i));
      }
      if (static_cast<std::int64_t>(t.size()) != total_ + 1) {
        fail(fmt::format("robot {}: {} states, the horizons imply {}", i, t.size(), total_ + 1));
        return;
      }
      if (!(t[0] == state_of(robots[i].at("start"), i))) {
        fail(fmt::format("robot {}: trajectory does not begin at its start", i));
      }
      paths_.push_back(std::move(t));
    }
  }

  // Both the cell and the heading (a grid robot's is always north).
  [[nodiscard]] static bool same(const RobotState& a, const RobotState& b) {
    return a.cell == b.cell && a.heading == b.heading;
  }

  // Rule 2: grid waits or moves to a 4-neighbour; turtlebot waits, turns
  // 90 degrees in place, or moves one cell along its heading.
  [[nodiscard]] bool is_primitive(const RobotState& a, const RobotState& b,
                                  std::size_t robot) const {
    const int dx = b.cell.x - a.cell.x;
    const int dy = b.cell.y - a.cell.y;
    if (turtlebot_[robot] == 0) {
      return std::abs(dx) + std::abs(dy) <= 1;
    }
    const auto from = static_cast<std::size_t>(a.heading);
    const auto to = static_cast<std::size_t>(b.heading);
    if (dx == 0 && dy == 0) {
      return (from + 4 - to) % 4 != 2;
    }
    return from == to && dx == kAhead[from].x && dy == kAhead[from].y;
  }

  [[nodiscard]] std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(truth_.width()) +
           static_cast<std::size_t>(c.x);
  }

  // False when a robot stands off the map, where nothing more can be read.
  bool check_states_and_steps() {
    bool on_map = true;
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      const Trajectory& t = paths_[i];
      bool told = false;
      for (std::size_t k = 0; k < t.size(); ++k) {
        on_map = on_map && truth_.contains(t[k].cell);
        if (!told && !truth_.is_free(t[k].cell)) {
          fail(fmt::format("robot {} at t={} on ({}, {}): not a free cell of the true map", i, k,
                           t[k].cell.x, t[k].cell.y));
          told = true;
        }
      }
      for (std::size_t k = 0; k + 1 < t.size(); ++k) {
        if (!is_primitive(t[k], t[k + 1], i)) {
          fail(fmt::format("robot {} t={}->{}: ({}, {}) -> ({}, {}) is no primitive of {}", i, k,
                           k + 1, t[k].cell.x, t[k].cell.y, t[k + 1].cell.x, t[k + 1].cell.y,
                           turtlebot_[i] != 0 ? "turtlebot" : "grid"));
          break;
        }
      }
    }
    std::unordered_set<Cell> starts;
    for (const Trajectory& t : paths_) {
      starts.insert(t[0].cell);
    }
    if (starts.size() != paths_.size()) {
      fail("two robots start on the same cell");
    }
    return on_map;
  }

  void check_collisions() {
    std::unordered_map<Cell, std::size_t> owner;
    owner.reserve(2 * paths_.size());
    for (std::int64_t k = 0; k < total_; ++k) {
      owner.clear();
      for (std::size_t i = 0; i < paths_.size(); ++i) {
        const auto a = static_cast<std::size_t>(k);
        hold_cells(owner, paths_[i][a].cell, paths_[i][a + 1].cell, i,
                   [&](std::size_t other, Cell c) {
                     fail(fmt::format("t={}->{}: robots {} and {} both occupy or sweep ({}, {})", k,
                                      k + 1, other, i, c.x, c.y));
                   });
      }
    }
  }

  void note_known(const json& entry, const std::string& where) {
    const Cell c{entry.at(0).get<int>(), entry.at(1).get<int>()};
    const int obstacle = entry.at(2).get<int>();
    if (!truth_.contains(c)) {
      fail(fmt::format("{}: ({}, {}) is outside the map", where, c.x, c.y));
      return;
    }
    const int truly = truth_.is_free(c) ? 0 : 1;
    if (obstacle != truly) {
      fail(fmt::format("{}: ({}, {}) said {}, truly {}", where, c.x, c.y,
                       obstacle != 0 ? "obstacle" : "free", truly != 0 ? "obstacle" : "free"));
    }
    std::int8_t& known = known_[index(c)];
    if (known != kUnknown) {
      fail(fmt::format("{}: ({}, {}) was already known", where, c.x, c.y));
    }
    known = static_cast<std::int8_t>(obstacle);
  }

  void cover(Cell c) {
    std::uint8_t& covered = covered_[index(c)];
    covered_count_ += covered == 0 ? 1 : 0;
    covered = 1;
  }

  // The asynchronous schedule (docs/run-record.md): horizon k's plans
  // start at plan_start_tick, its first tick (the latency, for the first
  // horizon, every robot holding its start until then: check_async_clock
  // sees that no primitive begins sooner), the planner asked
  // plan_latency_ticks before and not before the previous plans started.
  // Returns the robots it lists as continuing.
  std::set<int> check_plan_start(const json& h, std::size_t k, std::size_t t0) {
    const json& start = field(h, "plan_start_tick");
    const json& continuing = field(h, "continuing");
    if (!continuing.is_array() || !std::all_of(continuing.begin(), continuing.end(),
                                               [](const json& v) { return is_int(v); })) {
      fail(fmt::format("horizon {}: continuing is not a list of robot ids", k));
      return {};
    }
    const auto expected = k == 0 ? latency_ : static_cast<std::int64_t>(t0);
    if (!is_int(start) || start.get<std::int64_t>() != expected) {
      fail(fmt::format("horizon {}: plan_start_tick is {}, the schedule implies {}", k,
                       detail::brief(start), expected));
    } else if (k > 0 && expected - latency_ < last_plan_start_) {
      fail(
          fmt::format("horizon {}: the planner was asked at tick {}, before the plans it was "
                      "busy with started (tick {})",
                      k, expected - latency_, last_plan_start_));
    }
    last_plan_start_ = expected;
    return continuing.get<std::set<int>>();
  }

  void check_horizons() {
    const std::size_t cells = index({0, truth_.height()});
    known_.assign(cells, kUnknown);
    covered_.assign(cells, 0);
    for (const json& k : run_.at("initial_known")) {
      note_known(k, "initial_known");
    }
    const double range = run_.at("config").at("sensor").at("range").get<double>() + 1.5;
    std::set<int> dropped_before;
    std::set<int> failed_before;
    for (const Trajectory& t : paths_) {
      cover(t[0].cell);
    }
    std::size_t t0 = 0;
    for_each_horizon([&](const json& h, std::size_t k) {
      const auto length = h.at("length").get<std::int64_t>();  // >= 1: check_types
      const auto end = t0 + static_cast<std::size_t>(length);
      const auto dropped = h.at("dropped").get<std::set<int>>();
      const auto failed = h.value("failed", std::set<int>{});
      std::set<int> continuing;
      if (async_) {
        continuing = check_plan_start(h, k, t0);
      }
      if (!std::includes(dropped.begin(), dropped.end(), dropped_before.begin(),
                         dropped_before.end())) {
        fail(fmt::format("horizon {}: a dropped robot came back", k));
      }
      if (!std::includes(failed.begin(), failed.end(), failed_before.begin(),
                         failed_before.end())) {
        fail(fmt::format("horizon {}: a failed robot came back", k));
      }
      dropped_before = dropped;
      failed_before = failed;
      dropped_ever_.insert(dropped.begin(), dropped.end());
      dropped_steps_ += static_cast<std::int64_t>(dropped.size()) * length;
      const std::int64_t covered_before = covered_count_;
      std::set<int> seen;
      std::set<int> still(dropped.begin(), dropped.end());
      still.insert(failed.begin(), failed.end());
      std::vector<GridRect> boxes;
      for (const json& c : h.at("clusters")) {
        const auto members = c.at("robots").get<std::vector<int>>();
        const auto active = c.at("active").get<std::set<int>>();
        const auto dormant = c.at("dormant").get<std::set<int>>();
        std::set<int> both(active.begin(), active.end());
        both.insert(dormant.begin(), dormant.end());
        if (both != std::set<int>(members.begin(), members.end()) ||
            both.size() != active.size() + dormant.size()) {
          fail(fmt::format("horizon {}: active and dormant do not split a cluster", k));
        }
        still.insert(dormant.begin(), dormant.end());
        const auto b = c.at("box").get<std::vector<int>>();
        const GridRect box{b.at(0), b.at(1), b.at(2), b.at(3)};
        boxes.push_back(box);
        for (int r : members) {
          if (r < 0 || static_cast<std::size_t>(r) >= paths_.size()) {
            fail(fmt::format("horizon {}: no robot {}", k, r));
            continue;
          }
          if (!seen.insert(r).second || dropped.contains(r) || failed.contains(r) ||
              continuing.contains(r)) {
            fail(
                fmt::format("horizon {}: robot {} is in two clusters, or clustered and dropped, "
                            "failed or continuing",
                            k, r));
          }
          for (std::size_t t = t0; t <= end; ++t) {
            if (!box.contains(paths_[static_cast<std::size_t>(r)][t].cell)) {
              fail(fmt::format("horizon {}: robot {} leaves its box at t={}", k, r, t));
              break;
            }
          }
        }
      }
      std::set<int> all(seen);
      all.insert(dropped.begin(), dropped.end());
      all.insert(failed.begin(), failed.end());
      all.insert(continuing.begin(), continuing.end());
      if (all.size() != seen.size() + dropped.size() + failed.size() + continuing.size() ||
          all.size() != paths_.size() ||
          (!all.empty() &&
           (*all.begin() < 0 || *all.rbegin() >= static_cast<int>(paths_.size())))) {
        fail(fmt::format(
            "horizon {}: {} do not hold every robot once", k,
            async_ ? "clusters, dropped, failed and continuing" : "clusters, dropped and failed"));
      }
      if (boxes_overlap(boxes)) {
        fail(fmt::format("horizon {}: two boxes overlap", k));
      }
      for (int r : still) {
        if (r < 0 || static_cast<std::size_t>(r) >= paths_.size()) {
          continue;
        }
        for (std::size_t t = t0; t <= end; ++t) {
          if (!same(paths_[static_cast<std::size_t>(r)][t],
                    paths_[static_cast<std::size_t>(r)][t0])) {
            fail(fmt::format("horizon {}: robot {} is dormant, dropped or failed but moves", k, r));
            break;
          }
        }
      }
      for (std::size_t i = 0; i < paths_.size(); ++i) {
        for (std::size_t t = t0 + 1; t <= end; ++t) {
          const Cell c = paths_[i][t].cell;
          if (c != paths_[i][t - 1].cell && known_[index(c)] != 0) {
            fail(
                fmt::format("horizon {}: robot {} enters ({}, {}) at t={}, not known free before "
                            "the horizon",
                            k, i, c.x, c.y, t));
            break;
          }
          cover(c);
        }
      }
      no_gain_ += covered_count_ == covered_before ? 1 : 0;
      if (h.at("covered_cells").get<std::int64_t>() != covered_count_) {
        fail(fmt::format("horizon {}: covered_cells is {}, the trajectories give {}", k,
                         detail::brief(h.at("covered_cells")), covered_count_));
      }
      const json& discovered = h.at("discovered");
      const NearbyRobots sensors(paths_, t0, discovered.empty() ? t0 : end, range);
      for (const json& d : discovered) {
        note_known(d, fmt::format("horizon {} discovered", k));
        const Cell c{d.at(0).get<int>(), d.at(1).get<int>()};
        if (!sensors.near(c)) {
          fail(fmt::format("horizon {}: ({}, {}) discovered out of every robot's sensor range", k,
                           c.x, c.y));
        }
      }
      plan_sum_ += h.at("planning_time_s").get<double>();
      t0 = end;
    });
    failed_ = failed_before;
  }

  // Sorted by left edge, a box can only overlap those that begin before it
  // ends: a sweep rather than every pair.
  static bool boxes_overlap(std::vector<GridRect>& boxes) {
    std::sort(boxes.begin(), boxes.end(),
              [](const GridRect& a, const GridRect& b) { return a.x0 < b.x0; });
    for (std::size_t a = 0; a < boxes.size(); ++a) {
      for (std::size_t b = a + 1; b < boxes.size() && boxes[b].x0 <= boxes[a].x1; ++b) {
        if (!boxes[a].intersected(boxes[b]).empty()) {
          return true;
        }
      }
    }
    return false;
  }

  // reachable_free_cells as the run format defines it: the free cells of
  // the true map 4-connected to a seed without entering a blocked cell.
  [[nodiscard]] std::vector<std::uint8_t> flood(const std::vector<Cell>& seeds,
                                                const std::vector<Cell>& blocked) const {
    std::vector<std::uint8_t> reached(covered_.size(), 0);
    for (const Cell& c : blocked) {
      reached[index(c)] = 2;
    }
    std::vector<Cell> frontier;
    for (const Cell& c : seeds) {
      if (reached[index(c)] == 0) {
        reached[index(c)] = 1;
        frontier.push_back(c);
      }
    }
    while (!frontier.empty()) {
      const Cell c = frontier.back();
      frontier.pop_back();
      for (const Cell& d : kAhead) {
        const Cell n{c.x + d.x, c.y + d.y};
        if (truth_.is_free(n) && reached[index(n)] == 0) {
          reached[index(n)] = 1;
          frontier.push_back(n);
        }
      }
    }
    for (const Cell& c : blocked) {
      reached[index(c)] = 0;
    }
    return reached;
  }

  // rhocop-run/2 (docs/run-record.md): a robot type per robot, and the
  // mission in ticks on its schedule. The timeline must be the one the
  // trajectories, the types' durations and the latency imply; no
  // cell is held by two robots at a tick (a robot holds the cells of its
  // move, both of them, for all the move's ticks); the team metrics match.
  struct Durations {
    std::int64_t move = 1;
    std::int64_t rotate = 1;
    std::int64_t wait = 1;
  };

  bool read_team(std::vector<Durations>& per_robot, std::int64_t& latency) {
    const json& team = field(run_, "team");
    if (!team.is_object() ||
        (field(team, "schedule") != "sync" && field(team, "schedule") != "async") ||
        !is_int(field(team, "plan_latency_ticks")) ||
        field(team, "plan_latency_ticks").get<std::int64_t>() < 0) {
      fail(
          "team is not {\"schedule\": \"sync\" or \"async\", \"plan_latency_ticks\": ticks >= 0, "
          "...}");
      return false;
    }
    latency = team.at("plan_latency_ticks").get<std::int64_t>();
    const json& types = field(team, "types");
    if (!types.is_array() || types.empty()) {
      fail("team.types is not a non-empty list");
      return false;
    }
    std::unordered_map<std::string, Durations> by_name;
    for (std::size_t i = 0; i < types.size(); ++i) {
      const json& t = types[i];
      const std::string at = fmt::format("team.types[{}]", i);
      const json& d = field(t, "durations");
      const json& sensor = field(t, "sensor");
      const json& motion = field(t, "motion");
      const bool turtlebot = motion == "turtlebot";
      const std::vector<const char*> keys =
          turtlebot ? std::vector<const char*>{"forward", "rotate", "wait"}
                    : std::vector<const char*>{"move", "wait"};
      const bool durations_ok =
          d.is_object() && d.size() == keys.size() &&
          std::all_of(keys.begin(), keys.end(), [&](const char* k) {
            return is_int(field(d, k)) && field(d, k).get<std::int64_t>() >= 1;
          });
      // A type no robot has moves nobody: either model will do.
      const bool used =
          std::any_of(run_.at("robots").begin(), run_.at("robots").end(),
                      [&](const json& r) { return field(r, "type") == field(t, "name"); });
      const bool any_model = motion == "turtlebot" || motion == "grid";
      const bool model_ok = run_.at("motion_model") == "mixed" || !used
                                ? any_model
                                : motion == run_.at("motion_model");
      if (!field(t, "name").is_string() || !model_ok || !durations_ok ||
          !is_int(field(sensor, "range")) || field(sensor, "range").get<std::int64_t>() < 1 ||
          !field(sensor, "fov_deg").is_number() || !sighting_ok(field(sensor, "obstacles"))) {
        fail(
            fmt::format("{} is not a type of this record's motion model with whole tick "
                        "durations >= 1 ({}) and a sensor",
                        at, fmt::join(keys, ", ")));
        return false;
      }
      if (field(sensor, "range").get<std::int64_t>() >
          field(field(run_.at("config"), "sensor"), "range").get<std::int64_t>()) {
        fail(fmt::format("{} sees farther than config.sensor.range", at));
      }
      if (const json& costs = field(t, "costs"); !costs.is_null()) {
        const bool costs_ok =
            costs.is_object() &&
            std::all_of(kCostKeys.begin(), kCostKeys.end(), [&](const char* k) {
              return field(costs, k).is_number() && field(costs, k).get<double>() >= 0.0;
            });
        if (!costs_ok) {
          fail(fmt::format("{}.costs is not {{\"move\", \"rotate\", \"wait\"}} of costs >= 0", at));
        }
      }
      const Durations ticks{field(d, turtlebot ? "forward" : "move").get<std::int64_t>(),
                            turtlebot ? field(d, "rotate").get<std::int64_t>() : 1,
                            field(d, "wait").get<std::int64_t>()};
      if (!by_name.emplace(t.at("name").get<std::string>(), ticks).second) {
        fail(fmt::format("{}: a second type called {}", at, detail::brief(t.at("name"))));
      }
    }
    const json& robots = run_.at("robots");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const json& type = field(robots[i], "type");
      const auto it = type.is_string() ? by_name.find(type.get<std::string>()) : by_name.end();
      if (it == by_name.end()) {
        fail(
            fmt::format("robots[{}].type is {}, not a type of team.types", i, detail::brief(type)));
        return false;
      }
      per_robot.push_back(it->second);
    }
    return true;
  }

  // The ticks robot `robot`'s step k -> k + 1 takes: a move, a rotation
  // or a wait.
  std::int64_t step_ticks(const Durations& d, std::size_t robot, std::size_t k) const {
    const RobotState& a = paths_[robot][k];
    const RobotState& b = paths_[robot][k + 1];
    return a.cell != b.cell ? d.move : (same(a, b) ? d.wait : d.rotate);
  }

  void check_clock() {
    std::vector<Durations> durations;
    std::int64_t latency = 0;
    if (!read_team(durations, latency)) {
      return;
    }
    if (async_) {
      check_async_clock(durations);
      return;
    }
    const std::size_t n = paths_.size();
    // The first step of each horizon waits for the planner.
    std::vector<std::uint8_t> first_of_horizon(static_cast<std::size_t>(total_), 0);
    std::int64_t step = 0;
    for (const std::int64_t length : lengths_) {
      first_of_horizon[static_cast<std::size_t>(step)] = 1;
      step += length;
    }
    // The timeline the schedule implies: per robot, (tick, state) at tick
    // 0 and at every change. What each robot holds tick by tick needs no
    // check here: the steps' rule (check_collisions, a robot holding both
    // cells of its step for the whole step) already implies the rule in
    // time on this schedule, since every step starts for all robots at once.
    std::vector<std::vector<std::pair<std::int64_t, RobotState>>> expected(n);
    for (std::size_t i = 0; i < n; ++i) {
      expected[i].emplace_back(0, paths_[i][0]);
    }
    std::vector<std::int64_t> ends;
    std::int64_t tick = 0;
    std::int64_t busy_ticks = 0;
    std::int64_t paused = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(total_); ++k) {
      if (first_of_horizon[k] != 0) {
        tick += latency;
        paused += latency;
      }
      std::vector<std::int64_t> ticks(n);
      std::int64_t longest = 1;
      for (std::size_t i = 0; i < n; ++i) {
        ticks[i] = step_ticks(durations[i], i, k);
        longest = std::max(longest, ticks[i]);
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (paths_[i][k + 1] != paths_[i][k]) {
          expected[i].emplace_back(tick + ticks[i], paths_[i][k + 1]);
          busy_ticks += ticks[i];
        }
      }
      tick += longest;
      ends.push_back(tick);
    }
    const json& step_ends = field(run_.at("team"), "step_end_ticks");
    if (!step_ends.is_array() || step_ends.size() != ends.size() ||
        !std::equal(ends.begin(), ends.end(), step_ends.begin(), [](std::int64_t e, const json& v) {
          return is_int(v) && v.get<std::int64_t>() == e;
        })) {
      fail(
          fmt::format("team.step_end_ticks is not what the steps' durations and a latency of {} "
                      "ticks imply (the last step ending at tick {})",
                      latency, ends.empty() ? 0 : ends.back()));
    }
    check_timeline(expected);
    check_team_metrics(ends.empty() ? 0 : ends.back(), busy_ticks, paused);
  }

  // The asynchronous schedule: a step is a tick. Every change of state is
  // a move or a rotation that took its type's ticks, the robot in its
  // pre-state all that while and holding both cells of a move; no cell is
  // held by two robots at a tick; the timeline is the trajectory's changes.
  void check_async_clock(const std::vector<Durations>& durations) {
    const std::size_t n = paths_.size();
    const auto ticks = static_cast<std::size_t>(total_);
    struct Held {
      std::size_t begin;  ///< the primitive runs over ticks (begin, end]
      std::size_t end;
    };
    std::vector<std::vector<Held>> primitives(n);
    std::vector<std::vector<std::pair<std::int64_t, RobotState>>> expected(n);
    std::int64_t busy_ticks = 0;
    for (std::size_t i = 0; i < n; ++i) {
      expected[i].emplace_back(0, paths_[i][0]);
      for (std::size_t t = 1; t <= ticks; ++t) {
        if (same(paths_[i][t - 1], paths_[i][t])) {
          continue;  // a wait: it holds only its cell
        }
        const auto d = static_cast<std::size_t>(step_ticks(durations[i], i, t - 1));
        bool held = d <= t;
        for (std::size_t j = t - std::min(d, t); held && j + 1 < t; ++j) {
          held = same(paths_[i][j], paths_[i][t - 1]);
        }
        if (!held) {
          fail(
              fmt::format("robot {}: its {} ending at tick {} takes {} ticks, but it was not "
                          "in its pre-state from tick {}",
                          i, paths_[i][t].cell != paths_[i][t - 1].cell ? "move" : "rotation", t, d,
                          static_cast<std::int64_t>(t) - static_cast<std::int64_t>(d)));
          return;
        }
        // The first plans start at the latency (check_plan_start): a
        // primitive may end after it and still have begun too soon.
        if (static_cast<std::int64_t>(t - d) < latency_) {
          fail(fmt::format("robot {} moves at tick {}, before the first plan came (tick {})", i,
                           t - d, latency_));
        }
        primitives[i].push_back({t - d, t});
        busy_ticks += static_cast<std::int64_t>(d);
        expected[i].emplace_back(static_cast<std::int64_t>(t), paths_[i][t]);
      }
    }
    std::vector<std::size_t> next(n, 0);
    std::unordered_map<Cell, std::size_t> holder;
    for (std::size_t t = 1; t <= ticks; ++t) {
      holder.clear();
      for (std::size_t i = 0; i < n; ++i) {
        while (next[i] < primitives[i].size() && primitives[i][next[i]].end < t) {
          ++next[i];
        }
        std::array<Cell, 2> cells{paths_[i][t].cell, paths_[i][t].cell};
        if (next[i] < primitives[i].size() && primitives[i][next[i]].begin < t) {
          const std::size_t e = primitives[i][next[i]].end;
          cells = {paths_[i][e - 1].cell, paths_[i][e].cell};
        }
        hold_cells(holder, cells[0], cells[1], i, [&](std::size_t other, Cell c) {
          fail(fmt::format("tick {}->{}: robots {} and {} both hold ({}, {})", t - 1, t, other, i,
                           c.x, c.y));
        });
      }
    }
    const json& step_ends = field(run_.at("team"), "step_end_ticks");
    bool ends_ok = step_ends.is_array() && step_ends.size() == ticks;
    for (std::size_t k = 0; ends_ok && k < ticks; ++k) {
      ends_ok = is_int(step_ends[k]) &&
                step_ends[k].get<std::int64_t>() == static_cast<std::int64_t>(k) + 1;
    }
    if (!ends_ok) {
      fail(
          "team.step_end_ticks is not 1, 2, ..., one tick a step as the asynchronous schedule "
          "has it");
    }
    check_timeline(expected);
    const auto planning = static_cast<std::int64_t>(lengths_.size()) * latency_;
    check_team_metrics(total_, busy_ticks, planning);
  }

  // makespan_ticks, robot_idle_share and planner_busy_share against the
  // schedule's makespan, moving robot-ticks and planning ticks.
  void check_team_metrics(std::int64_t makespan, std::int64_t busy_ticks, std::int64_t planning) {
    const std::size_t n = paths_.size();
    const json& m = run_.at("metrics");
    if (!is_int(field(m, "makespan_ticks")) ||
        m.at("makespan_ticks").get<std::int64_t>() != makespan) {
      fail(fmt::format("metrics.makespan_ticks is {}, the schedule ends at tick {}",
                       detail::brief(field(m, "makespan_ticks")), makespan));
    }
    const double robot_ticks = static_cast<double>(makespan) * static_cast<double>(n);
    const double idle = makespan > 0 ? 1.0 - static_cast<double>(busy_ticks) / robot_ticks : 0.0;
    const double planner =
        makespan > 0 ? static_cast<double>(planning) / static_cast<double>(makespan) : 0.0;
    for (const auto& [key, value] :
         {std::pair{"robot_idle_share", idle}, std::pair{"planner_busy_share", planner}}) {
      const json& v = field(m, key);
      if (!v.is_number() || std::abs(v.get<double>() - value) > 1e-9) {
        fail(
            fmt::format("metrics.{} is {}, the schedule implies {}", key, detail::brief(v), value));
      }
    }
  }

  void check_timeline(
      const std::vector<std::vector<std::pair<std::int64_t, RobotState>>>& expected) {
    const json& timeline = field(run_, "timeline");
    if (!timeline.is_array() || timeline.size() != expected.size()) {
      fail("timeline is not a list with one entry per robot");
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const bool turtlebot = turtlebot_[i] != 0;
      const std::size_t width = turtlebot ? 4 : 3;
      const json& entries = timeline[i];
      bool same = entries.is_array() && entries.size() == expected[i].size();
      for (std::size_t j = 0; same && j < entries.size(); ++j) {
        const json& e = entries[j];
        const auto& [tick, s] = expected[i][j];
        same = e.is_array() && e.size() == width && is_int(e[0]) &&
               e[0].get<std::int64_t>() == tick && e[1] == s.cell.x && e[2] == s.cell.y &&
               (!turtlebot ||
                e[3] == std::string(1, kHeadingLetters[static_cast<std::size_t>(s.heading)]));
      }
      if (!same) {
        fail(
            fmt::format("timeline[{}] is not robot {}'s states in ticks on its "
                        "schedule (its trajectory, its type's durations)",
                        i, i));
      }
    }
  }

  void check_metrics() {
    std::vector<Cell> seeds;
    std::vector<Cell> blocked;
    // With every robot failed, reachability is from the starts, as if none
    // had: a team that broke down has not completed its mission.
    const bool none_working = failed_.size() == paths_.size();
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      if (failed_.empty() || none_working) {
        seeds.push_back(paths_[i][0].cell);
      } else if (failed_.contains(static_cast<int>(i))) {
        blocked.push_back(paths_[i].back().cell);
      } else {
        seeds.push_back(paths_[i].back().cell);
      }
    }
    std::vector<std::uint8_t> reach = flood(seeds, blocked);
    const bool with_covered = !failed_.empty() && !none_working;
    std::int64_t reachable = 0;
    std::int64_t covered_reachable = 0;
    bool complete = true;
    for (std::size_t c = 0; c < reach.size(); ++c) {
      reach[c] = reach[c] == 1 || (with_covered && covered_[c] != 0) ? 1 : 0;
      reachable += reach[c];
      covered_reachable += reach[c] & covered_[c];
      complete = complete && (reach[c] == 0 || covered_[c] != 0);
    }
    std::int64_t path_total = 0;
    for (const Trajectory& t : paths_) {
      for (std::size_t k = 0; k + 1 < t.size(); ++k) {
        path_total += same(t[k], t[k + 1]) ? 0 : 1;
      }
    }
    const json& m = run_.at("metrics");
    const std::map<std::string, std::int64_t> want{
        {"iterations", static_cast<std::int64_t>(lengths_.size())},
        {"total_horizon_length", total_},
        {"total_path_length", path_total},
        {"covered_cells", covered_count_},
        {"reachable_free_cells", reachable}};
    for (const auto& [key, value] : want) {
      if (m.at(key).get<std::int64_t>() != value) {
        fail(fmt::format("metrics.{} is {}, the record implies {}", key, detail::brief(m.at(key)),
                         value));
      }
    }
    const double avg = static_cast<double>(path_total) / static_cast<double>(paths_.size());
    if (std::abs(m.at("avg_path_length").get<double>() - avg) > 1e-6 * std::max(1.0, avg)) {
      fail(fmt::format("metrics.avg_path_length is {}, the record implies {:.4f}",
                       detail::brief(m.at("avg_path_length")), avg));
    }
    const double ratio = static_cast<double>(covered_reachable) /
                         static_cast<double>(std::max<std::int64_t>(1, reachable));
    if (std::abs(m.at("coverage_ratio").get<double>() - ratio) > 1e-6 * std::max(1.0, ratio)) {
      fail(fmt::format("metrics.coverage_ratio is {}, the record implies {:.6f}",
                       detail::brief(m.at("coverage_ratio")), ratio));
    }
    if (m.at("complete").get<bool>() != complete) {
      fail(fmt::format("metrics.complete is {}, the record implies {}",
                       detail::brief(m.at("complete")), complete));
    }
    if (m.at("planning_time_s").get<double>() + 1e-6 < plan_sum_ * 0.999) {
      fail(fmt::format("metrics.planning_time_s {} is below the horizons' sum {:.4f}",
                       detail::brief(m.at("planning_time_s")), plan_sum_));
    }
  }

  // The optional behaviour statistics: counted here from the trajectories
  // step by step, each step's kind by the cells and headings it joins.
  void check_behaviour(const json& b) {
    std::map<std::string, std::int64_t> want{
        {"wait_steps", 0}, {"rotate_steps", 0}, {"forward_steps", 0}, {"forward_onto_covered", 0}};
    std::vector<std::uint8_t> seen(covered_.size(), 0);
    for (const Trajectory& t : paths_) {
      seen[index(t[0].cell)] = 1;
    }
    for (std::int64_t k = 0; k < total_; ++k) {
      const auto a = static_cast<std::size_t>(k);
      std::vector<Cell> entered;
      for (const Trajectory& t : paths_) {
        if (t[a + 1].cell != t[a].cell) {
          want["forward_steps"] += 1;
          want["forward_onto_covered"] += seen[index(t[a + 1].cell)];
          entered.push_back(t[a + 1].cell);
        } else {
          want[same(t[a], t[a + 1]) ? "wait_steps" : "rotate_steps"] += 1;
        }
      }
      for (const Cell& c : entered) {
        seen[index(c)] = 1;
      }
    }
    want["horizons_without_gain"] = no_gain_;
    want["dropped_robots"] = static_cast<std::int64_t>(dropped_ever_.size());
    want["dropped_robot_steps"] = dropped_steps_;
    for (const auto& [key, value] : want) {
      if (!b.contains(key) || !b.at(key).is_number_integer() ||
          b.at(key).get<std::int64_t>() != value) {
        fail(fmt::format("metrics.behaviour.{} is {}, the record implies {}", key,
                         b.contains(key) ? detail::brief(b.at(key)) : "missing", value));
      }
    }
    const double steps = static_cast<double>(total_) * static_cast<double>(paths_.size());
    const double forward = static_cast<double>(want["forward_steps"]);
    const std::map<std::string, double> shares{
        {"wait_share", steps > 0 ? static_cast<double>(want["wait_steps"]) / steps : 0.0},
        {"rotate_share", steps > 0 ? static_cast<double>(want["rotate_steps"]) / steps : 0.0},
        {"forward_share", steps > 0 ? forward / steps : 0.0},
        {"forward_onto_covered_share",
         forward > 0 ? static_cast<double>(want["forward_onto_covered"]) / forward : 0.0}};
    for (const auto& [key, value] : shares) {
      if (!b.contains(key) || !b.at(key).is_number() ||
          std::abs(b.at(key).get<double>() - value) > 1e-6) {
        fail(fmt::format("metrics.behaviour.{} is {}, the record implies {:.6f}", key,
                         b.contains(key) ? detail::brief(b.at(key)) : "missing", value));
      }
    }
  }

  std::string_view text_;
  json run_;  ///< the record without its horizons' contents
  const WorkspaceGrid& truth_;
  std::vector<std::int64_t> lengths_;  ///< per horizon, its length (0 where not an integer)
  /// The problems check_horizon_types found, per horizon that has any.
  std::vector<std::vector<std::string>> horizon_problems_;
  std::vector<std::uint8_t> turtlebot_;  ///< per robot: 1 a turtlebot, 0 a grid robot
  std::vector<Trajectory> paths_;
  std::int64_t total_ = 0;
  bool async_ = false;                ///< a rhocop-run/2 record on the asynchronous schedule
  std::int64_t latency_ = 0;          ///< its team.plan_latency_ticks
  std::int64_t last_plan_start_ = 0;  ///< the previous horizon's plan_start_tick
  static constexpr std::int8_t kUnknown = -1;
  std::vector<std::int8_t> known_;     ///< per cell: kUnknown, or the state the record gave
  std::vector<std::uint8_t> covered_;  ///< per cell: 1 once a robot has stood on it
  std::int64_t covered_count_ = 0;
  std::set<int> failed_;
  double plan_sum_ = 0.0;
  std::set<int> dropped_ever_;
  std::int64_t dropped_steps_ = 0;
  std::int64_t no_gain_ = 0;
  std::vector<std::string> problems_;
};

}  // namespace

std::vector<std::string> validate_run_record(std::string_view text, const WorkspaceGrid& truth) {
  RecordChecker checker(text, truth);
  try {
    checker.read();
  } catch (const Error& e) {
    return {fmt::format("not a strict JSON document: {}", e.what())};
  } catch (const std::exception& e) {
    return {fmt::format("malformed record: {}", e.what())};
  }
  try {
    return checker.check();
  } catch (const std::exception& e) {
    return {fmt::format("malformed record: {}", e.what())};
  }
}

}  // namespace rhocop
