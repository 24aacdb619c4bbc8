# rl::pg — the policy-gradient pieces shared by reinforce and actor_critic: a
# stochastic policy (softmax or Gaussian), a learned state value, the step
# rule (Adam or SGD), the network shapes and the parameters both agents share
# (PolicyGradientParams and their schema rows).
# A static library, never part of the ABI.
add_library(rl_pg STATIC
  src/config.cpp
  src/optimizer.cpp
  src/stochastic_policy.cpp
  src/value_function.cpp)
add_library(rl::pg ALIAS rl_pg)
target_include_directories(rl_pg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rl_pg PUBLIC rl::nn rl::plugin_api)
