// Network shapes from the agents' parameters (`hidden`, `activation`).
#pragma once

#include <cstdint>
#include <rl/nn/mlp.hpp>
#include <string>
#include <vector>

namespace rl::pg {

// {inputs, hidden..., outputs} for an Mlp.
using nn::layer_sizes;

// The widths of a `hidden` INT_LIST parameter, each checked to be in 1..65536.
std::vector<int> hidden_widths(const std::vector<int64_t>& hidden, const char* agent);

// "relu" or "tanh".
nn::Activation activation_named(const std::string& name);

}  // namespace rl::pg
