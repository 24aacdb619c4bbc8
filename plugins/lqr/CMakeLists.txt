# The `lqr` baseline agent for the `driving` environment.
add_library(rl_lqr_core STATIC riccati.cpp lqr_controller.cpp lqr_agent.cpp)
target_include_directories(rl_lqr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_lqr_core PUBLIC rl_vehicle rl::plugin_api)

rl_add_plugin(rl_lqr SOURCES plugin.cpp LIBRARIES rl_lqr_core)
