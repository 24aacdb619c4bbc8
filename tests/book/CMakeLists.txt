# The pieces of S&B's figures beyond bandits and Taxi: the maximization-bias
# MDP, Double Q-learning's and Dyna-Q's updates, and `rlhost check` on the
# maximization-bias library.
rl_add_test(test_book
  SOURCES agents_test.cpp
  LIBRARIES rl_maximization_bias_core rl_td_core rl_dyna_core rl::test_support rl::conformance
  DEPENDS rl_maximization_bias rl_td rl_dyna)
