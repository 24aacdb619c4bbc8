# Fuzz target for the scenario reader. With clang and -DRL_FUZZ=ON it is a
# libFuzzer binary (the reader's sources compiled into it with coverage);
# otherwise a replay program that ctest runs over the seed corpus.
# (The worker-message fuzz target is in tests/isolation.)
option(RL_FUZZ "Build the fuzz targets with libFuzzer (needs clang)" OFF)
find_package(tomlplusplus 3 REQUIRED)
set(RL_SCENARIO_SOURCES ${CMAKE_SOURCE_DIR}/host/src/scenario.cpp
    ${CMAKE_SOURCE_DIR}/host/src/scenario_checks.cpp ${CMAKE_SOURCE_DIR}/host/src/params.cpp
    ${CMAKE_SOURCE_DIR}/host/src/suggest.cpp)
add_executable(fuzz_scenario fuzz_scenario.cpp ${RL_SCENARIO_SOURCES})
target_include_directories(fuzz_scenario PRIVATE ${CMAKE_SOURCE_DIR}/host/include)
target_link_libraries(fuzz_scenario PRIVATE rl::plugin_api tomlplusplus::tomlplusplus)
if(RL_FUZZ)
  target_compile_definitions(fuzz_scenario PRIVATE RL_LIBFUZZER)
  target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined)
else()
  add_test(NAME fuzz_scenario_replay COMMAND fuzz_scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenario_corpus)
endif()
