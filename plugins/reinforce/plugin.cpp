// Exports the agent `reinforce`.
#include "reinforce.hpp"

namespace {

const auto kReinforce = rl::sdk::agent_descriptor<rl::pg::ReinforceConfig::schema>(
    "reinforce", "REINFORCE", "1.0.0",
    "Monte Carlo policy gradient (S&B 13.3), softmax or Gaussian, optional learned baseline "
    "(13.4).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::pg::Reinforce>(&kReinforce))
