#include <rl/nn/returns.hpp>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::nn {

void discounted_returns(std::span<const double> rewards, double gamma, double bootstrap,
                        std::span<double> out) {
  if (out.size() != rewards.size())
    throw sdk::invalid_argument("discounted_returns: output has " + std::to_string(out.size()) +
                                " elements for " + std::to_string(rewards.size()) + " rewards");
  double g = bootstrap;
  for (size_t t = rewards.size(); t-- > 0;) {
    g = rewards[t] + gamma * g;  // G_t = R_{t+1} + γ G_{t+1}
    out[t] = g;
  }
}

void gae(std::span<const double> rewards, std::span<const double> values, double last_value,
         double gamma, double lambda, std::span<double> advantages) {
  if (values.size() != rewards.size() || advantages.size() != rewards.size())
    throw sdk::invalid_argument("gae: rewards, values and advantages need the same length (" +
                                std::to_string(rewards.size()) + ", " +
                                std::to_string(values.size()) + ", " +
                                std::to_string(advantages.size()) + ")");
  double a = 0.0;
  for (size_t t = rewards.size(); t-- > 0;) {
    const double v_next = t + 1 < rewards.size() ? values[t + 1] : last_value;
    const double td_error = rewards[t] + gamma * v_next - values[t];  // δ_t
    a = td_error + gamma * lambda * a;                                // A_t = δ_t + γλ A_{t+1}
    advantages[t] = a;
  }
}

}  // namespace rl::nn
