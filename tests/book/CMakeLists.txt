# The pieces of S&B's figures beyond bandits and Taxi: the maximization-bias
# MDP, Double Q-learning's update, and `rlhost check` on the new library.
rl_add_test(test_book
  SOURCES double_q_test.cpp
  LIBRARIES rl_maximization_bias_core rl_td_core rl::test_support rl::conformance
  DEPENDS rl_maximization_bias rl_td)
