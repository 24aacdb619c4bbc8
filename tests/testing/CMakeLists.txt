# rl::testing (host/testing/): run_scenario, and the conformance report run
# in a child process as `rlhost check` runs it. Its scenario registration is
# what tests/scenarios uses; tests/install uses all of it from outside the tree.
if(NOT TARGET rl_testing OR NOT TARGET rl_check_crash_step OR NOT TARGET rl_gridworld OR NOT TARGET rl_dp)
  message(STATUS "tests/testing needs rl::testing and tests/check's, gridworld and dp plugins: skipped")
  return()
endif()
rl_add_test(test_testing SOURCES testing_test.cpp LIBRARIES rl::testing
            DEPENDS rl_gridworld rl_dp rl_check_bad_model rl_check_crash_step rl_check_hang_reset)
