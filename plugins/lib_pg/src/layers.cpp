#include <rl/pg/layers.hpp>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::pg {

std::vector<int> hidden_widths(const std::vector<int64_t>& hidden, const char* agent) {
  std::vector<int> widths;
  for (size_t i = 0; i < hidden.size(); ++i) {
    if (hidden[i] < 1 || hidden[i] > 1 << 16)
      throw sdk::invalid_argument(std::string(agent) + ": 'hidden' has width " +
                                  std::to_string(hidden[i]) + " at position " + std::to_string(i) +
                                  "; every layer needs 1 to 65536 units");
    widths.push_back(static_cast<int>(hidden[i]));
  }
  return widths;
}

nn::Activation activation_named(const std::string& name) {
  if (name == "tanh") return nn::Activation::tanh;
  if (name == "relu") return nn::Activation::relu;
  throw sdk::invalid_argument("'activation' is \"" + name + "\"; allowed: \"relu\", \"tanh\"");
}

}  // namespace rl::pg
