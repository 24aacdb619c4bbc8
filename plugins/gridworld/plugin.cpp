// Exports the `gridworld` environment (its parameters: config.hpp).
#include "gridworld_env.hpp"

namespace {

const auto kGridWorld = rl::sdk::env_descriptor<rl::gridworld::Parameters::schema>(
    "gridworld", "Grid world", "1.0.0",
    "A grid of free cells, walls, traps and targets; presets for the lecture's 3x3 world, "
    "FrozenLake and CliffWalking.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::gridworld::GridWorld>(&kGridWorld))
