# The grid world: its C++ classes directly, and the plugin through the C ABI.
rl_add_test(test_gridworld
  SOURCES semantics_test.cpp presets_test.cpp model_test.cpp errors_test.cpp
          determinism_test.cpp c_abi_test.cpp
  LIBRARIES rl_gridworld_core rl::test_support
  DEPENDS rl_gridworld)
