/// Cluster problems and planners: a problem read or handed over, solved by
/// rhocop's planners or by a planner written in Python, which a mission can
/// use by name once registered.

#include <fmt/format.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "convert.hpp"
#include "python_planner.hpp"
#include "rhocop/core/error.hpp"
#include "rhocop/planning/cluster_problem_json.hpp"
#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop::python {
namespace {

/// The Python side of the registry: name -> factory, looked up under the
/// GIL each time a mission makes a planner, so that rhocop's own registry
/// holds no Python object past the interpreter's end.
py::dict python_factories() {
  return py::module_::import("rhocop").attr("_planner_factories").cast<py::dict>();
}

/// "ValueError: message", without the traceback, as rhocop's messages are.
std::string one_line(const py::error_already_set& e) {
  return fmt::format("{}: {}", e.type().attr("__name__").cast<std::string>(),
                     py::str(e.value()).cast<std::string>());
}

PlanStatus status_from_name(const std::string& name) {
  for (PlanStatus s : {PlanStatus::optimal, PlanStatus::feasible, PlanStatus::infeasible,
                       PlanStatus::timeout, PlanStatus::error}) {
    if (plan_status_name(s) == name) {
      return s;
    }
  }
  throw Error(fmt::format(
      "unknown plan status \"{}\" (optimal, feasible, infeasible, timeout or error)", name));
}

SolveLimits limits_of(std::optional<std::uint64_t> budget, std::optional<double> time_limit) {
  SolveLimits limits = time_limit ? SolveLimits::within(*time_limit) : SolveLimits{};
  if (budget) {
    limits.resource_limit = *budget;
  }
  return limits;
}

/// A planner for rhocop.solve(): a registered name, or a Python object.
std::unique_ptr<CoveragePlanner> planner_of(py::handle planner) {
  if (py::isinstance<py::str>(planner)) {
    return make_planner(planner.cast<std::string>());
  }
  return std::make_unique<PythonPlanner>("python", py::reinterpret_borrow<py::object>(planner));
}

}  // namespace

PythonPlanner::PythonPlanner(std::string name, py::object planner)
    : name_(std::move(name)), planner_(std::move(planner)) {}

PythonPlanner::~PythonPlanner() {
  // A mission's worker thread may destroy the planner: its object is
  // released under the GIL, or left to leak if the GIL cannot be had
  // (rather than end the process from a destructor).
  try {
    py::gil_scoped_acquire gil;
    planner_ = py::object();
  } catch (...) {
    static_cast<void>(planner_.release());
  }
}

PlanResult PythonPlanner::solve(const ClusterProblem& problem, const SolveLimits& limits) const {
  check_cluster_problem(problem);
  const auto start = std::chrono::steady_clock::now();
  PlanResult result;
  {
    py::gil_scoped_acquire gil;
    try {
      const py::object answer = planner_.attr("solve")(problem, limits);
      if (py::isinstance<PlanResult>(answer)) {
        result = answer.cast<PlanResult>();
      } else if (answer.is_none()) {
        result.status = PlanStatus::timeout;
        result.message = "the planner returned no plan";
      } else {
        result.plan = trajectories_from_python(answer);
        result.status = PlanStatus::feasible;
      }
    } catch (py::error_already_set& e) {
      throw Error(fmt::format("Python planner \"{}\": {}", name_, one_line(e)));
    }
  }
  result.stats.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.plan.empty()) {
    const std::vector<std::string> problems = check_cluster_plan(problem, result.plan);
    if (!problems.empty()) {
      result.status = PlanStatus::error;
      result.message = fmt::format("Python planner \"{}\" returned an invalid plan: {}", name_,
                                   problems.front());
      result.plan.clear();
    } else {
      result.objective = plan_objective(problem, result.plan);
    }
  }
  return result;
}

void bind_planners(py::module_& m) {
  py::class_<ClusterProblem>(m, "ClusterProblem",
                             "One cluster's coverage problem over one horizon (Eq. 8-13), the "
                             "input of every planner (docs/cluster-planner.md).")
      .def_static("from_json", &parse_cluster_problem, py::arg("text"),
                  py::arg("source") = "problem", "Parses a rhocop-cluster-problem/1 document.")
      .def_static("load", &load_cluster_problem, py::arg("path"))
      .def("to_json", &cluster_problem_to_json)
      .def_property_readonly(
          "motion",
          [](const ClusterProblem& p) { return std::string(motion_model_name(p.motion_model)); })
      .def_readonly("horizon", &ClusterProblem::horizon, "L: every trajectory has L + 1 states")
      .def_readonly("map_width", &ClusterProblem::map_width)
      .def_readonly("map_height", &ClusterProblem::map_height)
      .def_property_readonly(
          "box",
          [](const ClusterProblem& p) {
            return py::make_tuple(p.box.x0, p.box.y0, p.box.x1, p.box.y1);
          },
          "(x0, y0, x1, y1), inclusive: every state stays in it.")
      .def_property_readonly(
          "utility", [](const ClusterProblem& p) { return grid_to_numpy(p.utility); },
          "U_w of each cell of the box, indexed [y - y0, x - x0].")
      .def_property_readonly(
          "allowed", [](const ClusterProblem& p) { return grid_to_numpy(p.allowed); },
          "1 where a robot may be, indexed [y - y0, x - x0].")
      .def_property_readonly("starts",
                             [](const ClusterProblem& p) { return states_to_python(p.starts); })
      .def_property_readonly("costs",
                             [](const ClusterProblem& p) {
                               py::dict d;
                               d["move"] = p.costs.move;
                               d["rotate"] = p.costs.rotate;
                               d["wait"] = p.costs.wait;
                               return d;
                             })
      .def_property_readonly(
          "terminal",
          [](const ClusterProblem& p) {
            py::list out;
            for (const auto& t : p.terminal) {
              out.append(grid_to_numpy(t));
            }
            return out;
          },
          "Per robot, the value of each end state (docs/cluster-planner.md), or [] for none.")
      .def(
          "check_plan",
          [](const ClusterProblem& p, py::handle plan) {
            return check_cluster_plan(p, trajectories_from_python(plan));
          },
          py::arg("plan"), "Everything wrong with `plan`, one line each; [] when it is feasible.")
      .def(
          "objective",
          [](const ClusterProblem& p, py::handle plan) {
            const auto trajectories = trajectories_from_python(plan);
            const auto problems = check_cluster_plan(p, trajectories);
            if (!problems.empty()) {
              throw Error("objective of an invalid plan: " + problems.front());
            }
            return plan_objective(p, trajectories);
          },
          py::arg("plan"), "The value the planners maximise, of a feasible plan.")
      .def("all_wait_plan",
           [](const ClusterProblem& p) { return trajectories_to_python(all_wait_plan(p)); });

  py::class_<SolveLimits>(m, "SolveLimits", "When a solve must stop.")
      .def("expired", &SolveLimits::expired,
           "True once the mission asks the solve to stop or its deadline has passed.")
      .def_readonly("resource_limit", &SolveLimits::resource_limit,
                    "The deterministic budget (nodes or rlimit units), or None.");

  py::class_<PlanResult>(m, "PlanResult", "A planner's answer.")
      .def(py::init([](py::handle plan, const std::string& status, const std::string& message) {
             PlanResult r;
             r.plan = trajectories_from_python(plan);
             r.status = status_from_name(status);
             r.message = message;
             return r;
           }),
           py::arg("plan"), py::arg("status") = "feasible", py::arg("message") = "")
      .def_property_readonly(
          "status", [](const PlanResult& r) { return std::string(plan_status_name(r.status)); })
      .def_readonly("objective", &PlanResult::objective)
      .def_property_readonly("plan",
                             [](const PlanResult& r) { return trajectories_to_python(r.plan); })
      .def_readonly("message", &PlanResult::message)
      .def_property_readonly("nodes", [](const PlanResult& r) { return r.stats.nodes; })
      .def_property_readonly("solve_time_s",
                             [](const PlanResult& r) { return r.stats.solve_time_s; })
      .def("__bool__", [](const PlanResult& r) { return static_cast<bool>(r); });

  m.def(
      "solve",
      [](const ClusterProblem& problem, py::handle planner, std::optional<std::uint64_t> budget,
         std::optional<double> time_limit) {
        const std::unique_ptr<CoveragePlanner> p = planner_of(planner);
        const SolveLimits limits = limits_of(budget, time_limit);
        py::gil_scoped_release release;
        return p->solve(problem, limits);
      },
      py::arg("problem"), py::arg("planner") = std::string(kDefaultPlanner),
      py::arg("budget") = py::none(), py::arg("time_limit") = py::none(),
      "Solves `problem` with a planner named (bnb, z3, or one registered) or given as an "
      "object, within `budget` nodes or rlimit units (default rhocop's) and `time_limit` "
      "seconds.");

  m.attr("_planner_factories") = py::dict();
  m.def(
      "register_planner",
      [](const std::string& name, py::object factory) {
        if (!PyCallable_Check(factory.ptr())) {
          throw Error(fmt::format("register_planner(\"{}\"): the factory must be callable", name));
        }
        py::dict factories = python_factories();
        if (!factories.contains(name)) {
          register_planner(name, [name]() -> std::unique_ptr<CoveragePlanner> {
            py::gil_scoped_acquire gil;
            try {
              return std::make_unique<PythonPlanner>(name, python_factories()[name.c_str()]());
            } catch (py::error_already_set& e) {
              throw Error(fmt::format("making Python planner \"{}\": {}", name, one_line(e)));
            }
          });
        }
        factories[name.c_str()] = std::move(factory);
      },
      py::arg("name"), py::arg("factory"),
      "Makes the planners `factory()` returns (objects with solve(problem, limits)) available "
      "to missions and GlobalPlanner under `name`, as config={'planner': name}. Registering a "
      "name again from Python replaces its factory; rhocop's names (bnb, z3) are refused.");
  m.def("planner_names", [] {
    std::vector<std::string> names;
    for (std::string_view n : planner_names()) {
      names.emplace_back(n);
    }
    return names;
  });

  // The base class a Python planner may derive from: it documents the
  // protocol; any object with solve(problem, limits) will do.
  py::exec(R"(
class CoveragePlanner:
    """A cluster planner written in Python.

    solve(problem, limits) returns a plan (a list with one trajectory per
    robot of problem.starts, each horizon + 1 (x, y, heading) states, the
    first its start), a rhocop.PlanResult, or None for no plan. rhocop
    checks the plan against the problem's rules; a mission never executes
    one that breaks them. Missions call solve() from several threads, one
    cluster each, taking the GIL.
    """

    def solve(self, problem, limits):
        raise NotImplementedError("CoveragePlanner.solve")
)",
           m.attr("__dict__"));
}

}  // namespace rhocop::python
