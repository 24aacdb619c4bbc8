# rl::testing (rl/testing/*.hpp): Catch2 v2 helpers for scenario suites:
# one test case per scenario file, run_scenario with overrides, and the
# checks of `rlhost check` as sections. Installed with rl::host (host/package/).
find_package(Catch2 2 QUIET)
if(NOT Catch2_FOUND)
  message(STATUS "Catch2 2 not found: rl::testing is not built")
  return()
endif()
add_library(rl_testing STATIC src/scenarios.cpp src/conformance.cpp)
add_library(rl::testing ALIAS rl_testing)
target_include_directories(rl_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rl_testing PUBLIC rl_host rl_conformance Catch2::Catch2)
