# rlhost check: the real plugins conform, and each deliberately flawed test
# plugin (one flaw each, named in its first comment) fails the check that
# catches that flaw. Test plugins land in build/test_plugins/.
rl_add_test_plugin(rl_check_rand_reset SOURCES plugins/rand_reset.cpp)
rl_add_test_plugin(rl_check_obs_outside SOURCES plugins/obs_outside.cpp)
rl_add_test_plugin(rl_check_bad_model SOURCES plugins/bad_model.cpp)
rl_add_test_plugin(rl_check_bad_schema SOURCES plugins/bad_schema.cpp)
rl_add_test_plugin(rl_check_out_of_space SOURCES plugins/out_of_space_agent.cpp)
rl_add_test_plugin(rl_check_shared_counter SOURCES plugins/shared_counter.cpp)
rl_add_test_plugin(rl_check_lossy_checkpoint SOURCES plugins/lossy_checkpoint.cpp)
rl_add_test_plugin(rl_check_model_agent SOURCES plugins/model_agent.cpp)
rl_add_test_plugin(rl_check_crash_step SOURCES plugins/crash_step.cpp)
rl_add_test_plugin(rl_check_hang_reset SOURCES plugins/hang_reset.cpp)
rl_add_test_plugin(rl_check_shifting_metrics SOURCES plugins/shifting_metrics.cpp)
rl_add_test_plugin(rl_check_env_lossy_state SOURCES plugins/env_lossy_state.cpp)
rl_add_test_plugin(rl_check_save_counter SOURCES plugins/save_counter.cpp)
rl_add_test_plugin(rl_check_discrete_mismatch SOURCES plugins/discrete_mismatch.cpp)
# Plain-C plugins built once per flaw (see the first comment of each file).
set(rl_check_c_flaws)
foreach(flaw step_before_reset step_after_end accept_bad_action metrics_capacity)
  string(TOUPPER ${flaw} upper)
  rl_add_test_plugin(rl_check_${flaw} SOURCES plugins/counter_env.c)
  target_compile_definitions(rl_check_${flaw} PRIVATE PLUGIN_ID="${flaw}" FLAW_${upper})
  list(APPEND rl_check_c_flaws rl_check_${flaw})
endforeach()
rl_add_test_plugin(rl_check_act_before_begin SOURCES plugins/first_action.c)
target_compile_definitions(rl_check_act_before_begin PRIVATE PLUGIN_ID="act_before_begin"
                           FLAW_ACT_BEFORE_BEGIN)
# Built without rl_add_plugin's version script, so that it exports a second symbol.
add_library(rl_check_extra_symbol MODULE plugins/first_action.c)
target_link_libraries(rl_check_extra_symbol PRIVATE rl::plugin_api)
target_compile_definitions(rl_check_extra_symbol PRIVATE PLUGIN_ID="extra_symbol" FLAW_EXTRA_SYMBOL)
set_target_properties(rl_check_extra_symbol PROPERTIES PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
list(APPEND rl_check_c_flaws rl_check_act_before_begin rl_check_extra_symbol)

rl_add_test(test_check
  SOURCES check_cli_test.cpp check_unit_test.cpp
  LIBRARIES rl::host rl::conformance
  DEPENDS rlhost rl_gridworld rl_baselines rl_c_random
          rl_check_rand_reset rl_check_obs_outside rl_check_bad_model ${rl_check_c_flaws}
          rl_check_bad_schema rl_check_out_of_space rl_check_shared_counter
          rl_check_lossy_checkpoint rl_check_model_agent
          rl_check_crash_step rl_check_hang_reset rl_check_shifting_metrics
          rl_check_env_lossy_state rl_check_save_counter rl_check_discrete_mismatch)
# "every plugin library in the tree conforms" checks them all.
get_property(rl_all_plugins GLOBAL PROPERTY RL_PLUGINS)
add_dependencies(test_check ${rl_all_plugins})
