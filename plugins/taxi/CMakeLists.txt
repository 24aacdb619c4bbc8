# Gymnasium's Taxi-v3: logic in a static library that the tests link, and a
# thin plugin that exports it.
add_library(rl_taxi_core STATIC dynamics.cpp render.cpp taxi_env.cpp)
target_include_directories(rl_taxi_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_taxi_core PUBLIC rl::plugin_api)

rl_add_plugin(rl_taxi SOURCES plugin.cpp LIBRARIES rl_taxi_core)
