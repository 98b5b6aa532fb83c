#include "rhocop/planning/cluster_problem_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/strict_json.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/core/limits.hpp"

namespace rhocop {
namespace {

using nlohmann::json;

constexpr std::string_view kProblemFormat = "rhocop-cluster-problem/1";
constexpr std::string_view kPlanFormat = "rhocop-cluster-plan/1";

/// Reads the fields of one JSON document, every error naming the field.
class Fields {
 public:
  explicit Fields(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw ParseError(source_, 0, 0, fmt::format("field '{}': {}", field, what));
  }

  /// object[key]; `parent` names the object in messages ("costs").
  const json& member(const json& object, const char* key, std::string_view parent = {}) const {
    const auto it = object.find(key);
    if (it == object.end()) {
      fail(parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key), "is missing");
    }
    return *it;
  }

  std::int64_t integer(const json& value, const std::string& field, std::int64_t lo,
                       std::int64_t hi) const {
    const auto v = detail::json_integer(value);
    if (!v) {
      fail(field, fmt::format("expected an integer, got {}", detail::brief(value)));
    }
    if (*v < lo || *v > hi) {
      fail(field, fmt::format("{} is outside {}..{}", *v, lo, hi));
    }
    return *v;
  }

  double number(const json& value, const std::string& field) const {
    if (!value.is_number()) {
      fail(field, fmt::format("expected a number, got {}", detail::brief(value)));
    }
    const auto v = value.get<double>();
    if (!std::isfinite(v)) {
      fail(field, "is not finite");
    }
    return v;
  }

  const json& array(const json& value, const std::string& field, std::size_t size) const {
    if (!value.is_array() || (size != 0 && value.size() != size)) {
      fail(field, size == 0 ? std::string("expected an array")
                            : fmt::format("expected an array of {} values", size));
    }
    return value;
  }

 private:
  const std::string& source_;
};

nlohmann::ordered_json state_json(const RobotState& s, MotionModelKind model) {
  if (model == MotionModelKind::grid) {
    return nlohmann::ordered_json::array({s.cell.x, s.cell.y});
  }
  return nlohmann::ordered_json::array({s.cell.x, s.cell.y, std::string(heading_name(s.heading))});
}

/// The optional terminal values: one map-sized array per robot, each entry
/// inside the box a number (grid) or [N, E, S, W] (turtlebot), or null
/// for 0; entries outside the box are not read.
void parse_terminal(const Fields& f, const json& terminal, ClusterProblem& p) {
  f.array(terminal, "terminal", p.starts.size());
  p.enable_terminal_values();
  for (std::size_t r = 0; r < p.starts.size(); ++r) {
    const int headings = p.state_headings(r);
    const std::string name = fmt::format("terminal[{}]", r);
    const json& rows = f.array(terminal[r], name, static_cast<std::size_t>(p.map_height));
    for (int y = p.box.y0; y <= p.box.y1; ++y) {
      const std::string row_name = fmt::format("{}[{}]", name, y);
      const json& row = f.array(rows[static_cast<std::size_t>(y)], row_name,
                                static_cast<std::size_t>(p.map_width));
      for (int x = p.box.x0; x <= p.box.x1; ++x) {
        const json& v = row[static_cast<std::size_t>(x)];
        const std::string cell_name = fmt::format("{}[{}]", row_name, x);
        if (v.is_null()) {
          continue;
        }
        if (headings == 1) {
          p.set_terminal_value(r, {{x, y}, Heading::north}, f.number(v, cell_name));
          continue;
        }
        if (!v.is_array() || v.size() != 4) {
          f.fail(cell_name, "expected null or [N, E, S, W] values for a turtlebot");
        }
        for (Heading h : kHeadings) {
          p.set_terminal_value(r, {{x, y}, h},
                               f.number(v[static_cast<std::size_t>(h)],
                                        fmt::format("{}[{}]", cell_name, static_cast<int>(h))));
        }
      }
    }
  }
}

/// cost(gamma) as {"move": ..., "rotate": ..., "wait": ...}, `name` naming it.
PrimitiveCosts parse_costs(const Fields& f, const json& costs, const std::string& name) {
  if (!costs.is_object()) {
    f.fail(name, "expected an object {\"move\": ..., \"rotate\": ..., \"wait\": ...}");
  }
  PrimitiveCosts c;
  c.move = f.number(f.member(costs, "move", name), name + ".move");
  c.rotate = f.number(f.member(costs, "rotate", name), name + ".rotate");
  c.wait = f.number(f.member(costs, "wait", name), name + ".wait");
  return c;
}

/// The ticks each robot's primitives take, under the names a team file
/// gives them: `forward` and `rotate` for a turtlebot, `move` for a grid
/// robot, each 1..kMaxPrimitiveTicks, a missing one 1.
void parse_durations(const Fields& f, const json& durations, ClusterProblem& p) {
  f.array(durations, "robot_durations", p.starts.size());
  for (std::size_t r = 0; r < p.starts.size(); ++r) {
    const std::string name = fmt::format("robot_durations[{}]", r);
    const json& d = durations[r];
    if (!d.is_object()) {
      f.fail(name, fmt::format("expected an object of ticks, got {}", detail::brief(d)));
    }
    const bool grid = p.model_kind(r) == MotionModelKind::grid;
    PrimitiveDurations ticks;
    for (const auto& [key, value] : d.items()) {
      const auto n = static_cast<int>(
          f.integer(value, fmt::format("{}.{}", name, key), 1, kMaxPrimitiveTicks));
      if (key == (grid ? "move" : "forward")) {
        ticks.forward = n;
      } else if (!grid && key == "rotate") {
        ticks.rotate = n;
      } else {
        f.fail(fmt::format("{}.{}", name, key),
               grid ? "a grid robot's durations are `move`"
                    : "a turtlebot's durations are `forward` and `rotate`");
      }
    }
    p.robot_durations.push_back(ticks);
  }
}

/// The reservations: one array per step of [x, y] cells in the map.
void parse_reservations(const Fields& f, const json& reserved, ClusterProblem& p) {
  f.array(reserved, "reserved", static_cast<std::size_t>(p.horizon));
  for (std::size_t t = 0; t < reserved.size(); ++t) {
    const std::string step = fmt::format("reserved[{}]", t);
    std::vector<Cell>& cells = p.reserved.emplace_back();
    for (std::size_t i = 0; i < f.array(reserved[t], step, 0).size(); ++i) {
      const std::string name = fmt::format("{}[{}]", step, i);
      const json& c = f.array(reserved[t][i], name, 2);
      cells.push_back({static_cast<int>(f.integer(c[0], name + "[0]", 0, p.map_width - 1)),
                       static_cast<int>(f.integer(c[1], name + "[1]", 0, p.map_height - 1))});
    }
  }
}

}  // namespace

ClusterProblem parse_cluster_problem(std::string_view text, const std::string& source) {
  const json doc = detail::parse_strict_json(text, source);
  const Fields f(source);
  if (!doc.is_object()) {
    throw ParseError(source, 0, 0, "expected a JSON object (a rhocop-cluster-problem/1)");
  }
  const json& format = f.member(doc, "format");
  if (!format.is_string() || format.get<std::string>() != kProblemFormat) {
    f.fail("format", fmt::format("expected \"{}\", got {}", kProblemFormat, detail::brief(format)));
  }
  const json& model_field = f.member(doc, "motion_model");
  const auto model =
      model_field.is_string() ? parse_motion_model(model_field.get<std::string>()) : std::nullopt;
  if (!model) {
    f.fail("motion_model",
           fmt::format("expected \"turtlebot\" or \"grid\", got {}", detail::brief(model_field)));
  }
  const auto horizon =
      static_cast<int>(f.integer(f.member(doc, "horizon"), "horizon", 1, limits::kMaxHorizon));
  const auto width =
      static_cast<int>(f.integer(f.member(doc, "width"), "width", 1, limits::kMaxMapSide));
  const auto height =
      static_cast<int>(f.integer(f.member(doc, "height"), "height", 1, limits::kMaxMapSide));
  if (std::int64_t{width} * height > limits::kMaxMapCells) {
    f.fail("width", fmt::format("{} x {} cells exceed the limit of {}", width, height,
                                limits::kMaxMapCells));
  }
  const json& box_field = f.array(f.member(doc, "box"), "box", 4);
  GridRect box{static_cast<int>(f.integer(box_field[0], "box[0]", 0, width - 1)),
               static_cast<int>(f.integer(box_field[1], "box[1]", 0, height - 1)),
               static_cast<int>(f.integer(box_field[2], "box[2]", 0, width - 1)),
               static_cast<int>(f.integer(box_field[3], "box[3]", 0, height - 1))};
  if (box.empty()) {
    f.fail("box", "needs x0 <= x1 and y0 <= y1");
  }
  ClusterProblem p = ClusterProblem::empty_over(*model, horizon, width, height, box);

  const json& utility =
      f.array(f.member(doc, "utility"), "utility", static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const std::string row_name = fmt::format("utility[{}]", y);
    const json& row =
        f.array(utility[static_cast<std::size_t>(y)], row_name, static_cast<std::size_t>(width));
    for (int x = 0; x < width; ++x) {
      const json& v = row[static_cast<std::size_t>(x)];
      const std::string name = fmt::format("utility[{}][{}]", y, x);
      if (v.is_null()) {
        if (p.in_box({x, y})) {
          p.forbid({x, y});
        }
        continue;
      }
      const double u = f.number(v, name);
      if (p.in_box({x, y})) {
        p.set_utility({x, y}, u);
      }
    }
  }

  const json& robots = f.array(f.member(doc, "robots"), "robots", 0);
  if (robots.empty()) {
    f.fail("robots", "no robot");
  }
  if (robots.size() > static_cast<std::size_t>(limits::kMaxClusterRobots)) {
    f.fail("robots", fmt::format("{} robots exceed the limit of {}", robots.size(),
                                 limits::kMaxClusterRobots));
  }
  if (const auto it = doc.find("robot_models"); it != doc.end()) {
    const json& models = f.array(*it, "robot_models", robots.size());
    for (std::size_t r = 0; r < models.size(); ++r) {
      const auto kind =
          models[r].is_string() ? parse_motion_model(models[r].get<std::string>()) : std::nullopt;
      if (!kind) {
        f.fail(fmt::format("robot_models[{}]", r),
               fmt::format("expected \"turtlebot\" or \"grid\", got {}", detail::brief(models[r])));
      }
      p.robot_models.push_back(*kind);
    }
  }
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const std::string name = fmt::format("robots[{}]", r);
    const bool grid = p.model_kind(r) == MotionModelKind::grid;
    const std::size_t arity = grid ? 2 : 3;
    if (!robots[r].is_array() || robots[r].size() != arity) {
      f.fail(name,
             grid ? "expected [x, y] for a grid robot" : "expected [x, y, \"H\"] for a turtlebot");
    }
    RobotState s;
    s.cell = {static_cast<int>(f.integer(robots[r][0], name + "[0]", 0, width - 1)),
              static_cast<int>(f.integer(robots[r][1], name + "[1]", 0, height - 1))};
    if (arity == 3) {
      const auto h =
          robots[r][2].is_string() ? parse_heading(robots[r][2].get<std::string>()) : std::nullopt;
      if (!h) {
        f.fail(name + "[2]", fmt::format("expected \"N\", \"E\", \"S\" or \"W\", got {}",
                                         detail::brief(robots[r][2])));
      }
      s.heading = *h;
    }
    p.starts.push_back(s);
  }

  if (const auto it = doc.find("robot_durations"); it != doc.end()) {
    parse_durations(f, *it, p);
  }
  if (const auto it = doc.find("terminal"); it != doc.end()) {
    parse_terminal(f, *it, p);
  }
  if (const auto it = doc.find("reserved"); it != doc.end()) {
    parse_reservations(f, *it, p);
  }

  p.costs = parse_costs(f, f.member(doc, "costs"), "costs");
  if (const auto it = doc.find("robot_costs"); it != doc.end()) {
    f.array(*it, "robot_costs", p.starts.size());
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      p.robot_costs.push_back(parse_costs(f, (*it)[r], fmt::format("robot_costs[{}]", r)));
    }
  }
  try {
    check_cluster_problem(p);
  } catch (const ParseError&) {
    throw;
  } catch (const Error& e) {
    throw ParseError(source, 0, 0, e.what());
  }
  return p;
}

ClusterProblem load_cluster_problem(const std::filesystem::path& path) {
  return parse_cluster_problem(read_file(path, std::int64_t{64} << 20), path.string());
}

std::string cluster_problem_to_json(const ClusterProblem& p) {
  nlohmann::ordered_json utility = nlohmann::ordered_json::array();
  for (int y = 0; y < p.map_height; ++y) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int x = 0; x < p.map_width; ++x) {
      const auto u = p.utility_of({x, y});
      row.push_back(u ? nlohmann::ordered_json(*u) : nlohmann::ordered_json(nullptr));
    }
    utility.push_back(std::move(row));
  }
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < p.starts.size(); ++r) {
    robots.push_back(state_json(p.starts[r], p.model_kind(r)));
  }
  nlohmann::ordered_json doc;
  doc["format"] = kProblemFormat;
  doc["motion_model"] = motion_model_name(p.motion_model);
  doc["horizon"] = p.horizon;
  doc["width"] = p.map_width;
  doc["height"] = p.map_height;
  doc["box"] = {p.box.x0, p.box.y0, p.box.x1, p.box.y1};
  doc["utility"] = std::move(utility);
  doc["robots"] = std::move(robots);
  if (!p.robot_models.empty()) {
    nlohmann::ordered_json models = nlohmann::ordered_json::array();
    for (MotionModelKind kind : p.robot_models) {
      models.push_back(motion_model_name(kind));
    }
    doc["robot_models"] = std::move(models);
  }
  if (!p.robot_durations.empty()) {
    nlohmann::ordered_json durations = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      const PrimitiveDurations& d = p.robot_durations[r];
      durations.push_back(
          p.model_kind(r) == MotionModelKind::grid
              ? nlohmann::ordered_json{{"move", d.forward}}
              : nlohmann::ordered_json{{"forward", d.forward}, {"rotate", d.rotate}});
    }
    doc["robot_durations"] = std::move(durations);
  }
  const auto costs_json = [](const PrimitiveCosts& c) {
    return nlohmann::ordered_json{{"move", c.move}, {"rotate", c.rotate}, {"wait", c.wait}};
  };
  doc["costs"] = costs_json(p.costs);
  if (!p.robot_costs.empty()) {
    nlohmann::ordered_json costs = nlohmann::ordered_json::array();
    for (const PrimitiveCosts& c : p.robot_costs) {
      costs.push_back(costs_json(c));
    }
    doc["robot_costs"] = std::move(costs);
  }
  if (!p.terminal.empty()) {
    nlohmann::ordered_json terminal = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < p.starts.size(); ++r) {
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (int y = 0; y < p.map_height; ++y) {
        nlohmann::ordered_json row = nlohmann::ordered_json::array();
        for (int x = 0; x < p.map_width; ++x) {
          if (!p.in_box({x, y})) {
            row.push_back(nullptr);
          } else if (p.state_headings(r) == 1) {
            row.push_back(p.terminal_value(r, {{x, y}, Heading::north}));
          } else {
            nlohmann::ordered_json values = nlohmann::ordered_json::array();
            for (Heading h : kHeadings) {
              values.push_back(p.terminal_value(r, {{x, y}, h}));
            }
            row.push_back(std::move(values));
          }
        }
        rows.push_back(std::move(row));
      }
      terminal.push_back(std::move(rows));
    }
    doc["terminal"] = std::move(terminal);
  }
  if (!p.reserved.empty()) {
    nlohmann::ordered_json reserved = nlohmann::ordered_json::array();
    for (const std::vector<Cell>& step : p.reserved) {
      nlohmann::ordered_json cells = nlohmann::ordered_json::array();
      for (const Cell& c : step) {
        cells.push_back({c.x, c.y});
      }
      reserved.push_back(std::move(cells));
    }
    doc["reserved"] = std::move(reserved);
  }
  return doc.dump() + "\n";
}

std::string cluster_plan_to_json(const ClusterProblem& p, const PlanResult& result,
                                 std::string_view planner) {
  nlohmann::ordered_json plans = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < result.plan.size(); ++r) {
    nlohmann::ordered_json states = nlohmann::ordered_json::array();
    for (const RobotState& s : result.plan[r]) {
      states.push_back(state_json(s, p.model_kind(r)));
    }
    plans.push_back(std::move(states));
  }
  nlohmann::ordered_json doc;
  doc["format"] = kPlanFormat;
  doc["status"] = plan_status_name(result.status);
  doc["objective"] = result.objective;
  doc["plans"] = std::move(plans);
  doc["solve_time_s"] = result.stats.solve_time_s;
  doc["planner"] = planner;
  doc["statistics"] = {{"variables", result.stats.variables},
                       {"constraints", result.stats.constraints},
                       {"nodes", result.stats.nodes},
                       {"fell_back", result.stats.fell_back}};
  if (!result.message.empty()) {
    doc["message"] = result.message;
  }
  return doc.dump() + "\n";
}

}  // namespace rhocop
