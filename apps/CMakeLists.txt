find_package(CLI11 REQUIRED)

add_executable(rhocop_cli
  main.cpp
  info_command.cpp
  solve_command.cpp
  run_command.cpp
  bench_command.cpp
  render_command.cpp)
set_target_properties(rhocop_cli PROPERTIES OUTPUT_NAME rhocop UNITY_BUILD ${RHOCOP_UNITY_BUILD})
target_link_libraries(rhocop_cli PRIVATE rhocop::rhocop CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
rhocop_set_warnings(rhocop_cli)
target_compile_definitions(rhocop_cli PRIVATE
  RHOCOP_SOURCE_MAPS_DIR="${PROJECT_SOURCE_DIR}/data/maps"
  RHOCOP_INSTALLED_MAPS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rhocop/maps")

if(RHOCOP_INSTALL)
  install(TARGETS rhocop_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
