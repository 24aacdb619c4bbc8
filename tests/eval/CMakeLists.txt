# Periodic evaluation ([eval] every_steps / every_episodes, keep), saved
# agents (agent.state) and rlhost eval, through the rlhost executable.
find_package(nlohmann_json 3 REQUIRED)
rl_add_test_plugin(rl_test_tie_breaker SOURCES plugins/tie_breaker.cpp)
rl_add_test(test_eval SOURCES eval_test.cpp ../host/run_helpers.cpp
  LIBRARIES nlohmann_json::nlohmann_json
  DEPENDS rlhost rl_gridworld rl_td rl_td3 rl_pendulum rl_baselines rl_test_tie_breaker)
target_include_directories(test_eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../host)
