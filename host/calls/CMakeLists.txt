# rl/host/calls.hpp, header-only: typed extension lookup and the two-call
# protocol, shared by the host's libraries and the sandboxed worker (which
# links nothing else of the host).
add_library(rl_host_calls INTERFACE)
add_library(rl::host_calls ALIAS rl_host_calls)
target_include_directories(rl_host_calls INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rl_host_calls INTERFACE rl::plugin_api)
