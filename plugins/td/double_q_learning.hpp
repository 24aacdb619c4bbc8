// Double Q-learning for estimating Q1 ≈ Q2 ≈ q* (S&B section 6.7, box
// "Double Q-learning"; van Hasselt 2010). Acting is the base's ε-greedy
// policy on its table q, which here holds Q1 + Q2 ("ε-greedy in Q1 + Q2").
#pragma once

#include <rl/tabular/control_agent.hpp>

#include "config.hpp"

namespace rl::td {

class DoubleQLearning final : public tabular::ControlAgent {
 public:
  DoubleQLearning(const sdk::Params& params, const sdk::Space& observation,
                  const sdk::Space& action, const sdk::Host& host, uint64_t seed);

  // "With 0.5 probability:
  //    Q1(S, A) ← Q1(S, A) + α [R + γ Q2(S', argmax_a Q1(S', a)) − Q1(S, A)]
  //  else:
  //    Q2(S, A) ← Q2(S, A) + α [R + γ Q1(S', argmax_a Q2(S', a)) − Q2(S, A)]"
  // Q(terminal, ·) = 0; a truncated episode still bootstraps.
  void observe_discrete(const sdk::DiscreteTransition& transition) override {
    const uint64_t s = s_, a = a_;
    const bool first = rng_.uniform() < 0.5;
    tabular::QTable& updated = first ? q1_ : q2_;
    const tabular::QTable& other = first ? q2_ : q1_;
    const uint64_t s_next = transition.next_state;
    const double target_q = transition.terminated ? 0.0 : other(s_next, updated.greedy(s_next));
    const double td_error = transition.reward + gamma_ * target_q - updated(s, a);
    updated(s, a) += alpha_.next(s * q_.actions() + a) * td_error;
    q_(s, a) = q1_(s, a) + q2_(s, a);  // the behaviour's table
    record_error(td_error);
  }

  // The base's state, then Q1 and Q2.
  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;

  const tabular::QTable& q1() const { return q1_; }
  const tabular::QTable& q2() const { return q2_; }

 private:
  tabular::QTable q1_, q2_;
};

}  // namespace rl::td
