# The pytest suite of the package, one ctest test ("python: pytest"); skipped
# with a message when pytest is missing.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE rl_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # Debian's python3 is not instrumented: it cannot load an extension built
  # with AddressSanitizer (the runtime must come first).
  message(STATUS "python: tests skipped in a sanitized build")
  return()
endif()
if(rl_no_pytest)
  message(STATUS "python: tests skipped (no pytest for ${Python3_EXECUTABLE}; apt-get install python3-pytest)")
  return()
endif()
add_test(NAME "python: pytest"
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("python: pytest" PROPERTIES
  ENVIRONMENT "PYTHONPATH=${RL_PYTHON_DIR};RL_BUILD_DIR=${CMAKE_BINARY_DIR};RL_PLUGIN_PATH=;RL_SOURCE_DIR=${CMAKE_SOURCE_DIR};RL_TEST_PLUGIN_DIR=${CMAKE_BINARY_DIR}/test_plugins;MPLBACKEND=Agg"
  TIMEOUT 300)
