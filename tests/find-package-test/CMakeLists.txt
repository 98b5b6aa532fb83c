cmake_minimum_required(VERSION 3.25)
project(rhocop-consumer LANGUAGES CXX)

find_package(rhocop ${EXPECTED_VERSION} EXACT REQUIRED)
string(FIND "${rhocop_DIR}" "${EXPECTED_DIR}" where)
if(NOT where EQUAL 0)
  message(FATAL_ERROR "found rhocop at ${rhocop_DIR}, not under ${EXPECTED_DIR}")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rhocop::rhocop)
