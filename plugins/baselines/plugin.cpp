// Exports the baseline agents `random` and `constant`.
#include "config.hpp"
#include "constant_agent.hpp"
#include "random_agent.hpp"

namespace {

const auto kRandom = rl::sdk::agent_descriptor<rl::baselines::RandomConfig::schema>(
    "random", "Random", "1.0.0", "Uniformly random actions (discrete or bounded box).");
const auto kConstant = rl::sdk::agent_descriptor<rl::baselines::ConstantConfig::schema>(
    "constant", "Constant", "1.0.0", "Always the action given in its parameters.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::baselines::RandomAgent>(&kRandom),
              rl::sdk::agent_plugin<rl::baselines::ConstantAgent>(&kConstant))
