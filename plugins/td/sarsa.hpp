// Sarsa (on-policy TD control) for estimating Q ≈ q* (S&B section 6.4).
#pragma once

#include <rl/tabular/control_agent.hpp>

namespace rl::td {

class Sarsa final : public tabular::ControlAgent {
 public:
  Sarsa(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
        const sdk::Host& host, uint64_t seed);

  void begin_episode(bool training) override;
  uint64_t act_discrete(uint64_t s, bool explore) override;
  void observe_discrete(const sdk::DiscreteTransition& transition) override;

 private:
  // A' chosen from S' during the last update, taken by the next act.
  bool has_next_ = false;
  uint64_t next_s_ = 0, next_a_ = 0;
};

}  // namespace rl::td
