cmake_minimum_required(VERSION 3.25)

# The version is written here and nowhere else: rhocop::version(), the CLI's
# --version, the package version file and the run records all derive from it.
project(rhocop
  VERSION 0.1.0
  DESCRIPTION "Receding horizon multi-robot coverage (RHOCOP, Das and Saha)"
  LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Tests, benchmarks, the CLI and install rules are on by default only when
# rhocop is the top-level project, so that add_subdirectory() stays quiet.
if(PROJECT_IS_TOP_LEVEL)
  set(rhocop_is_top ON)
else()
  set(rhocop_is_top OFF)
endif()
option(RHOCOP_BUILD_APPS "Build the rhocop command-line tool" ${rhocop_is_top})
option(RHOCOP_BUILD_TESTS "Build the test suite" ${rhocop_is_top})
option(RHOCOP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${rhocop_is_top})
option(RHOCOP_INSTALL "Generate install rules and the CMake package" ${rhocop_is_top})
option(RHOCOP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(RHOCOP_BUILD_PYTHON "Build the rhocop Python module (pybind11; docs/python.md)" OFF)
option(RHOCOP_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
option(RHOCOP_UNITY_BUILD
  "Compile the test programs and the CLI a batch of files at a time (a third less compile time under the sanitizers)"
  ON)
option(RHOCOP_STD_THREADS
  "Solve clusters on std::threads rather than TBB (for ThreadSanitizer: Debian's TBB is not instrumented)"
  OFF)
set(RHOCOP_SANITIZE "" CACHE STRING
  "Sanitizers for everything built here, e.g. address,undefined or thread")

if(RHOCOP_SANITIZE)
  add_compile_options(-fsanitize=${RHOCOP_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${RHOCOP_SANITIZE})
endif()

# Public dependency: Eigen appears in <rhocop/core/types.hpp>.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Private dependencies: used only inside src/.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(Z3 4.8 REQUIRED)
find_package(TBB REQUIRED)
find_package(Cairo REQUIRED)
find_package(PNG REQUIRED)
# Public: a host hands rhocop its own spdlog logger (rhocop/core/logging.hpp).
find_package(spdlog REQUIRED)

add_library(rhocop
  src/core/error.cpp
  src/core/version.cpp
  src/core/file_io.cpp
  src/core/logging.cpp
  src/core/strict_json.cpp
  src/workspace/workspace_grid.cpp
  src/workspace/grid_frame.cpp
  src/workspace/occupancy_grid.cpp
  src/workspace/movingai_loader.cpp
  src/workspace/ros_map_loader.cpp
  src/workspace/workspace_loader.cpp
  src/workspace/generators.cpp
  src/workspace/default_workspace.cpp
  src/motion/motion_model.cpp
  src/motion/starts.cpp
  src/sensing/range_finder.cpp
  src/views/local_view.cpp
  src/views/global_view.cpp
  src/views/occupancy_belief.cpp
  src/planning/cluster_problem.cpp
  src/planning/cluster_problem_json.cpp
  src/planning/coverage_planner.cpp
  src/planning/independent_parts.cpp
  src/team/robot_team.cpp
  src/team/timed_plan.cpp
  src/planning/state_space.cpp
  src/planning/bnb_planner.cpp
  src/planning/z3_planner.cpp
  src/global/clustering.cpp
  src/global/utility.cpp
  src/global/guidance.cpp
  src/global/work_shares.cpp
  src/global/global_planner.cpp
  src/global/horizon_problems.cpp
  src/global/livelock.cpp
  src/global/plan_shaping.cpp
  src/global/robot_roles.cpp
  src/global/work_in_reach.cpp
  src/global/nearest_robots.cpp
  src/mission/async_schedule.cpp
  src/mission/mission.cpp
  src/mission/recorder.cpp
  src/mission/run_record.cpp
  src/mission/run_record_check.cpp
  src/mission/mission_config.cpp
  src/experiments/suites.cpp
  src/experiments/peer_reference.cpp
  src/experiments/bench_runner.cpp
  src/experiments/bench_report.cpp
  src/render/replay.cpp
  src/render/render.cpp
  src/render/replay_html.cpp)
add_library(rhocop::rhocop ALIAS rhocop)

target_compile_features(rhocop PUBLIC cxx_std_20)
set_target_properties(rhocop PROPERTIES
  CXX_EXTENSIONS OFF
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(rhocop PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rhocop PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rhocop
  PUBLIC Eigen3::Eigen spdlog::spdlog
  PRIVATE fmt::fmt yaml-cpp nlohmann_json::nlohmann_json Z3::Z3 TBB::tbb Cairo::Cairo PNG::PNG)
# For every file alike: SolvePool (src/global/solve_pool.hpp) is a class
# of one shape in each file that includes it.
target_compile_definitions(rhocop PRIVATE "RHOCOP_STD_THREADS=$<BOOL:${RHOCOP_STD_THREADS}>")
set_source_files_properties(src/core/version.cpp PROPERTIES
  COMPILE_DEFINITIONS "RHOCOP_VERSION_STRING=\"${PROJECT_VERSION}\"")

include(cmake/rhocopWarnings.cmake)
rhocop_set_warnings(rhocop)

if(RHOCOP_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(RHOCOP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RHOCOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RHOCOP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(RHOCOP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(RHOCOP_INSTALL)
  set(rhocop_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/rhocop)
  install(TARGETS rhocop EXPORT rhocopTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/rhocop DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT rhocopTargets NAMESPACE rhocop:: DESTINATION ${rhocop_cmake_dir})
  configure_package_config_file(cmake/rhocopConfig.cmake.in
    ${PROJECT_BINARY_DIR}/rhocopConfig.cmake
    INSTALL_DESTINATION ${rhocop_cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/rhocopConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES
    ${PROJECT_BINARY_DIR}/rhocopConfig.cmake
    ${PROJECT_BINARY_DIR}/rhocopConfigVersion.cmake
    cmake/FindZ3.cmake
    cmake/FindCairo.cmake
    DESTINATION ${rhocop_cmake_dir})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
  # pkg-config, for build systems other than CMake. The prefix is the one
  # configured: install with --prefix into that prefix, or set
  # PKG_CONFIG_PATH and pass --define-prefix.
  configure_file(cmake/rhocop.pc.in ${PROJECT_BINARY_DIR}/rhocop.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/rhocop.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  # The cluster problems `rhocop solve` reads, and the examples.
  install(DIRECTORY data/problems/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rhocop/problems)
  install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
  # The maps `rhocop bench` runs on (data/maps/SOURCES.md says where they come from).
  install(DIRECTORY data/maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rhocop/maps)
  # A build-tree package: find_package(rhocop) with rhocop_DIR=<build dir>.
  export(EXPORT rhocopTargets NAMESPACE rhocop::
    FILE ${PROJECT_BINARY_DIR}/rhocopTargets.cmake)
  configure_file(cmake/FindZ3.cmake ${PROJECT_BINARY_DIR}/FindZ3.cmake COPYONLY)
  configure_file(cmake/FindCairo.cmake ${PROJECT_BINARY_DIR}/FindCairo.cmake COPYONLY)
endif()
