#include "q_learning.hpp"

namespace rl::td {

QLearning::QLearning(const sdk::Params& params, const sdk::Space& observation,
                     const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : ControlAgent("q_learning", "mean_abs_td_error",
                   tabular::ControlParams::read("q_learning", params, host), observation, action,
                   seed) {}

// "Take action A, observe R, S';
//  Q(S, A) ← Q(S, A) + α [R + γ max_a Q(S', a) − Q(S, A)]"   (S&B eq. 6.8)
void QLearning::observe_discrete(const sdk::DiscreteTransition& transition) {
  const uint64_t s = s_, a = a_;
  const double r = transition.reward;
  // max_a Q(terminal, a) = 0; a truncated episode still bootstraps from Q(S', ·).
  const double max_q_next =
      transition.terminated ? 0.0 : q_.max(transition.next_state);
  const double td_error = r + gamma_ * max_q_next - q_(s, a);
  q_(s, a) += alpha_.next(s * q_.actions() + a) * td_error;
  record_error(td_error);
}

}  // namespace rl::td
