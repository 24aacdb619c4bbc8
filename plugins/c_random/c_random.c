/* c_random — a complete rlhost agent plugin in plain C99.
 *
 * Uniformly random actions over a discrete action space, drawn from a
 * xorshift64* generator seeded by the host. It shows the whole contract:
 * the one exported entry, a factory with a descriptor and a parameter
 * schema, errors as values, call-order checks, and explicit ownership. */
#include <rl/plugin.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  uint64_t state; /* xorshift64* state, never 0 */
  uint64_t n_actions;
  int in_episode;
  rl_agent_t agent; /* the C view handed to the host */
} c_random;

static void fail(rl_error_t* err, const char* message) {
  snprintf(err->message, sizeof err->message, "c_random: %s", message);
}

static uint64_t next_u64(c_random* self) {
  self->state ^= self->state >> 12;
  self->state ^= self->state << 25;
  self->state ^= self->state >> 27;
  return self->state * 0x2545F4914F6CDD1DULL;
}

static void destroy(const rl_agent_t* agent) { free(agent->data); }

static rl_status_t begin_episode(const rl_agent_t* agent, uint8_t training, rl_error_t* err) {
  c_random* self = agent->data;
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
  c_random* self = agent->data;
  (void)observation;
  (void)observation_length;
  (void)explore;
  if (!self->in_episode) {
    fail(err, "act outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  if (action_length != 1) {
    fail(err, "the action buffer must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  action[0] = (double)(next_u64(self) % self->n_actions); /* bias < 2^-50 */
  return RL_STATUS_OK;
}

static rl_status_t observe(const rl_agent_t* agent, const rl_transition_t* transition,
                           rl_error_t* err) {
  c_random* self = agent->data;
  (void)transition;
  if (!self->in_episode) {
    fail(err, "observe outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  return RL_STATUS_OK; /* a random agent learns nothing */
}

static rl_status_t end_episode(const rl_agent_t* agent, uint32_t reason, rl_error_t* err) {
  c_random* self = agent->data;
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
  return NULL; /* no optional capabilities */
}

static const rl_plugin_descriptor_t descriptor = {
    RL_ABI_VERSION_INIT,
    "c_random",
    "Random (C)",
    "1.0.0",
    RL_PLUGIN_AGENT,
    "Uniformly random discrete actions; a complete plugin in plain C.",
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
  c_random* self;
  (void)factory;
  (void)params;
  (void)observation_space;
  (void)host;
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
  self->state = seed * 0x9E3779B97F4A7C15ULL + 1; /* odd, hence never 0 */
  self->n_actions = action_space->n;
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
