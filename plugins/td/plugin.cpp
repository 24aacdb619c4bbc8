// Exports the TD control agents `sarsa`, `q_learning`, `expected_sarsa` and
// `double_q_learning`.
#include "config.hpp"
#include "double_q_learning.hpp"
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
const auto kDoubleQLearning = rl::sdk::agent_descriptor<Config::schema>(
    "double_q_learning", "Double Q-learning", "1.0.0",
    "Two tables, each updated towards the other's value of its own greedy action; ε-greedy in "
    "Q1 + Q2 (S&B 6.7).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::td::Sarsa>(&kSarsa),
              rl::sdk::agent_plugin<rl::td::QLearning>(&kQLearning),
              rl::sdk::agent_plugin<rl::td::ExpectedSarsa>(&kExpectedSarsa),
              rl::sdk::agent_plugin<rl::td::DoubleQLearning>(&kDoubleQLearning))
