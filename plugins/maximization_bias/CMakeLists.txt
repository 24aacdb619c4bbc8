# The maximization-bias MDP of S&B example 6.7 (figure 6.5).
add_library(rl_maximization_bias_core STATIC maximization_bias.cpp)
target_include_directories(rl_maximization_bias_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_maximization_bias_core PUBLIC rl::plugin_api)

rl_add_plugin(rl_maximization_bias SOURCES plugin.cpp LIBRARIES rl_maximization_bias_core)
