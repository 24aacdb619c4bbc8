// Exports the `maximization_bias` environment (its parameters: maximization_bias.hpp).
#include "maximization_bias.hpp"

namespace {

const auto kMaximizationBias = rl::sdk::env_descriptor<rl::maximization_bias::Config::schema>(
    "maximization_bias", "Maximization-bias MDP", "1.0.0",
    "S&B example 6.7: right from A ends with 0; left leads to B, whose actions end with "
    "N(-0.1, 1).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::maximization_bias::MaximizationBias>(&kMaximizationBias))
