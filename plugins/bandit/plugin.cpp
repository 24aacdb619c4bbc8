// Exports the `bandit` environment (its parameters: config.hpp).
#include "bandit_env.hpp"

namespace {

const auto kBandit = rl::sdk::env_descriptor<rl::bandit::Config::schema>(
    "bandit", "k-armed bandit", "1.0.0",
    "The k-armed testbed of S&B chapter 2: gaussian or bernoulli arms, stationary or a random "
    "walk; one episode is one run with fresh q*.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::bandit::Bandit>(&kBandit))
