// ε-greedy action-value method (S&B 2.2–2.6, box "A simple bandit
// algorithm"): sample averages or a constant step size α, initial estimates
// Q1 (optimistic values: S&B 2.6).
#pragma once

#include "bandit_agent.hpp"

namespace rl::bandits {

enum class StepSize { SampleAverage, Constant };
inline constexpr const char* kStepSizes[] = {"sample_average", "constant", nullptr};

struct EpsilonGreedyConfig {
  double epsilon;
  StepSize step_size;
  double alpha;
  double initial_q;

  static constexpr auto schema = sdk::schema<EpsilonGreedyConfig>(
      sdk::param("epsilon", &EpsilonGreedyConfig::epsilon, 0.1)
          .range(0, 1)
          .doc("Probability ε of a uniformly random arm (which may be the greedy one)."),
      sdk::param("step_size", &EpsilonGreedyConfig::step_size, StepSize::SampleAverage)
          .choices(kStepSizes)
          .doc("sample_average: 1/N(a) (eq. 2.3–2.4); constant: α (eq. 2.5)."),
      sdk::param("alpha", &EpsilonGreedyConfig::alpha, 0.1)
          .range(0, 1)
          .doc("The constant step size α (> 0) when step_size = \"constant\"."),
      sdk::param("initial_q", &EpsilonGreedyConfig::initial_q, 0.0)
          .range(-1e9, 1e9)
          .doc("Q1(a) for every arm (5 for the optimistic greedy method of figure 2.3)."));
};

class EpsilonGreedy final : public BanditAgent {
 public:
  EpsilonGreedy(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
                const sdk::Host& host, uint64_t seed);

  const std::vector<double>& q() const { return q_; }

 protected:
  void start_run() override;
  // A ← argmax_a Q(a) with probability 1 − ε, else a random action.
  uint64_t select(bool explore) override {
    if (explore && rng_.uniform() < config_.epsilon) return rng_.below(k_);
    return argmax(q_);
  }
  // N(A) ← N(A) + 1;  Q(A) ← Q(A) + step [R − Q(A)], step = 1/N(A) or α.
  void update(uint64_t a, double reward) override {
    n_[a] += 1.0;
    const double step = config_.step_size == StepSize::SampleAverage ? 1.0 / n_[a] : config_.alpha;
    q_[a] += step * (reward - q_[a]);
  }
  std::vector<std::vector<double>*> arrays() override { return {&q_, &n_}; }

 private:
  EpsilonGreedyConfig config_;
  std::vector<double> q_, n_;
};

}  // namespace rl::bandits
