# Bandit agents (S&B chapter 2): epsilon_greedy, ucb, gradient_bandit,
# thompson. The algorithms live in rl_bandits_core so tests can use them.
add_library(rl_bandits_core STATIC bandit_agent.cpp epsilon_greedy.cpp ucb.cpp gradient_bandit.cpp
            thompson.cpp)
target_include_directories(rl_bandits_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_bandits_core PUBLIC rl::plugin_api)

rl_add_plugin(rl_bandits SOURCES plugin.cpp LIBRARIES rl_bandits_core)
