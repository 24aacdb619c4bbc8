# Installing the build into a temporary prefix and using it from outside the
# tree: plugins built against the installed SDK (the README's CMake snippet
# and pkg-config command), installed scenarios run by name, and a Catch2 suite
# on find_package(rlhost) and rl::testing (tests/install/suite).
add_test(NAME install_out_of_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")

# The lookup behind `rlhost run NAME`, on a folder of its own.
rl_add_test(test_scenario_lookup
  SOURCES scenario_lookup_test.cpp ${PROJECT_SOURCE_DIR}/host/cli/scenario_lookup.cpp
  LIBRARIES rl_host_internal)
target_include_directories(test_scenario_lookup PRIVATE ${PROJECT_SOURCE_DIR}/host/cli)
target_compile_definitions(test_scenario_lookup PRIVATE RL_SCENARIO_DIR_FROM_BIN="unused")
