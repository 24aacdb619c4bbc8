# Round trip and isolated Q-learning steps/s, against in-process loading.
add_executable(bench_isolation bench_isolation.cpp bench_host_run.cpp)
target_link_libraries(bench_isolation PRIVATE rl::isolation rl_grade rl::test_support benchmark::benchmark ${CMAKE_DL_LIBS})
target_include_directories(bench_isolation PRIVATE ${CMAKE_SOURCE_DIR}/tests/isolation)
target_compile_definitions(bench_isolation PRIVATE
  RL_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins" RL_BUILD_DIR="${CMAKE_BINARY_DIR}"
  RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RL_PLUGIN_DIR="${RL_PLUGIN_OUTPUT_DIR}")
if(TARGET iso_good)
  add_dependencies(bench_isolation iso_good rlworker)
endif()
foreach(p rl_gridworld rl_td)
  if(TARGET ${p})
    add_dependencies(bench_isolation ${p})
  endif()
endforeach()
