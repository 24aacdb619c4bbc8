# REINFORCE. The algorithm lives in a static library so tests use it directly;
# plugin.cpp is the thin export. The policy and value networks are rl::pg's
# (plugins/lib_pg), shared with actor_critic.
add_library(rl_reinforce_core STATIC reinforce.cpp)
target_include_directories(rl_reinforce_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_reinforce_core PUBLIC rl::pg)
add_library(rl::reinforce ALIAS rl_reinforce_core)

rl_add_plugin(rl_reinforce SOURCES plugin.cpp LIBRARIES rl_reinforce_core)
