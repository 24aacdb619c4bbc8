// Exports the bandit agents `epsilon_greedy`, `ucb`, `gradient_bandit` and
// `thompson` (S&B chapter 2).
#include "epsilon_greedy.hpp"
#include "gradient_bandit.hpp"
#include "thompson.hpp"
#include "ucb.hpp"

namespace {

using namespace rl::bandits;

const auto kEpsilonGreedy = rl::sdk::agent_descriptor<EpsilonGreedyConfig::schema>(
    "epsilon_greedy", "ε-greedy bandit", "1.0.0",
    "Action values by sample averages or constant α, ε-greedy choice (S&B 2.4, 2.5, 2.6).");
const auto kUcb = rl::sdk::agent_descriptor<UcbConfig::schema>(
    "ucb", "Upper confidence bound", "1.0.0",
    "argmax_a Q(a) + c sqrt(ln t / N(a)) with sample averages (S&B 2.7, eq. 2.10; UCB1 at c = "
    "sqrt 2).");
const auto kGradientBandit = rl::sdk::agent_descriptor<GradientBanditConfig::schema>(
    "gradient_bandit", "Gradient bandit", "1.0.0",
    "Soft-max over preferences learnt by stochastic gradient ascent, with or without the "
    "average-reward baseline (S&B 2.8).");
const auto kThompson = rl::sdk::agent_descriptor<ThompsonConfig::schema>(
    "thompson", "Thompson sampling", "1.0.0",
    "Posterior sampling: Beta-Bernoulli, or Gaussian with known variance (S&B 2.10).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<EpsilonGreedy>(&kEpsilonGreedy),
              rl::sdk::agent_plugin<Ucb>(&kUcb),
              rl::sdk::agent_plugin<GradientBandit>(&kGradientBandit),
              rl::sdk::agent_plugin<Thompson>(&kThompson))
