/// Whole missions (Section III) from Python: the CLI's parameters, the
/// record as Python objects, numpy arrays and `rhocop-run/1` JSON.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/mission/mission.hpp"
#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/map_loaders.hpp"

namespace rhocop::python {
namespace {

/// A mission's record, with its JSON written once on first use.
class Record {
 public:
  explicit Record(MissionRecord record) : record_(std::move(record)) {}

  [[nodiscard]] const MissionRecord& record() const noexcept { return record_; }
  [[nodiscard]] const std::string& json() const {
    if (!json_) {
      json_ = run_record_to_json(record_);
    }
    return *json_;
  }
  /// The JSON document as Python objects.
  [[nodiscard]] py::object as_dict() const {
    return py::module_::import("json").attr("loads")(json());
  }

 private:
  MissionRecord record_;
  mutable std::optional<std::string> json_;
};

std::vector<RobotFailure> failures_from_python(py::handle failures) {
  std::vector<RobotFailure> out;
  for (py::handle f : failures) {
    const auto pair = f.cast<std::pair<int, int>>();
    out.push_back({pair.first, pair.second});
  }
  return out;
}

/// Calls the user's progress callback after each horizon, and turns
/// Ctrl-C (or an exception in the callback) into a stop: the mission ends
/// at the next horizon and the exception is raised once it has.
class ProgressRelay {
 public:
  explicit ProgressRelay(py::object callback) : callback_(std::move(callback)) {}

  [[nodiscard]] std::stop_token token() const { return stop_.get_token(); }

  void operator()(const MissionProgress& m) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) {
        throw py::error_already_set();
      }
      if (!callback_.is_none()) {
        py::dict d;
        d["horizon"] = m.horizon;
        d["covered"] = m.covered;
        d["reachable"] = m.reachable;
        d["elapsed_s"] = m.elapsed_s;
        callback_(d);
      }
    } catch (py::error_already_set& e) {
      raised_.emplace(std::move(e));
      stop_.request_stop();
    }
  }

  /// Raises what stopped the mission, if anything did; under the GIL.
  void rethrow() {
    if (raised_) {
      py::error_already_set e = std::move(*raised_);
      raised_.reset();
      throw e;
    }
  }

  // Destroyed in run(), which holds the GIL except around run_mission: its
  // Python objects need it, and a pending error's deleter takes it itself
  // (pybind11 2.10).
  ~ProgressRelay() = default;
  ProgressRelay(const ProgressRelay&) = delete;
  ProgressRelay& operator=(const ProgressRelay&) = delete;

 private:
  py::object callback_;
  std::stop_source stop_;
  std::optional<py::error_already_set> raised_;
};

Record run(const LoadedWorkspace& workspace, std::optional<int> robots, py::handle starts,
           const std::string& mode, const std::optional<std::string>& motion, std::uint64_t seed,
           py::handle config, py::handle preset, int threads, int max_horizons, int stall_horizons,
           py::handle failures, std::optional<int> sensor_range, std::optional<double> fov,
           const std::optional<std::string>& sight_obstacles,
           const std::optional<std::filesystem::path>& team, int plan_latency,
           const std::string& schedule, py::object on_horizon) {
  MissionParams params;
  params.mode = mode_from_name(mode);
  params.motion = motion_from_name(motion.value_or("turtlebot"));
  if (team) {
    params.team = load_team(*team);
    // The team's robots give the motion model; run_mission refuses another.
    params.motion = motion ? motion_from_name(*motion) : params.team->type_of(0).motion;
  }
  const auto parsed = parse_team_schedule(schedule);
  if (!parsed) {
    throw Error(fmt::format("run_mission: schedule '{}' is not {}", schedule,
                            fmt::join(team_schedule_names(), " or ")));
  }
  params.schedule = *parsed;
  params.seed = seed;
  params.threads = threads;
  params.max_horizons = max_horizons;
  params.stall_horizons = stall_horizons;
  apply_preset_and_config(preset, config, params);
  params.failures = failures_from_python(failures);
  if (sensor_range || fov || sight_obstacles) {
    RangeFinderParams sensor = params.sensor.value_or(default_range_finder(params.motion));
    sensor.range = sensor_range.value_or(sensor.range);
    sensor.fov_deg = fov.value_or(sensor.fov_deg);
    if (sight_obstacles) {
      sensor.obstacles = sighting_from_name(*sight_obstacles);
    }
    params.sensor = sensor;
  }
  std::vector<RobotState> placed;
  if (params.team) {
    if (robots || !starts.is_none()) {
      throw Error("run_mission: a team places its own robots; give no robots or starts");
    }
    placed = params.team->starts();
  } else if (!starts.is_none()) {
    if (robots) {
      throw Error("run_mission: give robots or starts, not both");
    }
    placed = states_from_python(starts, "start");
  } else {
    placed = place_robots(workspace.grid, robots.value_or(params.mode == MissionMode::solo ? 1 : 4),
                          seed);
  }
  params.plan_latency_ticks = plan_latency;
  team_up_for_schedule(params, placed);
  ProgressRelay relay(std::move(on_horizon));
  params.stop = relay.token();
  params.on_horizon = [&relay](const MissionProgress& m) { relay(m); };
  std::optional<MissionRecord> record;
  {
    py::gil_scoped_release release;
    record.emplace(run_mission(workspace, std::move(placed), params));
  }
  relay.rethrow();
  return Record(std::move(*record));
}

}  // namespace

void bind_mission(py::module_& m) {
  py::class_<Record>(m, "Record", "A mission's rhocop-run/1 record (/2 for a team's).")
      .def_property_readonly(
          "metrics",
          [](const Record& r) {
            const py::object document = r.as_dict();
            return py::object(document["metrics"]);
          },
          "The record's metrics object as a dict (docs/run-record.md names each key).")
      .def("to_json", &Record::json, "The rhocop-run/1 (or /2) document.")
      .def("as_dict", &Record::as_dict, "The whole document as Python objects.")
      .def(
          "save",
          [](const Record& r, const std::filesystem::path& path) { write_file(path, r.json()); },
          py::arg("path"))
      .def_property_readonly("complete",
                             [](const Record& r) { return r.record().metrics.complete; })
      .def_property_readonly("stop_reason", [](const Record& r) { return r.record().stop_reason; })
      .def_property_readonly("horizons", [](const Record& r) { return r.record().horizons.size(); })
      .def_property_readonly("starts",
                             [](const Record& r) { return states_to_python(r.record().starts); })
      .def_property_readonly(
          "trajectories",
          [](const Record& r) { return trajectories_to_numpy(r.record().trajectories); },
          "robots x (total horizon length + 1) x 3: x, y and heading (0-3: N E S W).")
      .def_property_readonly(
          "coverage",
          [](const Record& r) {
            std::vector<std::int64_t> covered;
            for (const HorizonRecord& h : r.record().horizons) {
              covered.push_back(h.covered_cells);
            }
            return py::array_t<std::int64_t>(static_cast<py::ssize_t>(covered.size()),
                                             covered.data());
          },
          "Distinct cells covered after each horizon.")
      .def(
          "validate",
          [](const Record& r, const LoadedWorkspace& truth) {
            return validate_run_record(r.json(), truth.grid);
          },
          py::arg("workspace"),
          "Every rule of the run format the record breaks against `workspace`; [] when none.");

  m.def("run_mission", &run, py::arg("workspace"), py::kw_only(), py::arg("robots") = py::none(),
        py::arg("starts") = py::none(), py::arg("mode") = "rhocop", py::arg("motion") = py::none(),
        py::arg("seed") = 1, py::arg("config") = py::none(), py::arg("preset") = py::none(),
        py::arg("threads") = 0, py::arg("max_horizons") = 100000, py::arg("stall_horizons") = 200,
        py::arg("failures") = py::list(), py::arg("sensor_range") = py::none(),
        py::arg("fov") = py::none(), py::arg("sight_obstacles") = py::none(),
        py::arg("team") = py::none(), py::arg("plan_latency") = 0, py::arg("schedule") = "sync",
        py::arg("on_horizon") = py::none(),
        "Runs a whole mission, as `rhocop run` does, and returns its Record. `robots` are "
        "placed from `seed`, or `starts` gives [(x, y[, heading]), ...], or `team` names a team "
        "file (docs/teams.md: robot types and robots; the mission runs in ticks on `schedule` "
        "'sync' or 'async', `plan_latency` ticks of planning a plan, its record a "
        "rhocop-run/2; without a team, an 'async' schedule or a latency makes the placed "
        "robots a team of one type); `motion` is turtlebot unless "
        "a team says otherwise; `config` is a dict of configuration keys or a file; `failures` "
        "[(robot, horizon), ...]; `sight_obstacles` 'centre' or 'face' (docs/cli.md, "
        "--sight-obstacles); `on_horizon(progress)` is called after each horizon. The GIL "
        "is released while it plans; Ctrl-C stops it.");

  m.def(
      "validate_record",
      [](const std::string& json, const LoadedWorkspace& truth) {
        return validate_run_record(json, truth.grid);
      },
      py::arg("json"), py::arg("workspace"),
      "Every rule of the run format a rhocop-run/1 document breaks against `workspace`.");
}

}  // namespace rhocop::python
