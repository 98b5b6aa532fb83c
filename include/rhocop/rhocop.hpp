#pragma once
/// @file
/// The umbrella header: everything in rhocop's public API.

#include "rhocop/core/error.hpp"
#include "rhocop/core/file_io.hpp"
#include "rhocop/core/limits.hpp"
#include "rhocop/core/random.hpp"
#include "rhocop/core/types.hpp"
#include "rhocop/core/version.hpp"
#include "rhocop/motion/motion_model.hpp"
#include "rhocop/motion/starts.hpp"
#include "rhocop/sensing/range_finder.hpp"
#include "rhocop/views/cell_knowledge.hpp"
#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"
#include "rhocop/workspace/default_workspace.hpp"
#include "rhocop/workspace/generators.hpp"
#include "rhocop/workspace/map_loaders.hpp"
#include "rhocop/workspace/workspace_grid.hpp"
