// Expected Sarsa (S&B section 6.6): the Q-learning update with the maximum
// over next actions replaced by the expectation under the ε-greedy policy.
#pragma once

#include <rl/tabular/control_agent.hpp>

#include "config.hpp"

namespace rl::td {

// The per-step updates are defined in the class, so that they inline into
// the SDK's calls (they run once per step).
class ExpectedSarsa final : public tabular::ControlAgent {
 public:
  ExpectedSarsa(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
                const sdk::Host& host, uint64_t seed);

  // "Q(S, A) ← Q(S, A) + α [R + γ Σ_a π(a|S') Q(S', a) − Q(S, A)]"   (S&B eq. 6.9),
  // π the ε-greedy policy being followed.
  void observe_discrete(const sdk::DiscreteTransition& transition) override {
    const uint64_t s = s_, a = a_;
    const double r = transition.reward;
    // The expectation at a terminal state is 0; a truncated episode bootstraps.
    const double expected_q_next = transition.terminated ? 0.0
                                                         : tabular::epsilon_greedy_expectation(
                                                               q_, transition.next_state, epsilon_);
    const double td_error = r + gamma_ * expected_q_next - q_(s, a);
    q_(s, a) += alpha_.next(s * q_.actions() + a) * td_error;
    record_error(td_error);
  }
};

}  // namespace rl::td
