#pragma once
/// @file
/// The `rhocop-run/1` record of a mission (docs/run-record.md): writing it,
/// and checking one against the true map.

#include <string>
#include <string_view>
#include <vector>

#include "rhocop/mission/mission.hpp"
#include "rhocop/workspace/workspace_grid.hpp"

namespace rhocop {

/// The record as a `rhocop-run/1` JSON document.
[[nodiscard]] std::string run_record_to_json(const MissionRecord& record);

/// Every way the `rhocop-run/1` document `json` breaks the run format's
/// rules against the true map `truth`, one line each; empty when the record
/// is correct. The rules: states inside the map on free cells; steps that
/// are primitives of the motion model; no cell shared or swept by two
/// robots at a step; clusters, dropped and failed robots partitioning the
/// robots, with disjoint boxes their robots stay in; dormant, dropped and
/// failed robots still, dropped and failed only growing; robots entering
/// only cells known free before the horizon; known cells listed once, true
/// to the map and within sensor range; metrics equal to what the record
/// implies. A document that is not a record at all gives one line saying so.
[[nodiscard]] std::vector<std::string> validate_run_record(std::string_view json,
                                                           const WorkspaceGrid& truth);

}  // namespace rhocop
