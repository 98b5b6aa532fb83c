find_package(GTest REQUIRED)
include(GoogleTest)

set(RHOCOP_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

# The files that hold the suites run on several threads (threaded_suites
# below); ThreadSanitizer needs only these.
set(threaded_test_sources
  planning/test_planners.cpp
  global/test_global_planner.cpp
  global/test_planner_state.cpp
  mission/test_mission.cpp
  mission/test_team_mission.cpp
  mission/test_user_extensions.cpp
  mission/test_mission_quality.cpp
  experiments/test_bench.cpp)

# A test executable `name` of the files that follow, with the test data,
# helpers and libraries every test file may use.
function(rhocop_add_test_executable name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${RHOCOP_UNITY_BUILD})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/fuzz)
  target_compile_definitions(${name} PRIVATE
    RHOCOP_TEST_DATA_DIR="${RHOCOP_TEST_DATA_DIR}"
    RHOCOP_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE
    rhocop::rhocop nlohmann_json::nlohmann_json Cairo::Cairo PNG::PNG ZLIB::ZLIB GTest::gmock
    GTest::gtest GTest::gtest_main)
  rhocop_set_warnings(${name})
endfunction()

rhocop_add_test_executable(rhocop_tests
  core/test_types.cpp
  core/test_enum_names.cpp
  core/test_random.cpp
  core/test_file_io.cpp
  core/test_logging.cpp
  workspace/test_workspace_grid.cpp
  workspace/test_map_loaders.cpp
  workspace/test_grid_frame.cpp
  workspace/test_generators.cpp
  workspace/test_default_workspace.cpp
  motion/test_motion_model.cpp
  motion/test_starts.cpp
  sensing/test_range_finder.cpp
  views/test_local_view.cpp
  views/test_global_view.cpp
  views/test_occupancy_belief.cpp
  planning/test_cluster_problem.cpp
  planning/test_cluster_problem_json.cpp
  planning/test_independent_parts.cpp
  team/test_robot_team.cpp
  team/test_timed_plan.cpp
  global/test_clustering.cpp
  global/test_utility.cpp
  global/test_work_shares.cpp
  mission/test_recorder.cpp
  mission/test_async_mission.cpp
  mission/test_run_record.cpp
  mission/test_mission_config.cpp
  experiments/test_suites.cpp
  render/test_render.cpp
  test_fuzz_regressions.cpp
  ${threaded_test_sources})
# Labels pick subsets (ctest -L library: the library's own tests, about
# 30 s in Release); a per-test timeout of 300 s, over twice the slowest
# test under a sanitizer (115 s), stops a hang long before the preset's 600 s.
# The suites that run plans on several threads (missions, the global
# planner's parallel cluster solves, one planner shared by threads, the
# bench runner, restored planners on other thread counts) are labelled
# `library-threads` (one label: gtest_discover_tests flattens a list), which
# `ctest -L library` still selects, as a label is a regular expression; the
# tsan preset runs them from rhocop_thread_tests (below). A suite added
# here must have its file in threaded_test_sources, or TSan never runs it.
set(threaded_suites
  "Mission.*:*/Missions.*:*/MissionFailures.*:*/MissionQuality.*:TeamMission.*:GlobalPlanner.*:Planners.*:RunBench.*:PlannerState.*:UserExtensions.*")
gtest_discover_tests(rhocop_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${threaded_suites}"
  PROPERTIES LABELS library TIMEOUT 300)
gtest_discover_tests(rhocop_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${threaded_suites}"
  PROPERTIES LABELS library-threads TIMEOUT 300)
# Under ThreadSanitizer the threaded suites only, in an executable of
# their own files: the tsan preset builds it alone and selects `^threads$`,
# which spares CI minutes of compiling the other tests with the sanitizer.
if(RHOCOP_SANITIZE MATCHES "thread")
  rhocop_add_test_executable(rhocop_thread_tests ${threaded_test_sources})
  gtest_discover_tests(rhocop_thread_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${threaded_suites}"
    PROPERTIES LABELS threads TIMEOUT 300)
endif()

# The bad inputs of the public entry points (issue 13: a bad state once
# wrote out of bounds) under valgrind's memcheck as well as the sanitizers:
# any invalid read or write, or a leak, fails the test. Not in a sanitizer
# build, whose shadow memory valgrind cannot run.
find_program(RHOCOP_VALGRIND valgrind)
if(RHOCOP_VALGRIND AND NOT RHOCOP_SANITIZE)
  add_test(NAME memcheck.bad_inputs
    COMMAND ${RHOCOP_VALGRIND} --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite
      $<TARGET_FILE:rhocop_tests>
      --gtest_filter=GlobalPlanner.Refuses*:PlannerState.Refuses*:OccupancyBelief.Refuses*:ScanToObservations.*:MissionRecorder.*:FuzzRegressions.*)
  set_tests_properties(memcheck.bad_inputs PROPERTIES LABELS memcheck TIMEOUT 600)
endif()

if(RHOCOP_BUILD_APPS)
  add_executable(rhocop_cli_tests apps/test_cli.cpp)
  target_include_directories(rhocop_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(rhocop_cli_tests PRIVATE
    RHOCOP_TEST_DATA_DIR="${RHOCOP_TEST_DATA_DIR}"
    RHOCOP_CLI_PATH="$<TARGET_FILE:rhocop_cli>")
  target_link_libraries(rhocop_cli_tests PRIVATE
    rhocop::rhocop nlohmann_json::nlohmann_json Cairo::Cairo GTest::gmock GTest::gtest GTest::gtest_main)
  add_dependencies(rhocop_cli_tests rhocop_cli)
  rhocop_set_warnings(rhocop_cli_tests)
  gtest_discover_tests(rhocop_cli_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS cli TIMEOUT 300)

  # The independent referee of the records (tests/referee/check_team_run.py,
  # written from docs/run-record.md alone) and rhocop validate agree on
  # records the CLI writes and on copies of them tampered with.
  find_package(Python3 3.9 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME referee.agrees_with_validate
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/referee/test_check_team_run.py
        --rhocop $<TARGET_FILE:rhocop_cli> --data ${RHOCOP_TEST_DATA_DIR})
    set_tests_properties(referee.agrees_with_validate PROPERTIES
      LABELS cli TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()

# bench/judge.py's sign test, which says whether a planner change moved
# more missions than chance would.
find_package(Python3 3.9 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_tools.judge_sign_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_tools/test_judge.py)
  set_tests_properties(bench_tools.judge_sign_test PROPERTIES
    LABELS bench TIMEOUT 60 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

# The package as a consumer sees it: configure, build and run a small
# project that calls find_package(rhocop), once against an install into a
# staging prefix and once against the build tree's export (fmt's
# test/find-package-test is the model).
if(RHOCOP_INSTALL)
  set(staged_prefix ${CMAKE_CURRENT_BINARY_DIR}/staged-install)
  add_test(NAME package.stage_install
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${staged_prefix})
  set_tests_properties(package.stage_install PROPERTIES FIXTURES_SETUP staged_install
    LABELS package)

  # A small project of its own (the consumer, the examples), configured,
  # built and tested by ctest --build-and-test against an installed or
  # exported rhocop.
  function(rhocop_add_project_test name source)
    cmake_parse_arguments(arg "" "" "OPTIONS;TEST_COMMAND" ${ARGN})
    add_test(NAME package.${name}
      COMMAND ${CMAKE_CTEST_COMMAND}
        --build-and-test ${source} ${CMAKE_CURRENT_BINARY_DIR}/${name}
        --build-generator ${CMAKE_GENERATOR}
        --build-makeprogram ${CMAKE_MAKE_PROGRAM}
        --build-options
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
          ${arg_OPTIONS}
        --test-command ${arg_TEST_COMMAND})
    set_tests_properties(package.${name} PROPERTIES LABELS package)
  endfunction()
  function(rhocop_add_consumer_test name search_option expected_dir)
    rhocop_add_project_test(${name} ${CMAKE_CURRENT_SOURCE_DIR}/find-package-test
      OPTIONS ${search_option} -DEXPECTED_VERSION=${PROJECT_VERSION}
        -DEXPECTED_DIR=${expected_dir}
      TEST_COMMAND consumer ${PROJECT_VERSION})
  endfunction()
  rhocop_add_consumer_test(installed_consumer -DCMAKE_PREFIX_PATH=${staged_prefix}
    ${staged_prefix})
  set_tests_properties(package.installed_consumer PROPERTIES FIXTURES_REQUIRED staged_install)
  rhocop_add_consumer_test(build_tree_consumer -Drhocop_DIR=${PROJECT_BINARY_DIR}
    ${PROJECT_BINARY_DIR})

  # examples/cpp, built against the staged install and run (ctest there).
  rhocop_add_project_test(examples ${PROJECT_SOURCE_DIR}/examples/cpp
    OPTIONS -DCMAKE_PREFIX_PATH=${staged_prefix}
    TEST_COMMAND ${CMAKE_CTEST_COMMAND} --output-on-failure)
  set_tests_properties(package.examples PROPERTIES
    FIXTURES_REQUIRED staged_install LABELS package TIMEOUT 600)

  # The library built shared (BUILD_SHARED_LIBS; unoptimised, to build
  # quickly) and installed on its own, then the consumer against it: its
  # interface must not need the private dependencies' packages.
  set(shared_prefix ${CMAKE_CURRENT_BINARY_DIR}/staged-shared-install)
  add_test(NAME package.shared_library_install
    COMMAND sh -c "set -e; \
      '${CMAKE_COMMAND}' -S '${PROJECT_SOURCE_DIR}' -B '${CMAKE_CURRENT_BINARY_DIR}/shared-build' \
        -G '${CMAKE_GENERATOR}' -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 -DBUILD_SHARED_LIBS=ON \
        -DCMAKE_CXX_COMPILER='${CMAKE_CXX_COMPILER}' -DRHOCOP_INSTALL=ON \
        -DRHOCOP_BUILD_APPS=OFF -DRHOCOP_BUILD_TESTS=OFF -DRHOCOP_BUILD_BENCHMARKS=OFF \
        -DRHOCOP_BUILD_PYTHON=OFF >/dev/null; \
      '${CMAKE_COMMAND}' --build '${CMAKE_CURRENT_BINARY_DIR}/shared-build' >/dev/null; \
      '${CMAKE_COMMAND}' --install '${CMAKE_CURRENT_BINARY_DIR}/shared-build' \
        --prefix '${shared_prefix}' >/dev/null; \
      test -e '${shared_prefix}/${CMAKE_INSTALL_LIBDIR}/librhocop.so'")
  set_tests_properties(package.shared_library_install PROPERTIES
    FIXTURES_SETUP shared_install LABELS package TIMEOUT 1200)
  rhocop_add_consumer_test(shared_library_consumer -DCMAKE_PREFIX_PATH=${shared_prefix}
    ${shared_prefix})
  set_tests_properties(package.shared_library_consumer PROPERTIES
    FIXTURES_REQUIRED shared_install
    ENVIRONMENT "LD_LIBRARY_PATH=${shared_prefix}/${CMAKE_INSTALL_LIBDIR}")

  # The same consumer built by pkg-config alone, against the staged install.
  find_program(PKG_CONFIG_EXECUTABLE pkg-config)
  if(PKG_CONFIG_EXECUTABLE)
    if(BUILD_SHARED_LIBS)
      set(pc_static "")
    else()
      set(pc_static "--static")
    endif()
    add_test(NAME package.pkg_config_consumer
      COMMAND sh -c "set -e; export PKG_CONFIG_PATH='${staged_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig'; \
        flags=$(${PKG_CONFIG_EXECUTABLE} --define-prefix --cflags --libs ${pc_static} rhocop); \
        '${CMAKE_CXX_COMPILER}' '${CMAKE_CURRENT_SOURCE_DIR}/find-package-test/main.cpp' $flags \
          -o '${CMAKE_CURRENT_BINARY_DIR}/pkg-config-consumer'; \
        LD_LIBRARY_PATH='${staged_prefix}/${CMAKE_INSTALL_LIBDIR}' \
          '${CMAKE_CURRENT_BINARY_DIR}/pkg-config-consumer' ${PROJECT_VERSION}")
    set_tests_properties(package.pkg_config_consumer PROPERTIES
      FIXTURES_REQUIRED staged_install LABELS package TIMEOUT 300)
  endif()

  # The Python module as a user has it: pytest imports the installed copy.
  if(TARGET rhocop_python)
    add_test(NAME python.pytest
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
        ${PROJECT_SOURCE_DIR}/python/tests)
    set_tests_properties(python.pytest PROPERTIES
      FIXTURES_REQUIRED staged_install
      LABELS python
      TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${staged_prefix}/${RHOCOP_PYTHON_INSTALL_DIR};RHOCOP_DATA_DIR=${PROJECT_SOURCE_DIR}/data;RHOCOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
