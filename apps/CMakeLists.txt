find_package(CLI11 REQUIRED)

add_executable(rhocop_cli
  main.cpp
  info_command.cpp
  solve_command.cpp
  run_command.cpp)
set_target_properties(rhocop_cli PROPERTIES OUTPUT_NAME rhocop)
target_link_libraries(rhocop_cli PRIVATE rhocop::rhocop CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
rhocop_set_warnings(rhocop_cli)

if(RHOCOP_INSTALL)
  install(TARGETS rhocop_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
