# Q-learning on FrozenLake 8x8: through the plugins (host runner, C ABI)
# against the same algorithm as one monolithic loop.
add_executable(bench_qlearning qlearning_bench.cpp)
target_link_libraries(bench_qlearning PRIVATE rl::host rl_gridworld_core benchmark::benchmark)
target_compile_definitions(bench_qlearning PRIVATE RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RL_PLUGIN_DIR="${RL_PLUGIN_OUTPUT_DIR}"
                           RL_BUILD_DIR="${CMAKE_BINARY_DIR}"
                           RL_HOST_EXE="${CMAKE_BINARY_DIR}/bin/rlhost")
add_dependencies(bench_qlearning rl_gridworld rl_td rlhost)
