// Sarsa (on-policy TD control) for estimating Q ≈ q* (S&B section 6.4).
#pragma once

#include <rl/tabular/control_agent.hpp>

#include "config.hpp"

namespace rl::td {

// The per-step updates are defined in the class, so that they inline into
// the SDK's calls (they run once per step).
class Sarsa final : public tabular::ControlAgent {
 public:
  Sarsa(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
        const sdk::Host& host, uint64_t seed);

  void begin_episode(bool training) override;
  // "Choose A from S using policy derived from Q (e.g., ε-greedy)" — or, after
  // an update, "S ← S'; A ← A'": the action already chosen for S'.
  uint64_t act_discrete(uint64_t s, bool explore) override {
    const uint64_t a = (explore && has_next_ && s == next_s_) ? next_a_ : choose(s, explore);
    has_next_ = false;
    return remember(s, a);
  }
  // "Take action A, observe R, S'; choose A' from S' using policy derived from Q;
  //  Q(S, A) ← Q(S, A) + α [R + γ Q(S', A') − Q(S, A)]"   (S&B eq. 6.7)
  void observe_discrete(const sdk::DiscreteTransition& transition) override {
    const uint64_t s = s_, a = a_;
    const double r = transition.reward;
    double q_next = 0.0;           // Q(terminal, ·) = 0
    if (!transition.terminated) {  // a truncated episode still bootstraps from Q(S', A')
      next_s_ = transition.next_state;
      next_a_ = choose(next_s_, true);
      has_next_ = true;
      q_next = q_(next_s_, next_a_);
    }
    const double td_error = r + gamma_ * q_next - q_(s, a);
    q_(s, a) += alpha_.next(s * q_.actions() + a) * td_error;
    record_error(td_error);
  }

 private:
  // A' chosen from S' during the last update, taken by the next act.
  bool has_next_ = false;
  uint64_t next_s_ = 0, next_a_ = 0;
};

}  // namespace rl::td
