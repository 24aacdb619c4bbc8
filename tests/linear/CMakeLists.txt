# Linear function approximation: features, LSTD / TD / MC on a random walk,
# Mountain Car, and the linear_td agent (classes and C ABI).
rl_add_test(test_linear_features SOURCES features_test.cpp LIBRARIES rl::features)
rl_add_test(test_linear_value_estimation SOURCES random_walk.cpp value_estimation_test.cpp
            LIBRARIES rl::features)
rl_add_test(test_mountain_car SOURCES mountain_car_test.cpp LIBRARIES rl::mountain_car)
rl_add_test(test_linear_td SOURCES linear_td_test.cpp LIBRARIES rl::linear_td rl::mountain_car rl::test_support
            DEPENDS rl_linear_td rl_mountain_car)
