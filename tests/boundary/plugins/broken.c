/* One library with an environment ("broken_env": a two-state tabular MDP
 * with a model) and an agent ("broken_agent": always action 0, with tabular
 * values), built once per mistake. The build defines at most one of:
 *   NULL_ENTRY=m     rl_plugin_entry_t.m is NULL
 *   NULL_FACTORY=m   rl_plugin_factory_t.m is NULL
 *   NULL_ENV=m       the environment instance's rl_env_t.m is NULL
 *   NULL_AGENT=m     the agent instance's rl_agent_t.m is NULL
 *   FLAW_MODEL_NULL  the model extension's `outcomes` is NULL
 *   FLAW_VALUES_NULL the values extension's `greedy_actions` is NULL
 *   FLAW_DESCRIPTOR_ABI  the agent's descriptor says ABI 2.0.0
 *   FLAW_PARAM_<x>   one defect of the agent's parameter schema (see below)
 *   FLAW_STEP_STATUS step returns 42, a status the ABI does not define
 *   FLAW_ACT_STATUS  act returns -7, likewise
 *   FLAW_MODEL_PROBS the model says 0.3 / 0.7 where step does 0.5 / 0.5
 *   FLAW_VALUES_NAN  the values extension reports a NaN value
 *   FLAW_GREEDY_OUTSIDE  a greedy action outside the action space
 *   FLAW_NAMES_<x>   the environment's declared metric names (RL_EXT_ENV_METRIC_NAMES):
 *                    NULL a NULL name, UTF8 a name that is not UTF-8, DUPLICATE one name
 *                    twice, OTHER a name episode_metrics does not report, COUNT OK with
 *                    more names than the buffer holds
 *   FLAW_AGENT_NAMES_<x>  the agent's (RL_EXT_AGENT_METRIC_NAMES): DUPLICATE, OTHER, or
 *                    ABSENT: training metrics but no names declared (as before ABI 1.2)
 * Otherwise it conforms. */
#include <math.h>
#include <rl/plugin.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* -------------------------------------------------------------- environment
 * State 0 (start): any action reaches state 1 (reward 1, terminal) with
 * probability 0.5 and stays in state 0 (reward 0) otherwise. State 1 is
 * terminal. Episodes are truncated after 20 steps. */

typedef struct {
  uint64_t rng;
  uint64_t state;
  int t;
  int started;
  int ended;
  rl_env_t env;
} mdp;

/* Functions a mistake may leave unused. */
#define MAYBE_UNUSED __attribute__((unused))

static void fail(rl_error_t* err, const char* message) {
  snprintf(err->message, sizeof err->message, "broken: %s", message);
}

static uint64_t splitmix(uint64_t* s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static void discrete(rl_space_t* out, uint64_t n) {
  memset(out, 0, sizeof *out);
  out->kind = RL_SPACE_DISCRETE;
  out->n = n;
  out->size = 1;
}

static void env_destroy(const rl_env_t* env) { free(env->data); }

static rl_status_t observation_space(const rl_env_t* env, rl_space_t* out, rl_error_t* err) {
  (void)env;
  (void)err;
  discrete(out, 2);
  return RL_STATUS_OK;
}

static rl_status_t action_space(const rl_env_t* env, rl_space_t* out, rl_error_t* err) {
  (void)env;
  (void)err;
  discrete(out, 2);
  return RL_STATUS_OK;
}

static rl_status_t reset(const rl_env_t* env, uint64_t seed, double* observation, size_t length,
                         rl_error_t* err) {
  mdp* self = env->data;
  if (length != 1) {
    fail(err, "the observation buffer must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  self->rng = seed;
  self->state = 0;
  self->t = 0;
  self->started = 1;
  self->ended = 0;
  observation[0] = 0.0;
  return RL_STATUS_OK;
}

static rl_status_t step(const rl_env_t* env, const double* action, size_t action_length,
                        double* observation, size_t observation_length, rl_step_result_t* result,
                        rl_error_t* err) {
  mdp* self = env->data;
  if (!self->started || self->ended) {
    fail(err, "step outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  if (action_length != 1 || observation_length != 1) {
    fail(err, "buffers must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  if (!(action[0] == 0.0 || action[0] == 1.0)) {
    fail(err, "action outside {0, 1}");
    return RL_STATUS_INVALID_ARGUMENT;
  }
#ifdef FLAW_STEP_STATUS
  fail(err, "step answers with status 42");
  return 42;
#endif
  memset(result, 0, sizeof *result);
  self->t += 1;
  if (splitmix(&self->rng) >> 63) {
    self->state = 1;
    result->reward = 1.0;
    result->terminated = 1;
  } else {
    result->truncated = self->t >= 20;
  }
  observation[0] = (double)self->state;
  self->ended = result->terminated || result->truncated;
  return RL_STATUS_OK;
}

static rl_status_t episode_metrics(const rl_env_t* env, rl_metric_t* out, size_t capacity,
                                   size_t* count, rl_error_t* err) {
  mdp* self = env->data;
  (void)err;
  *count = 1;
  if (capacity < 1) return RL_STATUS_BUFFER_TOO_SMALL;
  out[0].name = "success";
  out[0].value = self->state == 1 ? 1.0 : 0.0;
  return RL_STATUS_OK;
}

static rl_status_t model_size(const rl_env_t* env, uint64_t* states, uint64_t* actions,
                              rl_error_t* err) {
  (void)env;
  (void)err;
  *states = 2;
  *actions = 2;
  return RL_STATUS_OK;
}

MAYBE_UNUSED static rl_status_t model_outcomes(const rl_env_t* env, uint64_t state, uint64_t action,
                                               rl_model_outcome_t* out, size_t capacity,
                                               size_t* count, rl_error_t* err) {
#ifdef FLAW_MODEL_PROBS
  const double p_goal = 0.3;
#else
  const double p_goal = 0.5;
#endif
  (void)env;
  if (state >= 2 || action >= 2) {
    fail(err, "state or action outside the model");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  *count = state == 0 ? 2 : 1;
  if (capacity < *count) return RL_STATUS_BUFFER_TOO_SMALL;
  memset(out, 0, *count * sizeof *out);
  if (state == 1) {
    out[0].probability = 1.0;
    out[0].next_state = 1;
    out[0].terminal = 1;
    return RL_STATUS_OK;
  }
  out[0].probability = p_goal;
  out[0].next_state = 1;
  out[0].reward = 1.0;
  out[0].terminal = 1;
  out[1].probability = 1.0 - p_goal;
  out[1].next_state = 0;
  return RL_STATUS_OK;
}

#ifdef FLAW_MODEL_NULL
static const rl_env_tabular_model_t model = {model_size, NULL};
#else
static const rl_env_tabular_model_t model = {model_size, model_outcomes};
#endif

/* The names episode_metrics reports, declared (RL_EXT_ENV_METRIC_NAMES). */
#if defined(FLAW_NAMES_NULL)
static const char* const kNames[] = {NULL};
#elif defined(FLAW_NAMES_UTF8)
static const char* const kNames[] = {"succ\xff"};
#elif defined(FLAW_NAMES_DUPLICATE)
static const char* const kNames[] = {"success", "success"};
#elif defined(FLAW_NAMES_OTHER)
static const char* const kNames[] = {"succes"};
#else
static const char* const kNames[] = {"success"};
#endif

static rl_status_t env_metric_names(const rl_env_t* env, const char** out, size_t capacity,
                                    size_t* count, rl_error_t* err) {
  const size_t n = sizeof kNames / sizeof kNames[0];
  size_t i;
  (void)env;
  (void)err;
#ifdef FLAW_NAMES_COUNT
  *count = 100; /* "written", whatever the capacity */
  (void)out;
  (void)capacity;
  (void)i;
  (void)n;
  return RL_STATUS_OK;
#else
  *count = n;
  if (capacity < n) return RL_STATUS_BUFFER_TOO_SMALL;
  for (i = 0; i < n; ++i) out[i] = kNames[i];
  return RL_STATUS_OK;
#endif
}

static const rl_env_metric_names_t env_names = {env_metric_names};

static const void* env_get_extension(const rl_env_t* env, const char* id) {
  (void)env;
  if (id != NULL && strcmp(id, RL_EXT_ENV_TABULAR_MODEL) == 0) return &model;
  if (id != NULL && strcmp(id, RL_EXT_ENV_METRIC_NAMES) == 0) return &env_names;
  return NULL;
}

/* -------------------------------------------------------------------- agent */

typedef struct {
  int in_episode;
  int training;
  int acted;
  uint64_t states;
  uint64_t steps; /* acts so far: its training metric "steps" */
  rl_agent_t agent;
} first_action;

static void agent_destroy(const rl_agent_t* agent) { free(agent->data); }

static rl_status_t begin_episode(const rl_agent_t* agent, uint8_t training, rl_error_t* err) {
  first_action* self = agent->data;
  if (self->in_episode) {
    fail(err, "begin_episode inside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  self->in_episode = 1;
  self->training = training;
  self->acted = 0;
  return RL_STATUS_OK;
}

static rl_status_t act(const rl_agent_t* agent, const double* observation,
                       size_t observation_length, uint8_t explore, double* action,
                       size_t action_length, rl_error_t* err) {
  first_action* self = agent->data;
  (void)observation;
  (void)explore;
  if (!self->in_episode) {
    fail(err, "act outside an episode");
    return RL_STATUS_CALL_ORDER;
  }
  if (action_length != 1 || observation_length != 1) {
    fail(err, "buffers must hold 1 element");
    return RL_STATUS_INVALID_ARGUMENT;
  }
#ifdef FLAW_ACT_STATUS
  fail(err, "act answers with status -7");
  return -7;
#endif
  self->acted = 1;
  ++self->steps;
  action[0] = 0.0;
  return RL_STATUS_OK;
}

static rl_status_t observe(const rl_agent_t* agent, const rl_transition_t* transition,
                           rl_error_t* err) {
  first_action* self = agent->data;
  (void)transition;
  if (!self->in_episode || !self->training || !self->acted) {
    fail(err, "observe out of order");
    return RL_STATUS_CALL_ORDER;
  }
  self->acted = 0;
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

static rl_status_t values_states(const rl_agent_t* agent, uint64_t* count, rl_error_t* err) {
  const first_action* self = agent->data;
  (void)err;
  *count = self->states;
  return RL_STATUS_OK;
}

static rl_status_t values_values(const rl_agent_t* agent, double* out, size_t length,
                                 rl_error_t* err) {
  const first_action* self = agent->data;
  size_t i;
  if (length != self->states) {
    fail(err, "the values buffer must hold one value per state");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  for (i = 0; i < length; ++i) out[i] = 0.0;
#ifdef FLAW_VALUES_NAN
  if (length > 0) out[0] = NAN;
#endif
  return RL_STATUS_OK;
}

MAYBE_UNUSED static rl_status_t values_greedy(const rl_agent_t* agent, int64_t* out, size_t length,
                                              rl_error_t* err) {
  const first_action* self = agent->data;
  size_t i;
  if (length != self->states) {
    fail(err, "the actions buffer must hold one action per state");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  for (i = 0; i < length; ++i) out[i] = 0;
#ifdef FLAW_GREEDY_OUTSIDE
  if (length > 0) out[0] = 1000;
#endif
  return RL_STATUS_OK;
}

#ifdef FLAW_VALUES_NULL
static const rl_agent_tabular_values_t values = {values_states, values_values, NULL};
#else
static const rl_agent_tabular_values_t values = {values_states, values_values, values_greedy};
#endif

static rl_status_t agent_metrics(const rl_agent_t* agent, rl_metric_t* out, size_t capacity,
                                 size_t* count, rl_error_t* err) {
  const first_action* self = agent->data;
  (void)err;
  *count = 1;
  if (capacity < 1) return RL_STATUS_BUFFER_TOO_SMALL;
  out[0].name = "steps";
  out[0].value = (double)self->steps;
  return RL_STATUS_OK;
}

#if defined(FLAW_AGENT_NAMES_DUPLICATE)
static const char* const kAgentNames[] = {"steps", "steps"};
#elif defined(FLAW_AGENT_NAMES_OTHER)
static const char* const kAgentNames[] = {"step"};
#else
static const char* const kAgentNames[] = {"steps"};
#endif

MAYBE_UNUSED static rl_status_t agent_metric_names(const rl_agent_t* agent, const char** out,
                                                   size_t capacity, size_t* count,
                                                   rl_error_t* err) {
  const size_t n = sizeof kAgentNames / sizeof kAgentNames[0];
  size_t i;
  (void)agent;
  (void)err;
  *count = n;
  if (capacity < n) return RL_STATUS_BUFFER_TOO_SMALL;
  for (i = 0; i < n; ++i) out[i] = kAgentNames[i];
  return RL_STATUS_OK;
}

static const rl_agent_metrics_t metrics = {agent_metrics};
MAYBE_UNUSED static const rl_agent_metric_names_t agent_names = {agent_metric_names};

static const void* agent_get_extension(const rl_agent_t* agent, const char* id) {
  (void)agent;
  if (id != NULL && strcmp(id, RL_EXT_AGENT_TABULAR_VALUES) == 0) return &values;
  if (id != NULL && strcmp(id, RL_EXT_AGENT_METRICS) == 0) return &metrics;
#if !defined(FLAW_AGENT_NAMES_ABSENT)
  if (id != NULL && strcmp(id, RL_EXT_AGENT_METRIC_NAMES) == 0) return &agent_names;
#endif
  return NULL;
}

/* -------------------------------------------------------------- descriptors */

MAYBE_UNUSED static const char* const kChoices[] = {"a", "b", NULL};
MAYBE_UNUSED static const char* const kNoChoices[] = {NULL};

/* One good parameter, and at most one defective one. */
static const rl_param_spec_t kParams[] = {
    {"gain", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0.0, 1.0, "0.5", NULL,
     "A parameter the agent ignores."},
#if defined(FLAW_PARAM_DUPLICATE)
    {"gain", RL_PARAM_REAL, 0, 0.0, 0.0, "0.25", NULL, "The same name again."},
#elif defined(FLAW_PARAM_NAME)
    {"Bad-Name", RL_PARAM_INT, 0, 0.0, 0.0, "1", NULL, "A name that is no identifier."},
#elif defined(FLAW_PARAM_DEFAULT_PARSE)
    {"rate", RL_PARAM_REAL, 0, 0.0, 0.0, "0.5.5", NULL, "A default that does not parse."},
#elif defined(FLAW_PARAM_DEFAULT_BOUNDS)
    {"rate", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0.0, 1.0, "2.5", NULL,
     "A default outside its bounds."},
#elif defined(FLAW_PARAM_DEFAULT_CHOICE)
    {"mode", RL_PARAM_STRING, 0, 0.0, 0.0, "\"c\"", kChoices, "A default not among its choices."},
#elif defined(FLAW_PARAM_MIN_MAX)
    {"rate", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 1.0, 0.0, NULL, NULL,
     "Bounds with min > max."},
#elif defined(FLAW_PARAM_EMPTY_CHOICES)
    {"mode", RL_PARAM_STRING, 0, 0.0, 0.0, NULL, kNoChoices, "An empty list of choices."},
#elif defined(FLAW_PARAM_TYPE)
    {"rate", 99, 0, 0.0, 0.0, NULL, NULL, "A type the ABI does not define."},
#elif defined(FLAW_PARAM_CHOICES_TYPE)
    {"rate", RL_PARAM_REAL, 0, 0.0, 0.0, NULL, kChoices, "Choices on a real."},
#elif defined(FLAW_PARAM_REQUIRED_DEFAULT)
    {"rate", RL_PARAM_REAL, RL_PARAM_REQUIRED, 0.0, 0.0, "0.5", NULL,
     "Required, and with a default."},
#endif
};

static const rl_plugin_descriptor_t env_descriptor = {
    RL_ABI_VERSION_INIT,
    "broken_env",
    "Broken env",
    "1.0.0",
    RL_PLUGIN_ENVIRONMENT,
    "Test plugin: a two-state MDP, built with one mistake.",
    NULL,
    0};

static const rl_plugin_descriptor_t agent_descriptor = {
#ifdef FLAW_DESCRIPTOR_ABI
    {2, 0, 0},
#else
    RL_ABI_VERSION_INIT,
#endif
    "broken_agent",
    "Broken agent",
    "1.0.0",
    RL_PLUGIN_AGENT,
    "Test plugin: always action 0, built with one mistake.",
    kParams,
    sizeof kParams / sizeof kParams[0]};

/* ------------------------------------------------------------------ factory */

static uint32_t count(const rl_plugin_factory_t* factory) {
  (void)factory;
  return 2;
}

static const rl_plugin_descriptor_t* get_descriptor(const rl_plugin_factory_t* factory,
                                                    uint32_t index) {
  (void)factory;
  return index == 0 ? &env_descriptor : index == 1 ? &agent_descriptor : NULL;
}

static rl_status_t create_env(const rl_plugin_factory_t* factory, const char* id,
                              const rl_params_t* params, const rl_host_t* host, rl_env_t** out,
                              rl_error_t* err) {
  mdp* self;
  (void)factory;
  (void)params;
  (void)host;
  if (strcmp(id, env_descriptor.id) != 0) {
    fail(err, "unknown environment id");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  self = calloc(1, sizeof *self);
  if (self == NULL) {
    fail(err, "out of memory");
    return RL_STATUS_INTERNAL;
  }
  self->env.descriptor = &env_descriptor;
  self->env.data = self;
  self->env.destroy = env_destroy;
  self->env.observation_space = observation_space;
  self->env.action_space = action_space;
  self->env.reset = reset;
  self->env.step = step;
  self->env.episode_metrics = episode_metrics;
  self->env.get_extension = env_get_extension;
#ifdef NULL_ENV
  self->env.NULL_ENV = NULL;
#endif
  *out = &self->env;
  return RL_STATUS_OK;
}

static rl_status_t create_agent(const rl_plugin_factory_t* factory, const char* id,
                                const rl_params_t* params, const rl_space_t* observation_space,
                                const rl_space_t* action_space, const rl_host_t* host,
                                uint64_t seed, rl_agent_t** out, rl_error_t* err) {
  first_action* self;
  (void)factory;
  (void)params;
  (void)host;
  (void)seed;
  if (strcmp(id, agent_descriptor.id) != 0) {
    fail(err, "unknown agent id");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  if (observation_space->kind != RL_SPACE_DISCRETE || action_space->kind != RL_SPACE_DISCRETE) {
    fail(err, "needs discrete observation and action spaces");
    return RL_STATUS_INVALID_ARGUMENT;
  }
  self = calloc(1, sizeof *self);
  if (self == NULL) {
    fail(err, "out of memory");
    return RL_STATUS_INTERNAL;
  }
  self->states = observation_space->n;
  self->agent.descriptor = &agent_descriptor;
  self->agent.data = self;
  self->agent.destroy = agent_destroy;
  self->agent.begin_episode = begin_episode;
  self->agent.act = act;
  self->agent.observe = observe;
  self->agent.end_episode = end_episode;
  self->agent.get_extension = agent_get_extension;
#ifdef NULL_AGENT
  self->agent.NULL_AGENT = NULL;
#endif
  *out = &self->agent;
  return RL_STATUS_OK;
}

static rl_plugin_factory_t factory = {count, get_descriptor, create_env, create_agent};

MAYBE_UNUSED static const void* get_factory(const char* factory_id) {
#ifdef NULL_FACTORY
  factory.NULL_FACTORY = NULL;
#endif
  return factory_id != NULL && strcmp(factory_id, RL_PLUGIN_FACTORY_ID) == 0 ? &factory : NULL;
}

#ifdef NULL_ENTRY
RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {RL_ABI_VERSION_INIT, NULL};
#else
RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {RL_ABI_VERSION_INIT, get_factory};
#endif
