// Exports the agent `linear_td`.
#include "linear_td_agent.hpp"

namespace {

const auto kLinearTd = rl::sdk::agent_descriptor<rl::linear_td::Config::schema>(
    "linear_td", "Linear TD", "1.0.0",
    "Semi-gradient SARSA / Q-learning with linear features (tile coding, polynomial, Fourier, "
    "RBF), or LSTD policy evaluation.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::linear_td::LinearTdAgent>(&kLinearTd))
