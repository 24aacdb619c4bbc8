# The k-armed bandit (S&B chapter 2): logic in a static library that the
# tests link, and a thin plugin that exports it.
add_library(rl_bandit_core STATIC config.cpp bandit_env.cpp)
target_include_directories(rl_bandit_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_bandit_core PUBLIC rl::plugin_api)

rl_add_plugin(rl_bandit SOURCES plugin.cpp LIBRARIES rl_bandit_core)
