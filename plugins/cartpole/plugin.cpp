// Exports the environment `cartpole`.
#include "cartpole.hpp"

namespace {

const auto kCartPole = rl::sdk::env_descriptor<rl::cartpole::Config::schema>(
    "cartpole", "CartPole-v1", "1.0.0",
    "Gymnasium's CartPole-v1: balance a pole on a cart by pushing it left (0) or right (1).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::cartpole::CartPole>(&kCartPole))
