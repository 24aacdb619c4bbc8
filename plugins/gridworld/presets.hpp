// Named grid worlds: the lecture's 3x3 world and Gymnasium's FrozenLake and
// CliffWalking, with their usual rules.
#pragma once

#include <string>

#include "config.hpp"

namespace rl::gridworld {

// Throws sdk::invalid_argument for an unknown name.
Config preset(const std::string& name);

}  // namespace rl::gridworld
