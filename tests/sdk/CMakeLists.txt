# The C header must compile as strict C99; a plain C agent is built and loaded.
add_library(rl_c99_header_check OBJECT c99_header_check.c)
target_link_libraries(rl_c99_header_check PRIVATE rl::plugin_api)
target_compile_options(rl_c99_header_check PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
rl_add_test(test_sdk SOURCES sdk_test.cpp borrow_test.cpp LIBRARIES rl::plugin_api)
rl_add_test(test_sdk_schema SOURCES schema_test.cpp LIBRARIES rl::plugin_api)
