# The Rust SDK (plugin_api/rust): built with cargo into build/rust, its unit
# tests, the layout comparison with plugin.h, `rlhost check` on the example
# agent and a FrozenLake run with it. Without cargo, one test reports itself
# skipped. Every test that runs cargo or reads its target dir takes the lock
# rust_target, so ctest -j never runs two cargos on one target dir.
find_program(RL_CARGO cargo)
if(NOT RL_CARGO)
  message(STATUS "rust: cargo not found; the Rust SDK tests are skipped (install cargo and rustc: .ci/install-deps)")
  add_test(NAME rust.skipped
           COMMAND sh -c "echo 'rust: cargo was not found when cmake ran; install cargo and rustc (.ci/install-deps) and re-run cmake'; exit 77")
  set_tests_properties(rust.skipped PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()

set(rl_rust_manifest ${CMAKE_SOURCE_DIR}/plugin_api/rust/Cargo.toml)
set(rl_rust_target ${CMAKE_BINARY_DIR}/rust)
set(rl_rust_agent ${rl_rust_target}/release/libq_learning_rs.so)
set(rl_cargo_args --offline --release --workspace --manifest-path ${rl_rust_manifest})

# The C side of the layout comparison (C11 for _Alignof).
add_executable(rl_rust_layout_c layout.c)
target_link_libraries(rl_rust_layout_c PRIVATE rl::plugin_api)
set_target_properties(rl_rust_layout_c PROPERTIES C_STANDARD 11)

add_test(NAME rust.build
         COMMAND ${RL_CARGO} build ${rl_cargo_args} --lib --examples --target-dir ${rl_rust_target})
set_tests_properties(rust.build PROPERTIES FIXTURES_SETUP rust_built RESOURCE_LOCK rust_target TIMEOUT 900)

add_test(NAME rust.unit COMMAND ${RL_CARGO} test ${rl_cargo_args} --target-dir ${rl_rust_target})
add_test(NAME rust.layout
         COMMAND ${CMAKE_COMMAND} -DC_EXE=$<TARGET_FILE:rl_rust_layout_c>
                 -DRUST_EXE=${rl_rust_target}/release/examples/layout
                 -DHEADER=${CMAKE_SOURCE_DIR}/plugin_api/include/rl/plugin.h
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_layout.cmake)
add_test(NAME rust.check COMMAND $<TARGET_FILE:rlhost> check ${rl_rust_agent})
add_test(NAME rust.frozenlake4x4
         COMMAND $<TARGET_FILE:rlhost> run ${CMAKE_CURRENT_SOURCE_DIR}/frozenlake4x4-rust-q-learning.toml
                 --agent ${rl_rust_agent} --out ${CMAKE_BINARY_DIR}/rust-runs/frozenlake4x4 --quiet)
set_tests_properties(rust.unit rust.layout rust.check rust.frozenlake4x4 PROPERTIES
                     FIXTURES_REQUIRED rust_built RESOURCE_LOCK rust_target TIMEOUT 900)
set_tests_properties(rust.check PROPERTIES PASS_REGULAR_EXPRESSION "0 failed.*CONFORMS")

# Debian 12's toolchain (rustc 1.63), when it is installed beside a newer
# cargo found first on PATH: the crate must keep building with it.
find_program(RL_CARGO_DEBIAN cargo PATHS /usr/bin NO_DEFAULT_PATH NO_CACHE)
if(RL_CARGO_DEBIAN)
  file(REAL_PATH ${RL_CARGO} rl_cargo_real)
  file(REAL_PATH ${RL_CARGO_DEBIAN} rl_cargo_debian_real)
  if(NOT rl_cargo_real STREQUAL rl_cargo_debian_real)
    add_test(NAME rust.build_debian_toolchain
             COMMAND ${RL_CARGO_DEBIAN} build ${rl_cargo_args} --lib --examples
                     --target-dir ${CMAKE_BINARY_DIR}/rust-debian)
    # Its own target dir, but one cargo at a time keeps the 2 cores for it.
    set_tests_properties(rust.build_debian_toolchain PROPERTIES RESOURCE_LOCK rust_target TIMEOUT 900
                         ENVIRONMENT "RUSTC=/usr/bin/rustc;RUSTDOC=/usr/bin/rustdoc")
  endif()
endif()
