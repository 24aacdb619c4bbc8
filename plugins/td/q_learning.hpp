// Q-learning (off-policy TD control) for estimating π ≈ π* (S&B section 6.5).
#pragma once

#include <rl/tabular/control_agent.hpp>

namespace rl::td {

class QLearning final : public tabular::ControlAgent {
 public:
  QLearning(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
            const sdk::Host& host, uint64_t seed);

  // Acting is the base's: "Choose A from S using policy derived from Q (ε-greedy)".
  void observe_discrete(const sdk::DiscreteTransition& transition) override;
};

}  // namespace rl::td
