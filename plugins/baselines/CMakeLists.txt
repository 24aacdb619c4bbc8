rl_add_plugin(rl_baselines SOURCES random_agent.cpp constant_agent.cpp plugin.cpp)

# The parameter schemas (config.hpp, header-only), for the tests.
add_library(rl_baselines_config INTERFACE)
target_include_directories(rl_baselines_config INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_baselines_config INTERFACE rl::plugin_api)
add_library(rl::baselines ALIAS rl_baselines_config)
