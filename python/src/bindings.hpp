#pragma once
/// @file
/// The parts of the `rhocop` Python module, each bound in its own file.

#include <pybind11/pybind11.h>

namespace rhocop::python {

void bind_workspace(pybind11::module_& m);  ///< Workspace, load_workspace
void bind_mission(pybind11::module_& m);    ///< run_mission, Record, validate
void bind_step_api(pybind11::module_& m);   ///< GlobalView, LocalView, GlobalPlanner
void bind_planners(pybind11::module_& m);   ///< ClusterProblem, solve, register_planner

}  // namespace rhocop::python
