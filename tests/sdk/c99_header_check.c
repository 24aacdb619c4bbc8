/* Compiled with -std=c99 -pedantic -Werror: the contract is plain C. */
#include <rl/plugin.h>

static const rl_param_spec_t params[] = {
    {"alpha", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0.0, 1.0, "0.1", 0, "step size"},
};

const rl_plugin_descriptor_t rl_c99_check_descriptor = {
    RL_ABI_VERSION_INIT, "c99_check",    "C99 check", "1.0.0",
    RL_PLUGIN_AGENT,     "header check", params,      sizeof params / sizeof params[0]};
