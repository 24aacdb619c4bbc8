# The `driving` environment: lane keeping on a circular road.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(rl_driving_core STATIC driving_config.cpp driving_env.cpp driving_render.cpp)
target_include_directories(rl_driving_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_driving_core PUBLIC rl_vehicle rl::plugin_api PRIVATE PkgConfig::CAIRO)

rl_add_plugin(rl_driving SOURCES plugin.cpp LIBRARIES rl_driving_core)
