# Tests of the curling environment (issue 3).
find_package(Threads REQUIRED)
rl_add_test(test_curling_ice SOURCES ice_law_test.cpp LIBRARIES rl_curling_core)
rl_add_test(test_curling_physics SOURCES physics_test.cpp LIBRARIES rl_curling_core Threads::Threads)
rl_add_test(test_curling_scoring SOURCES scoring_test.cpp LIBRARIES rl_curling_core)
rl_add_test(test_curling_env SOURCES env_test.cpp LIBRARIES rl_curling_core rl::test_support
            DEPENDS rl_curling)
