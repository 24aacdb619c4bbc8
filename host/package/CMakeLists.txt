# What `cmake --install` adds beside the programs and plugins:
#   - the host as a library: find_package(rlhost) gives rl::host (load
#     plugins, run scenarios, read their figures and expectations),
#     rl::conformance (the checks of rlhost check) and, where Catch2 v2 is
#     found, rl::testing (Catch2 helpers for scenario suites);
#   - the scenarios, in PREFIX/share/rlhost/scenarios (rlhost run NAME);
#   - the README and docs, in PREFIX/share/rlhost/doc.
include(CMakePackageConfigHelpers)

set(RL_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rlhost)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${RL_INSTALL_SCENARIO_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/rlhost/doc)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rlhost/doc/docs)

# Headers: rl/host/*.hpp (with the generated version.hpp), rl/testing/*.hpp.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/include/rl ${PROJECT_SOURCE_DIR}/host/calls/include/rl
                  ${PROJECT_SOURCE_DIR}/host/conformance/include/rl
                  ${PROJECT_BINARY_DIR}/host/src/include/rl
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set_target_properties(rl_host PROPERTIES EXPORT_NAME host)
set_target_properties(rl_host_calls PROPERTIES EXPORT_NAME host_calls)
set_target_properties(rl_conformance PROPERTIES EXPORT_NAME conformance)
install(TARGETS rl_host rl_host_calls rl_conformance EXPORT rlhostTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT rlhostTargets NAMESPACE rl:: FILE rlhostTargets.cmake
        DESTINATION ${RL_INSTALL_CMAKE_DIR})
if(TARGET rl_testing)
  set_target_properties(rl_testing PROPERTIES EXPORT_NAME testing)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/testing/include/rl
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS rl_testing EXPORT rlhostTestingTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT rlhostTestingTargets NAMESPACE rl:: FILE rlhostTestingTargets.cmake
          DESTINATION ${RL_INSTALL_CMAKE_DIR})
endif()

configure_package_config_file(rlhostConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rlhostConfig.cmake
  INSTALL_DESTINATION ${RL_INSTALL_CMAKE_DIR}
  PATH_VARS RL_INSTALL_PLUGIN_DIR RL_INSTALL_SCENARIO_DIR CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rlhostConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rlhostConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rlhostConfigVersion.cmake
        DESTINATION ${RL_INSTALL_CMAKE_DIR})
