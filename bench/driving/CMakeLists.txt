# Environment steps per second of `driving` through the plugin ABI (issue 4).
# Its parameters come from the tests' rl::test::CParams (tests/driving), built
# on tests/support: without the tests there is no such benchmark.
if(NOT TARGET rl_test_support)
  message(STATUS "bench_driving: needs the tests (RL_BUILD_TESTS=ON) for tests/support")
  return()
endif()
add_executable(bench_driving bench_driving.cpp)
target_include_directories(bench_driving PRIVATE ${CMAKE_SOURCE_DIR}/tests/driving)
target_link_libraries(bench_driving PRIVATE rl::plugin_api rl::test_support benchmark::benchmark
                      ${CMAKE_DL_LIBS})
target_compile_definitions(bench_driving PRIVATE RL_PLUGIN_DIR="${RL_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_driving rl_driving)
