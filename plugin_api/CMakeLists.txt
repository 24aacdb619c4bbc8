# The contract: a C header and a header-only C++ SDK.
add_library(rl_plugin_api INTERFACE)
add_library(rl::plugin_api ALIAS rl_plugin_api)
target_include_directories(rl_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rl_plugin_api INTERFACE cxx_std_20)
set_target_properties(rl_plugin_api PROPERTIES EXPORT_NAME plugin_api)

# The SDK's package version is the ABI version, read from the header that
# defines it (its one source).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/rl/plugin.h rl_abi_lines
     REGEX "^#define RL_ABI_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "RL_ABI_VERSION_${part} ([0-9]+)" _ "${rl_abi_lines}")
  set(RL_ABI_VERSION_${part} ${CMAKE_MATCH_1})
endforeach()
set(RL_ABI_VERSION "${RL_ABI_VERSION_MAJOR}.${RL_ABI_VERSION_MINOR}.${RL_ABI_VERSION_PATCH}"
    CACHE INTERNAL "The plugin ABI's version, from rl/plugin.h")

# Installed SDK: headers, a CMake package (find_package(rlplugin)) and a
# pkg-config file (pkg-config --cflags rlplugin).
install(DIRECTORY include/rl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rl_plugin_api EXPORT rlpluginTargets)
install(EXPORT rlpluginTargets NAMESPACE rl:: FILE rlpluginTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rlplugin)
include(CMakePackageConfigHelpers)
configure_package_config_file(rlpluginConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rlpluginConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rlplugin)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rlpluginConfigVersion.cmake
  VERSION ${RL_ABI_VERSION} COMPATIBILITY SameMajorVersion)
# Relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH RL_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(rlplugin.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rlplugin.pc @ONLY)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/rlpluginConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/rlpluginConfigVersion.cmake
  ${CMAKE_SOURCE_DIR}/cmake/rl_plugin.map
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rlplugin)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rlplugin.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
