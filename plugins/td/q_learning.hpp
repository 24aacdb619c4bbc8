// Q-learning (off-policy TD control) for estimating π ≈ π* (S&B section 6.5).
#pragma once

#include <rl/tabular/control_agent.hpp>

#include "config.hpp"

namespace rl::td {

// The per-step updates are defined in the class, so that they inline into
// the SDK's calls (they run once per step).
class QLearning final : public tabular::ControlAgent {
 public:
  QLearning(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
            const sdk::Host& host, uint64_t seed);

  // Acting is the base's: "Choose A from S using policy derived from Q (ε-greedy)".
  // "Take action A, observe R, S';
  //  Q(S, A) ← Q(S, A) + α [R + γ max_a Q(S', a) − Q(S, A)]"   (S&B eq. 6.8)
  void observe_discrete(const sdk::DiscreteTransition& transition) override {
    const uint64_t s = s_, a = a_;
    const double r = transition.reward;
    // max_a Q(terminal, a) = 0; a truncated episode still bootstraps from Q(S', ·).
    const double max_q_next = transition.terminated ? 0.0 : q_.max(transition.next_state);
    const double td_error = r + gamma_ * max_q_next - q_(s, a);
    q_(s, a) += alpha_.next(s * q_.actions() + a) * td_error;
    record_error(td_error);
  }
};

}  // namespace rl::td
