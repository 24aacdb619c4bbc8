// The k-armed bandit (S&B chapter 2): one state, k actions. One episode is
// one independent run of the testbed: reset(seed) draws fresh q*(a), and the
// episode lasts `steps` steps (the last one truncated).
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <vector>

#include "config.hpp"

namespace rl::bandit {

class Bandit final : public sdk::Env,
                     public sdk::DiscreteEnv,
                     public sdk::AnsiRender,
                     public sdk::Checkpointable {
 public:
  explicit Bandit(const Config& config);
  Bandit(const sdk::Params& params, const sdk::Host& host);

  // sdk::Env: the observation is always 0.
  sdk::Space observation_space() const override { return sdk::Space::discrete(1); }
  sdk::Space action_space() const override {
    return sdk::Space::discrete(static_cast<uint64_t>(config_.arms));
  }
  void reset(uint64_t seed, std::span<double> observation) override {
    reset(seed);
    observation[0] = 0.0;
  }
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    observation[0] = 0.0;
    return step(static_cast<uint32_t>(action[0]));
  }
  // sdk::DiscreteEnv
  sdk::StepResult step_discrete(uint64_t action, uint64_t& state) override {
    state = 0;
    return step(static_cast<uint32_t>(action));
  }
  // success and last_reward: whether the arm of the last step was an
  // optimal one, and its reward (averaged over episodes: the end points of
  // S&B figures 2.2–2.5); mean_reward, optimal_action (fraction of steps on an arm of largest
  // q*), regret (Σ_t max_a q*(a) − q*(A_t), the expected regret of the
  // actions taken), final_reward and final_optimal_action (the same over
  // the last final_window steps).
  void episode_metrics(std::vector<sdk::Metric>& out) const override;

  // The same without spans, for tests.
  void reset(uint64_t seed);
  sdk::StepResult step(uint32_t action);
  const std::vector<double>& q_star() const { return q_star_; }
  uint32_t best_arm() const { return best_; }

  // sdk::AnsiRender: q*(a) per arm, the best marked, and the counters.
  std::string render_ansi() const override;

  // sdk::Checkpointable
  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;

  const Config& config() const { return config_; }

 private:
  void find_best();
  double draw_reward(uint32_t action);

  Config config_;
  sdk::Rng rng_;
  std::vector<double> q_star_;
  uint32_t best_ = 0;
  int64_t t_ = 0;  // steps taken in this episode
  double reward_sum_ = 0.0, regret_ = 0.0, final_reward_sum_ = 0.0;
  int64_t optimal_ = 0, final_optimal_ = 0;
  double last_reward_ = 0.0;
  uint8_t last_optimal_ = 0;
};

}  // namespace rl::bandit
