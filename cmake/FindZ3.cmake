# FindZ3: the Z3 theorem prover's C and C++ API.
#
# Debian's libz3-dev ships a pkg-config file but no CMake package, so this
# module finds the header and library itself (using pkg-config's hints when
# they are there) and defines the imported target Z3::Z3, with Z3_VERSION.

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(PC_Z3 QUIET z3)
endif()

find_path(Z3_INCLUDE_DIR NAMES z3++.h HINTS ${PC_Z3_INCLUDE_DIRS})
find_library(Z3_LIBRARY NAMES z3 libz3 HINTS ${PC_Z3_LIBRARY_DIRS})

if(Z3_INCLUDE_DIR AND EXISTS "${Z3_INCLUDE_DIR}/z3_version.h")
  file(STRINGS "${Z3_INCLUDE_DIR}/z3_version.h" _z3_version_lines
       REGEX "#define Z3_(MAJOR|MINOR|BUILD)_(VERSION|NUMBER)")
  foreach(part MAJOR MINOR BUILD)
    string(REGEX MATCH "Z3_${part}_(VERSION|NUMBER)[ \t]+([0-9]+)" _match "${_z3_version_lines}")
    set(_z3_${part} "${CMAKE_MATCH_2}")
  endforeach()
  set(Z3_VERSION "${_z3_MAJOR}.${_z3_MINOR}.${_z3_BUILD}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Z3
  REQUIRED_VARS Z3_LIBRARY Z3_INCLUDE_DIR
  VERSION_VAR Z3_VERSION)

if(Z3_FOUND AND NOT TARGET Z3::Z3)
  add_library(Z3::Z3 UNKNOWN IMPORTED)
  set_target_properties(Z3::Z3 PROPERTIES
    IMPORTED_LOCATION "${Z3_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Z3_INCLUDE_DIR}")
endif()
mark_as_advanced(Z3_INCLUDE_DIR Z3_LIBRARY)
