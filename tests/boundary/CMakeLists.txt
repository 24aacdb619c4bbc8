# The boundary trusts nothing: one plain-C library (plugins/broken.c) built
# once per mistake, each run through the real rlhost (run, describe, check,
# grade). Libraries land in build/test_plugins/ as librl_broken_<mistake>.so.
set(rl_broken_variants
  good:NONE
  entry_get_factory:NULL_ENTRY=get_factory
  factory_count:NULL_FACTORY=count
  factory_descriptor:NULL_FACTORY=descriptor
  factory_create_env:NULL_FACTORY=create_env
  factory_create_agent:NULL_FACTORY=create_agent
  env_destroy:NULL_ENV=destroy
  env_observation_space:NULL_ENV=observation_space
  env_action_space:NULL_ENV=action_space
  env_reset:NULL_ENV=reset
  env_step:NULL_ENV=step
  env_episode_metrics:NULL_ENV=episode_metrics
  env_get_extension:NULL_ENV=get_extension
  agent_destroy:NULL_AGENT=destroy
  agent_begin_episode:NULL_AGENT=begin_episode
  agent_act:NULL_AGENT=act
  agent_observe:NULL_AGENT=observe
  agent_end_episode:NULL_AGENT=end_episode
  agent_get_extension:NULL_AGENT=get_extension
  model_null:FLAW_MODEL_NULL
  values_null:FLAW_VALUES_NULL
  descriptor_abi:FLAW_DESCRIPTOR_ABI
  param_duplicate:FLAW_PARAM_DUPLICATE
  param_name:FLAW_PARAM_NAME
  param_default_parse:FLAW_PARAM_DEFAULT_PARSE
  param_default_bounds:FLAW_PARAM_DEFAULT_BOUNDS
  param_default_choice:FLAW_PARAM_DEFAULT_CHOICE
  param_min_max:FLAW_PARAM_MIN_MAX
  param_empty_choices:FLAW_PARAM_EMPTY_CHOICES
  param_type:FLAW_PARAM_TYPE
  param_choices_type:FLAW_PARAM_CHOICES_TYPE
  param_required_default:FLAW_PARAM_REQUIRED_DEFAULT
  step_status:FLAW_STEP_STATUS
  act_status:FLAW_ACT_STATUS
  model_probs:FLAW_MODEL_PROBS
  values_nan:FLAW_VALUES_NAN
  greedy_outside:FLAW_GREEDY_OUTSIDE
  names_null:FLAW_NAMES_NULL
  names_utf8:FLAW_NAMES_UTF8
  names_duplicate:FLAW_NAMES_DUPLICATE
  names_other:FLAW_NAMES_OTHER
  names_count:FLAW_NAMES_COUNT
  agent_names_duplicate:FLAW_AGENT_NAMES_DUPLICATE
  agent_names_other:FLAW_AGENT_NAMES_OTHER
  agent_names_absent:FLAW_AGENT_NAMES_ABSENT)
set(rl_broken_targets)
foreach(v ${rl_broken_variants})
  string(REPLACE ":" ";" parts ${v})
  list(GET parts 0 name)
  list(GET parts 1 define)
  rl_add_test_plugin(rl_broken_${name} SOURCES plugins/broken.c)
  if(NOT define STREQUAL "NONE")
    target_compile_definitions(rl_broken_${name} PRIVATE ${define})
  endif()
  list(APPEND rl_broken_targets rl_broken_${name})
endforeach()

rl_add_test(test_boundary
  SOURCES boundary_test.cpp ../host/run_helpers.cpp
  DEPENDS rlhost rlworker rl_cartpole ${rl_broken_targets})
target_include_directories(test_boundary PRIVATE ../host)

# The statistics of env.model_step (a private header of the checker).
rl_add_test(test_boundary_model SOURCES model_test_critical.cpp LIBRARIES rl::conformance)
target_include_directories(test_boundary_model PRIVATE ${CMAKE_SOURCE_DIR}/host/conformance/src)
