# The baseline agents (random, constant): their parameter schemas.
rl_add_test(test_baselines
  SOURCES schema_test.cpp
  LIBRARIES rl::baselines rl::test_support
  DEPENDS rl_baselines)
