# The host, one folder per library:
#   calls/        rl_host_calls: header-only helpers for calling plugins (rl/host/calls.hpp)
#   src/          rl_host: loader, registry, scenarios, parameters, runner, results
#   conformance/  rl_conformance: the checker behind `rlhost check`
#   isolation/    rl_isolation: agents in a sandboxed worker (and the rlworker program)
#   grade/        rl_grade: `rlhost grade`
#   cli/          the rlhost program
#   testing/      rl_testing: Catch2 helpers for scenario suites (rl/testing/*.hpp)
#   package/      what `cmake --install` adds: find_package(rlhost), scenarios, docs
# Where `cmake --install` puts the scenarios (rlhost run NAME looks there).
set(RL_INSTALL_SCENARIO_DIR ${CMAKE_INSTALL_DATADIR}/rlhost/scenarios)
add_subdirectory(calls)
add_subdirectory(src)
add_subdirectory(conformance)
add_subdirectory(isolation)
add_subdirectory(grade)
add_subdirectory(cli)
add_subdirectory(testing)
add_subdirectory(package)
