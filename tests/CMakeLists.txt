# Catch2 v2 (Debian's catch2 package). Every subfolder with a CMakeLists.txt
# adds its own tests with rl_add_test().
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(rl_catch_main STATIC catch_main.cpp)
target_link_libraries(rl_catch_main PUBLIC Catch2::Catch2)
target_compile_definitions(rl_catch_main PUBLIC
  RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RL_BUILD_DIR="${CMAKE_BINARY_DIR}"
  RL_PLUGIN_DIR="${RL_PLUGIN_OUTPUT_DIR}"
  RL_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
  RL_HOST_EXE="${CMAKE_BINARY_DIR}/bin/rlhost")

# rl_add_test(NAME SOURCES ... [LIBRARIES ...] [DEPENDS target ...])
function(rl_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE rl_catch_main ${ARG_LIBRARIES})
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  # --warn NoTests: a name the discovery mangles (a ";" cuts it) then fails
  # instead of passing with no test run.
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} EXTRA_ARGS --warn NoTests)
endfunction()

# rl_add_test_plugin(NAME SOURCES ...): a plugin built only for the tests,
# into build/test_plugins/ (kept off the default plugin path).
function(rl_add_test_plugin name)
  rl_add_plugin(${name} ${ARGN} NO_INSTALL)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
endfunction()

# tests/support: what the tests share, built on the host library
# (#include <support/...>).
add_library(rl_test_support STATIC
  support/checkpoint.cpp support/episodes.cpp support/param_builder.cpp support/plugins.cpp
  support/play.cpp support/test_host.cpp)
add_library(rl::test_support ALIAS rl_test_support)
target_include_directories(rl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_test_support PUBLIC rl::host)
target_compile_definitions(rl_test_support PRIVATE RL_PLUGIN_DIR="${RL_PLUGIN_OUTPUT_DIR}")

file(GLOB rl_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT rl_test_dirs)
rl_filter_dirs(rl_test_dirs)
foreach(dir ${rl_test_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
