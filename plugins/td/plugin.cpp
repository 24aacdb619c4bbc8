// Exports the TD control agents `sarsa`, `q_learning` and `expected_sarsa`.
#include "config.hpp"
#include "expected_sarsa.hpp"
#include "q_learning.hpp"
#include "sarsa.hpp"

namespace {

using rl::td::Config;

const auto kSarsa = rl::sdk::agent_descriptor<Config::schema>(
    "sarsa", "Sarsa", "1.0.0", "On-policy TD control with an ε-greedy policy (S&B 6.4).");
const auto kQLearning = rl::sdk::agent_descriptor<Config::schema>(
    "q_learning", "Q-learning", "1.0.0",
    "Off-policy TD control, ε-greedy behaviour, greedy target (S&B 6.5).");
const auto kExpectedSarsa = rl::sdk::agent_descriptor<Config::schema>(
    "expected_sarsa", "Expected Sarsa", "1.0.0",
    "TD control bootstrapping from the ε-greedy expectation of Q (S&B 6.6).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::td::Sarsa>(&kSarsa),
              rl::sdk::agent_plugin<rl::td::QLearning>(&kQLearning),
              rl::sdk::agent_plugin<rl::td::ExpectedSarsa>(&kExpectedSarsa))
