// The `linear_td` agent: a linear q̂(s, a, w) = w_a · x(s) over one of the
// feature families of rl::features, learned by semi-gradient SARSA or
// Q-learning with ε-greedy actions, or a linear v̂(s, w) = w · x(s) of the
// uniformly random policy estimated by incremental LSTD (S&B §9.8).
//
// Discrete actions, box observations. SARSA chooses A' in observe() (before
// the update, as in the pseudocode) and plays it at the next act(); on a
// truncation the episode ends with that bootstrapped update.
#pragma once

#include <memory>
#include <optional>
#include <rl/features/feature_vector.hpp>
#include <rl/features/incremental_lstd.hpp>
#include <rl/features/linear_q.hpp>
#include <rl/sdk.hpp>

#include "config.hpp"

namespace rl::linear_td {

class LinearTdAgent : public sdk::Agent, public sdk::Checkpointable, public sdk::TrainingMetrics {
 public:
  LinearTdAgent(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
                const sdk::Host& host, uint64_t seed);
  LinearTdAgent(const Config& config, const sdk::Space& observation, const sdk::Space& action,
                uint64_t seed);

  void begin_episode(bool training) override;
  void act(std::span<const double> observation, bool explore, std::span<double> action) override;
  void observe(const sdk::Transition& transition) override;
  void end_episode(rl_episode_end_t reason) override;

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  // epsilon, episodes, steps, mean_abs_td_error (last training episode),
  // v_start (max_a q̂ or v̂ at the last episode's first state), weight_norm.
  void training_metrics(std::vector<sdk::Metric>& out) const override;

  const Config& config() const { return config_; }
  const features::Features& features() const { return *features_; }
  // Control methods: the action values; LSTD: not used.
  const features::LinearQ& q() const { return q_; }
  // LSTD: v̂(s) = w · x(s); control: max_a q̂(s, a).
  double value(std::span<const double> observation) const;
  double epsilon() const { return config_.schedule().at(episodes_); }

 private:
  size_t epsilon_greedy(const features::FeatureVector& x);

  Config config_;
  size_t actions_;
  std::unique_ptr<features::Features> features_;
  features::LinearQ q_;
  std::optional<features::IncrementalLSTD> lstd_;
  sdk::Rng rng_;

  // Counters
  uint64_t episodes_ = 0;  // training episodes begun
  uint64_t steps_ = 0;     // training transitions observed

  // Within an episode
  bool training_ = false;
  bool first_step_ = true;
  features::FeatureVector x_, x_next_;
  size_t a_ = 0;
  std::optional<size_t> a_next_;  // SARSA's A', chosen in observe()
  double episode_abs_td_error_ = 0.0;
  uint64_t episode_updates_ = 0;
  double last_mean_abs_td_error_ = 0.0;
  double v_start_ = 0.0;
  mutable features::FeatureVector scratch_;
};

}  // namespace rl::linear_td
