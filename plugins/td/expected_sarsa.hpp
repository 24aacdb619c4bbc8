// Expected Sarsa (S&B section 6.6): the Q-learning update with the maximum
// over next actions replaced by the expectation under the ε-greedy policy.
#pragma once

#include <rl/tabular/control_agent.hpp>

namespace rl::td {

class ExpectedSarsa final : public tabular::ControlAgent {
 public:
  ExpectedSarsa(const sdk::Params& params, const sdk::Space& observation,
                const sdk::Space& action, const sdk::Host& host, uint64_t seed);

  void observe_discrete(const sdk::DiscreteTransition& transition) override;
};

}  // namespace rl::td
