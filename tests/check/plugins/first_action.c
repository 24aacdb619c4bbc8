/* A plain-C agent that always takes action 0, built once per flaw. The
 * build defines PLUGIN_ID and one of:
 *   FLAW_EXTRA_SYMBOL      the library also exports `rl_debug_calls` (built
 *                          without the plugin version script);
 *   FLAW_ACT_BEFORE_BEGIN  act outside an episode is accepted.
 * Otherwise it conforms. */
#include <rl/plugin.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef FLAW_EXTRA_SYMBOL
RL_EXPORT int rl_debug_calls = 0;
#else
static int rl_debug_calls = 0;
#endif

typedef struct {
  int in_episode;
  rl_agent_t agent;
} first_action;

static void fail(rl_error_t* err, const char* message) {
  snprintf(err->message, sizeof err->message, PLUGIN_ID ": %s", message);
}

static void destroy(const rl_agent_t* agent) { free(agent->data); }

static rl_status_t begin_episode(const rl_agent_t* agent, uint8_t training, rl_error_t* err) {
  first_action* self = agent->data;
  (void)training;
  if (self->in_episode) {
    fail(err, "begin_episode inside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  self->in_episode = 1;
  return RL_STATUS_OK;
}

static rl_status_t act(const rl_agent_t* agent, const double* observation,
                       size_t observation_length, uint8_t explore, double* action,
                       size_t action_length, rl_error_t* err) {
  first_action* self = agent->data;
  (void)observation;
  (void)observation_length;
  (void)explore;
#ifndef FLAW_ACT_BEFORE_BEGIN
  if (!self->in_episode) {
    fail(err, "act outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
#else
  (void)self;
#endif
  if (action_length != 1) {
    fail(err, "the action buffer must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  ++rl_debug_calls;
  action[0] = 0.0;
  return RL_STATUS_OK;
}

static rl_status_t observe(const rl_agent_t* agent, const rl_transition_t* transition,
                           rl_error_t* err) {
  first_action* self = agent->data;
  (void)transition;
  if (!self->in_episode) {
    fail(err, "observe outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  return RL_STATUS_OK;
}

static rl_status_t end_episode(const rl_agent_t* agent, uint32_t reason, rl_error_t* err) {
  first_action* self = agent->data;
  (void)reason;
  if (!self->in_episode) {
    fail(err, "end_episode outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  self->in_episode = 0;
  return RL_STATUS_OK;
}

static const void* get_extension(const rl_agent_t* agent, const char* id) {
  (void)agent;
  (void)id;
  return NULL;
}

static const rl_plugin_descriptor_t descriptor = {RL_ABI_VERSION_INIT,
                                                  PLUGIN_ID,
                                                  "First action",
                                                  "1.0.0",
                                                  RL_PLUGIN_AGENT,
                                                  "Test plugin: always action 0, with one flaw.",
                                                  NULL,
                                                  0};

static uint32_t count(const rl_plugin_factory_t* factory) {
  (void)factory;
  return 1;
}

static const rl_plugin_descriptor_t* get_descriptor(const rl_plugin_factory_t* factory,
                                                    uint32_t index) {
  (void)factory;
  return index == 0 ? &descriptor : NULL;
}

static rl_status_t create_env(const rl_plugin_factory_t* factory, const char* id,
                              const rl_params_t* params, const rl_host_t* host, rl_env_t** out,
                              rl_error_t* err) {
  (void)factory;
  (void)id;
  (void)params;
  (void)host;
  (void)out;
  fail(err, "this library holds no environment");
  return RL_STATUS_INVALID_ARGUMENT;
}

static rl_status_t create_agent(const rl_plugin_factory_t* factory, const char* id,
                                const rl_params_t* params, const rl_space_t* observation_space,
                                const rl_space_t* action_space, const rl_host_t* host,
                                uint64_t seed, rl_agent_t** out, rl_error_t* err) {
  first_action* self;
  (void)factory;
  (void)params;
  (void)observation_space;
  (void)host;
  (void)seed;
  if (strcmp(id, descriptor.id) != 0) {
    fail(err, "unknown plugin id");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  if (action_space->kind != RL_SPACE_DISCRETE) {
    fail(err, "needs a discrete action space");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  self = calloc(1, sizeof *self);
  if (self == NULL) {
    fail(err, "out of memory");
    return RL_STATUS_INTERNAL;
  }
  self->agent.descriptor = &descriptor;
  self->agent.data = self;
  self->agent.destroy = destroy;
  self->agent.begin_episode = begin_episode;
  self->agent.act = act;
  self->agent.observe = observe;
  self->agent.end_episode = end_episode;
  self->agent.get_extension = get_extension;
  *out = &self->agent;
  return RL_STATUS_OK;
}

static const rl_plugin_factory_t factory = {count, get_descriptor, create_env, create_agent};

static const void* get_factory(const char* factory_id) {
  return strcmp(factory_id, RL_PLUGIN_FACTORY_ID) == 0 ? &factory : NULL;
}

RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {RL_ABI_VERSION_INIT, get_factory};
