# Installing the build into a temporary prefix and using it from outside the
# tree: plugins built against the installed SDK (the README's CMake snippet
# and pkg-config command), installed scenarios run by name, and a Catch2 suite
# on find_package(rlhost) and rl::testing (tests/install/suite).
add_test(NAME install_out_of_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
