# The curling environment. The logic is the static library
# rl_curling_core (used by tests and the benchmark); plugin.cpp exports it.
find_package(box2d REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(rl_curling_core STATIC
  ice_law.cpp physics.cpp box2d_physics.cpp ode_physics.cpp make_physics.cpp
  scoring.cpp render_png.cpp curling_env.cpp)
target_include_directories(rl_curling_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_curling_core PUBLIC rl::plugin_api box2d::box2d PkgConfig::ODE
                      PkgConfig::CAIRO)

rl_add_plugin(rl_curling SOURCES plugin.cpp LIBRARIES rl_curling_core)
