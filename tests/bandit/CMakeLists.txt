# The bandit environment and the bandit agents: their C++ classes directly,
# the schemas, and `rlhost check` on both libraries.
rl_add_test(test_bandit
  SOURCES env_test.cpp agents_test.cpp schema_test.cpp check_test.cpp
  LIBRARIES rl_bandit_core rl_bandits_core rl::test_support rl::conformance
  DEPENDS rl_bandit rl_bandits)
