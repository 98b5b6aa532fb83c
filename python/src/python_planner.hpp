#pragma once
/// @file
/// A CoveragePlanner whose solve() is a Python object's: what makes a
/// planner written in Python usable wherever rhocop takes one.

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>

#include "rhocop/planning/coverage_planner.hpp"

namespace rhocop::python {

class PythonPlanner final : public CoveragePlanner {
 public:
  /// `planner` has a solve(problem, limits) method; `name` is what it is
  /// called in messages and records.
  PythonPlanner(std::string name, pybind11::object planner);
  /// Releases the Python object under the GIL (a mission ends without it).
  ~PythonPlanner() override;
  PythonPlanner(const PythonPlanner&) = delete;
  PythonPlanner& operator=(const PythonPlanner&) = delete;

  [[nodiscard]] std::string_view name() const noexcept override { return name_; }
  /// Calls the Python solve() under the GIL and checks its plan: an invalid
  /// plan comes back as status error with the first rule it breaks. A
  /// Python exception becomes an Error naming the planner.
  [[nodiscard]] PlanResult solve(const ClusterProblem& problem,
                                 const SolveLimits& limits) const override;

 private:
  std::string name_;
  pybind11::object planner_;
};

}  // namespace rhocop::python
