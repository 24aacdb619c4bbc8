# The one-step actor-critic agent (stochastic/deterministic × V/Q). Uses the
# stochastic policy and value function of rl::pg (plugins/lib_pg).
add_library(rl_actor_critic_core STATIC
  actor_critic.cpp stochastic_v.cpp stochastic_q.cpp deterministic_q.cpp
  q_function.cpp deterministic_policy.cpp)
target_include_directories(rl_actor_critic_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_actor_critic_core PUBLIC rl::pg)
add_library(rl::actor_critic ALIAS rl_actor_critic_core)

rl_add_plugin(rl_actor_critic SOURCES plugin.cpp LIBRARIES rl_actor_critic_core)
