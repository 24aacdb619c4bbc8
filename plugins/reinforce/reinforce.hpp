// `reinforce`: Monte Carlo policy gradient (Williams 1992; Sutton & Barto
// §13.3), optionally with a learned state-value baseline (§13.4).
//
// After each training episode S_0, A_0, R_1, …, S_T it computes the returns
// G_t = Σ_{k>t} γ^{k−t−1} R_k and takes one Adam step on each network:
//   δ_t = G_t − v̂(S_t, w)                           (δ_t = G_t without baseline)
//   w ← w + α_w (1/T) Σ_t δ_t ∇v̂(S_t, w)              (S&B §13.4)
//   θ ← θ + α_θ (1/T) Σ_t γ^t δ_t ∇ ln π(A_t|S_t, θ)  (S&B eq. 13.8)
// averaged over the episode. The factor γ^t of the book's pseudocode is kept
// only with `discount_gradient = true` (common practice drops it).
// After a truncation G is bootstrapped with v̂(S_T) when there is a baseline.
#pragma once

#include <memory>
#include <optional>
#include <rl/pg/stochastic_policy.hpp>
#include <rl/pg/value_function.hpp>
#include <rl/sdk.hpp>
#include <string>
#include <vector>

namespace rl::pg {

struct ReinforceConfig {
  std::vector<int> hidden{64, 64};
  std::string activation = "tanh";
  double lr = 1e-3;           // α_θ
  double baseline_lr = 1e-3;  // α_w
  double gamma = 0.99;
  bool baseline = false;
  double entropy_coef = 0.0;       // β: bonus β H(π(·|S_t)) added to the objective
  bool normalize_returns = false;  // standardise δ over the episode before the step
  bool discount_gradient = false;  // keep S&B's γ^t factor
  double log_std_init = 0.0;       // box actions: the Gaussian's initial log σ
  std::string optimizer = "adam";  // or "sgd"

  static ReinforceConfig from(const sdk::Params& params);
  void validate() const;
};

class Reinforce : public sdk::Agent, public sdk::Checkpointable, public sdk::TrainingMetrics {
 public:
  Reinforce(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
            const sdk::Host& host, uint64_t seed);
  Reinforce(const ReinforceConfig& config, const sdk::Space& observation, const sdk::Space& action,
            uint64_t seed);

  void begin_episode(bool training) override;
  void act(std::span<const double> observation, bool explore, std::span<double> action) override;
  void observe(const sdk::Transition& transition) override;
  void end_episode(rl_episode_end_t reason) override;

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  void training_metrics(std::vector<sdk::Metric>& out) const override;

  const ReinforceConfig& config() const { return config_; }

 private:
  void learn_from_episode();

  ReinforceConfig config_;
  sdk::Rng rng_;
  StochasticPolicy policy_;
  std::optional<ValueFunction> v_;
  int observation_size_, raw_size_;

  // The current episode: S_t, the raw A_t, R_{t+1}; S_T and whether it is terminal.
  bool training_ = false;
  std::vector<double> states_, raws_, rewards_, last_state_, raw_now_;
  bool last_terminated_ = false;
  std::vector<double> returns_, deltas_, weights_, baseline_values_;

  // Counters and the last update's figures.
  int64_t episodes_ = 0, updates_ = 0, steps_ = 0;
  double policy_loss_ = 0.0, value_loss_ = 0.0, entropy_ = 0.0;
};

}  // namespace rl::pg
