# CartPole, REINFORCE and actor-critic: unit tests of the pieces and small
# learning runs over the env and agent classes directly.
rl_add_test(test_cartpole SOURCES cartpole_test.cpp
  LIBRARIES rl::cartpole rl::test_support DEPENDS rl_cartpole)
rl_add_test(test_pg_policy SOURCES stochastic_policy_test.cpp LIBRARIES rl::pg_common)
rl_add_test(test_reinforce SOURCES reinforce_test.cpp
  LIBRARIES rl::reinforce rl::cartpole rl::test_support DEPENDS rl_reinforce)
rl_add_test(test_pg_critic SOURCES critic_test.cpp LIBRARIES rl::actor_critic)
rl_add_test(test_actor_critic SOURCES actor_critic_test.cpp actor_critic_options_test.cpp
  LIBRARIES rl::actor_critic rl::cartpole rl::test_support DEPENDS rl_actor_critic)
# The determinism tests again with rl::nn's generic kernels (the build for CPUs
# without AVX2), which round differently from the dispatched ones.
add_test(NAME "actor_critic determinism, generic kernels"
  COMMAND test_actor_critic "[determinism]" WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("actor_critic determinism, generic kernels" PROPERTIES
  ENVIRONMENT RL_NN_KERNELS=generic)
