rl_add_test(test_td3
  SOURCES pendulum_test.cpp td3_test.cpp td3_learning_test.cpp schema_test.cpp
          pendulum_schema_test.cpp
  LIBRARIES rl::td3 rl::pendulum rl::test_support
  DEPENDS rl_td3 rl_pendulum)
rl_add_test(test_td3_plugins
  SOURCES plugin_abi_test.cpp
  LIBRARIES rl::test_support
  DEPENDS rl_td3 rl_pendulum)
