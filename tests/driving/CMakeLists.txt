# Tests of the vehicle model, the `driving` environment and the `lqr` agent (issue 4).
rl_add_test(test_driving_model SOURCES fiala_test.cpp steady_state_test.cpp cartesian_test.cpp
            LIBRARIES rl_vehicle)
rl_add_test(test_driving_env SOURCES driving_env_test.cpp LIBRARIES rl_driving_core rl::test_support)
rl_add_test(test_lqr SOURCES riccati_test.cpp lqr_test.cpp
            LIBRARIES rl_lqr_core rl_driving_core rl::test_support)
rl_add_test(test_driving_abi SOURCES abi_test.cpp LIBRARIES rl::test_support
            DEPENDS rl_driving rl_lqr)
rl_add_test(test_driving_schema SOURCES schema_test.cpp
            LIBRARIES rl_driving_core rl_lqr_core rl::test_support DEPENDS rl_driving rl_lqr)
