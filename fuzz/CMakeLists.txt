# libFuzzer targets, one per parser (scripts/fuzz.sh runs them), each
# fuzzer.cpp feeding its inputs to exercise_TARGET of exercises.hpp. They need
# clang and a library built with -fsanitize=fuzzer-no-link: the `fuzz`
# preset sets both.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RHOCOP_BUILD_FUZZERS needs clang (cmake --preset fuzz)")
endif()

foreach(parser movingai_map ros_yaml map_image starts cluster_problem run_record replay mission_config plan_inputs team_file)
  add_executable(${parser}_fuzzer fuzzer.cpp)
  target_compile_definitions(${parser}_fuzzer PRIVATE RHOCOP_FUZZ_EXERCISE=exercise_${parser})
  target_link_libraries(${parser}_fuzzer PRIVATE rhocop::rhocop)
  target_compile_options(${parser}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${parser}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
