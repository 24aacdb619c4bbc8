// Exports the agent `td3`.
#include "td3.hpp"

namespace {

const auto kTd3 = rl::sdk::agent_descriptor<rl::td3::Config::schema>(
    "td3", "TD3", "1.0.0",
    "Twin Delayed DDPG (Fujimoto et al. 2018) for box actions; ddpg = true for DDPG.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::td3::Td3>(&kTd3))
