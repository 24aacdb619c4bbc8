// Network shapes: the layer sizes of an Mlp from the `hidden` parameter.
#pragma once

#include <rl/nn/mlp.hpp>

namespace rl::pg {

// {inputs, hidden..., outputs} for an Mlp.
using nn::layer_sizes;

}  // namespace rl::pg
