#pragma once
/// @file
/// Mission configuration files: YAML (or JSON, which YAML reads) with the
/// keys of the run record's `config` object.
///
/// ```yaml
/// lmin: 2            # L_min
/// rho_cluster: 4     # rho
/// rho_active: 1.5    # rho of IV-A4
/// M: 5
/// weights: {U: 0.5, V: 0.1, C: 0.5}
/// kappa: 0.5
/// sensor: {range: 4, fov_deg: 90}
/// planner: bnb       # or z3
/// drop_robots: true
/// potential_field: true
/// guidance: frontier # or paper, shares
/// field_strength: 1.0
/// costs: {move: 0.2, rotate: 0.2, wait: 0.0}
/// solve_budget: 2000000
/// grow_boxes: false  # the paper's L_min boxes
/// ```
/// docs/cli.md lists every key.

#include <filesystem>
#include <string>
#include <string_view>

#include "rhocop/mission/mission.hpp"

namespace rhocop {

/// Applies the keys present in `text` to `params`, leaving the others as
/// they are. Throws ParseError naming the source, line and key for unknown
/// keys and bad values.
void apply_mission_config(std::string_view text, const std::string& source, MissionParams& params);

/// Reads a configuration file and applies it.
void load_mission_config(const std::filesystem::path& path, MissionParams& params);

}  // namespace rhocop
