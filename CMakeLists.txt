cmake_minimum_required(VERSION 3.25)
project(rlhost VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RL_WERROR "Treat warnings as errors" ON)
option(RL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RL_BUILD_BENCH "Build the benchmarks" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(RL_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)

# Warnings for everything built here; -Werror unless RL_WERROR=OFF.
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict warnings inside std::string concatenation
# (GCC bug 105651); they are not about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(RL_WERROR)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(RlPlugin)

# RL_ONLY: a regular expression; when set, only the plugin, test and bench
# folders whose names match it are configured (for working on one part while
# others are being edited). Folders named lib_* always match.
set(RL_ONLY "" CACHE STRING "Configure only plugins/tests/bench folders matching this regex")
macro(rl_filter_dirs var)
  if(RL_ONLY)
    set(_kept)
    foreach(_d ${${var}})
      get_filename_component(_b ${_d} NAME)
      if(_b MATCHES "${RL_ONLY}" OR _b MATCHES "^lib_")
        list(APPEND _kept ${_d})
      endif()
    endforeach()
    set(${var} ${_kept})
  endif()
endmacro()

add_subdirectory(plugin_api)
add_subdirectory(host)
add_subdirectory(plugins)
if(RL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The Python package rlhost (skipped when pybind11 or Python's headers are missing).
add_subdirectory(python)
