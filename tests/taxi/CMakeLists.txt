# Taxi-v3: transitions against Gymnasium's, the initial distribution, the
# ANSI text, value iteration's exact optimum, and `rlhost check`.
rl_add_test(test_taxi
  SOURCES taxi_test.cpp
  LIBRARIES rl_taxi_core rl::test_support rl::conformance
  DEPENDS rl_taxi rl_dp)
