/* A plain-C environment, a counter that ends the episode after five steps,
 * built once per flaw. The build defines PLUGIN_ID and one of:
 *   FLAW_STEP_BEFORE_RESET  step before the first reset is accepted;
 *   FLAW_STEP_AFTER_END     step after the episode ended is accepted;
 *   FLAW_ACCEPT_BAD_ACTION  an action outside {0, 1} is accepted;
 *   FLAW_METRICS_CAPACITY   episode_metrics writes past a too-small buffer's
 *                           end instead of answering BUFFER_TOO_SMALL
 *                           (it writes into the host's probe slot).
 * Otherwise it conforms. */
#include <rl/plugin.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  int t;
  int started;
  int ended;
  rl_env_t env;
} counter;

static void fail(rl_error_t* err, const char* message) {
  snprintf(err->message, sizeof err->message, PLUGIN_ID ": %s", message);
}

static void destroy(const rl_env_t* env) { free(env->data); }

static rl_status_t observation_space(const rl_env_t* env, rl_space_t* out, rl_error_t* err) {
  (void)env;
  (void)err;
  memset(out, 0, sizeof *out);
  out->kind = RL_SPACE_DISCRETE;
  out->n = 6;
  out->size = 1;
  return RL_STATUS_OK;
}

static rl_status_t action_space(const rl_env_t* env, rl_space_t* out, rl_error_t* err) {
  (void)env;
  (void)err;
  memset(out, 0, sizeof *out);
  out->kind = RL_SPACE_DISCRETE;
  out->n = 2;
  out->size = 1;
  return RL_STATUS_OK;
}

static rl_status_t reset(const rl_env_t* env, uint64_t seed, double* observation, size_t length,
                         rl_error_t* err) {
  counter* self = env->data;
  (void)seed;
  if (length != 1) {
    fail(err, "the observation buffer must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  self->t = 0;
  self->started = 1;
  self->ended = 0;
  observation[0] = 0.0;
  return RL_STATUS_OK;
}

static rl_status_t step(const rl_env_t* env, const double* action, size_t action_length,
                        double* observation, size_t observation_length, rl_step_result_t* result,
                        rl_error_t* err) {
  counter* self = env->data;
#ifndef FLAW_STEP_BEFORE_RESET
  if (!self->started) {
    fail(err, "step before reset");
    return RL_STATUS_CALL_ORDER;
  }
#endif
#ifndef FLAW_STEP_AFTER_END
  if (self->ended) {
    fail(err, "step after the episode ended");
    return RL_STATUS_CALL_ORDER;
  }
#endif
  if (action_length != 1 || observation_length != 1) {
    fail(err, "buffers must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
#ifndef FLAW_ACCEPT_BAD_ACTION
  if (!(action[0] == 0.0 || action[0] == 1.0)) {
    fail(err, "action outside {0, 1}");
    return RL_STATUS_INVALID_ARGUMENT;
  }
#endif
  memset(result, 0, sizeof *result);
  self->t += 1;
  observation[0] = (double)self->t;
  result->reward = action[0];
  result->terminated = self->t >= 5;
  self->ended = result->terminated;
  return RL_STATUS_OK;
}

static rl_status_t episode_metrics(const rl_env_t* env, rl_metric_t* out, size_t capacity,
                                   size_t* count, rl_error_t* err) {
  counter* self = env->data;
  (void)err;
  *count = 1;
#ifndef FLAW_METRICS_CAPACITY
  if (capacity < 1) return RL_STATUS_BUFFER_TOO_SMALL;
#else
  (void)capacity;
#endif
  out[0].name = "success";
  out[0].value = self->ended ? 1.0 : 0.0;
  return RL_STATUS_OK;
}

static const void* get_extension(const rl_env_t* env, const char* id) {
  (void)env;
  (void)id;
  return NULL;
}

static const rl_plugin_descriptor_t descriptor = {
    RL_ABI_VERSION_INIT,
    PLUGIN_ID,
    "Counter",
    "1.0.0",
    RL_PLUGIN_ENVIRONMENT,
    "Test plugin: a counter environment with one flaw.",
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
  counter* self;
  (void)factory;
  (void)params;
  (void)host;
  if (strcmp(id, descriptor.id) != 0) {
    fail(err, "unknown plugin id");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  self = calloc(1, sizeof *self);
  if (self == NULL) {
    fail(err, "out of memory");
    return RL_STATUS_INTERNAL;
  }
  self->env.descriptor = &descriptor;
  self->env.data = self;
  self->env.destroy = destroy;
  self->env.observation_space = observation_space;
  self->env.action_space = action_space;
  self->env.reset = reset;
  self->env.step = step;
  self->env.episode_metrics = episode_metrics;
  self->env.get_extension = get_extension;
  *out = &self->env;
  return RL_STATUS_OK;
}

static rl_status_t create_agent(const rl_plugin_factory_t* factory, const char* id,
                                const rl_params_t* params, const rl_space_t* observation_space,
                                const rl_space_t* action_space, const rl_host_t* host,
                                uint64_t seed, rl_agent_t** out, rl_error_t* err) {
  (void)factory;
  (void)id;
  (void)params;
  (void)observation_space;
  (void)action_space;
  (void)host;
  (void)seed;
  (void)out;
  fail(err, "this library holds no agent");
  return RL_STATUS_INVALID_ARGUMENT;
}

static const rl_plugin_factory_t factory = {count, get_descriptor, create_env, create_agent};

static const void* get_factory(const char* factory_id) {
  return strcmp(factory_id, RL_PLUGIN_FACTORY_ID) == 0 ? &factory : NULL;
}

RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {RL_ABI_VERSION_INIT, get_factory};
