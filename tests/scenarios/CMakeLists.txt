# Every scenario under scenarios/ (but scenarios/full/) is one Catch2 test
# case that runs it in-process and checks its [expect] table (rl::testing).
rl_add_test(test_scenarios SOURCES scenarios_test.cpp LIBRARIES rl::testing)
# The scenarios load every plugin by id: build them all first.
get_property(rl_all_plugins GLOBAL PROPERTY RL_PLUGINS)
add_dependencies(test_scenarios ${rl_all_plugins})
