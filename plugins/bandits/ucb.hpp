// Upper-confidence-bound action selection (S&B 2.7, eq. 2.10) with sample
// averages: A_t = argmax_a [Q_t(a) + c √(ln t / N_t(a))], an arm with
// N_t(a) = 0 being maximizing. With rewards in [0, 1], c = √2 is UCB1 (Auer,
// Cesa-Bianchi & Fischer 2002: Q + √(2 ln t / N)).
#pragma once

#include <cmath>

#include "bandit_agent.hpp"

namespace rl::bandits {

struct UcbConfig {
  double c;

  static constexpr auto schema = sdk::schema<UcbConfig>(
      sdk::param("c", &UcbConfig::c, 2.0)
          .range(0, 1e9)
          .doc("Degree of exploration c (2 in figure 2.4; 1.41421356 = √2 for UCB1)."));
};

class Ucb final : public BanditAgent {
 public:
  Ucb(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
      const sdk::Host& host, uint64_t seed);

  const std::vector<double>& q() const { return q_; }

 protected:
  void start_run() override;
  uint64_t select(bool explore) override {
    if (!explore) return argmax(q_);
    const double t = static_cast<double>(t_ + 1);  // this is step t = rewards seen + 1
    for (uint64_t a = 0; a < k_; ++a)
      bound_[a] = n_[a] == 0.0 ? INFINITY : q_[a] + config_.c * std::sqrt(std::log(t) / n_[a]);
    return argmax(bound_);
  }
  // Sample average: Q(A) ← Q(A) + [R − Q(A)] / N(A).
  void update(uint64_t a, double reward) override {
    n_[a] += 1.0;
    q_[a] += (reward - q_[a]) / n_[a];
  }
  std::vector<std::vector<double>*> arrays() override { return {&q_, &n_}; }

 private:
  UcbConfig config_;
  std::vector<double> q_, n_, bound_;
};

}  // namespace rl::bandits
