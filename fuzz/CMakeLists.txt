# libFuzzer targets, one per parser (scripts/fuzz.sh runs them). They need
# clang and a library built with -fsanitize=fuzzer-no-link: the `fuzz`
# preset sets both.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RHOCOP_BUILD_FUZZERS needs clang (cmake --preset fuzz)")
endif()

foreach(parser movingai_map ros_yaml pgm starts cluster_problem run_record replay mission_config)
  add_executable(${parser}_fuzzer ${parser}_fuzzer.cpp)
  target_link_libraries(${parser}_fuzzer PRIVATE rhocop::rhocop)
  target_compile_options(${parser}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${parser}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
