# A Catch2 suite built outside the rlhost tree on the installed runner
# (find_package(rlhost)): scenario files as test cases, run_scenario with
# overrides, and the conformance checks of an installed plugin.
cmake_minimum_required(VERSION 3.25)
project(scenario_suite LANGUAGES CXX)

find_package(rlhost 0.1 REQUIRED COMPONENTS testing)

add_executable(scenario_suite suite.cpp)
target_link_libraries(scenario_suite PRIVATE rl::testing)
# SCENARIOS: the folder of scenario files this suite runs, one test case each.
set(SCENARIOS "" CACHE PATH "Folder of the scenarios to register")
target_compile_definitions(scenario_suite PRIVATE
  SCENARIOS="${SCENARIOS}"
  INSTALLED_SCENARIOS="${RLHOST_SCENARIO_DIR}")
