# Tests of the tabular agents: DP against closed forms and linear solves,
# MC and TD control learning small MDPs, checkpoints, determinism, errors,
# and the plugins through the C ABI (dlopen).
rl_add_test(test_tabular
  SOURCES
    support.cpp
    helpers_test.cpp
    dp_test.cpp
    td_update_test.cpp
    control_learning_test.cpp
    control_state_test.cpp
    abi_test.cpp
  LIBRARIES rl_dp_core rl_td_core rl_monte_carlo_core rl::test_support
  DEPENDS rl_dp rl_td rl_monte_carlo)
