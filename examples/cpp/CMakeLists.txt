# rhocop's C++ examples, built against an installed rhocop as any project
# would be: cmake -S examples/cpp -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
# (ctest builds and runs them against a staged install: package.examples).
cmake_minimum_required(VERSION 3.25)
project(rhocop-examples LANGUAGES CXX)

find_package(rhocop 0.1 REQUIRED)
enable_testing()

foreach(example external_loop custom_planner occupancy_grid)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE rhocop::rhocop)
  add_test(NAME ${example} COMMAND ${example})
endforeach()
