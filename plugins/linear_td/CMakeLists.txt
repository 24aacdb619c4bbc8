# `linear_td`: semi-gradient SARSA / Q-learning and LSTD policy evaluation
# with linear features (rl::features) and the tabular agents' ε schedules
# (rl_tabular). The logic lives in a static library so tests use it directly;
# plugin.cpp is the thin export.
add_library(rl_linear_td_core STATIC
  config.cpp
  make_features.cpp
  semi_gradient_sarsa.cpp
  semi_gradient_q_learning.cpp
  linear_td_agent.cpp)
target_include_directories(rl_linear_td_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_linear_td_core PUBLIC rl::plugin_api rl::features rl_tabular)
add_library(rl::linear_td ALIAS rl_linear_td_core)

rl_add_plugin(rl_linear_td SOURCES plugin.cpp LIBRARIES rl_linear_td_core)
