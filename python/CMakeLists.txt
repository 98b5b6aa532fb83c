# The `rhocop` Python module (pybind11, Debian's pybind11-dev): docs/python.md.
# The interpreter is the one FindPython3 finds; the release preset names
# Debian's /usr/bin/python3, whose numpy and pytest the test command installs.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)

pybind11_add_module(rhocop_python
  src/module.cpp
  src/convert.cpp
  src/workspace_bindings.cpp
  src/mission_bindings.cpp
  src/step_bindings.cpp
  src/planner_bindings.cpp)
set_target_properties(rhocop_python PROPERTIES OUTPUT_NAME rhocop)
target_link_libraries(rhocop_python PRIVATE rhocop::rhocop fmt::fmt nlohmann_json::nlohmann_json)
rhocop_set_warnings(rhocop_python)

# Where `cmake --install` puts the module, relative to the prefix: the
# interpreter's own layout (lib/python3.11/site-packages), which PYTHONPATH
# or a .pth file points at for a prefix the interpreter does not search.
set(RHOCOP_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "Where the rhocop Python module is installed, relative to the prefix")
if(RHOCOP_INSTALL)
  install(TARGETS rhocop_python LIBRARY DESTINATION ${RHOCOP_PYTHON_INSTALL_DIR})
endif()
