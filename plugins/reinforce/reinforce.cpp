#include "reinforce.hpp"

#include <cmath>
#include <rl/nn/returns.hpp>
#include <utility>

namespace rl::pg {

void ReinforceConfig::validate() const {
  schema.check(*this, "reinforce");
  PolicyGradientParams::validate("reinforce");
  for (const auto& [name, x] : {std::pair{"lr", lr}, std::pair{"baseline_lr", baseline_lr}})
    if (!(x > 0.0) || !std::isfinite(x))
      sdk::bad_param("reinforce", name, x, "must be a finite number > 0");
}

namespace {

const ReinforceConfig& checked(const ReinforceConfig& c, const sdk::Space& observation) {
  c.validate();
  if (!observation.is_box())
    throw sdk::invalid_argument(
        "reinforce: the observation space is discrete; this agent needs a box of real features");
  return c;
}

}  // namespace

Reinforce::Reinforce(const sdk::Params& params, const sdk::Space& observation,
                     const sdk::Space& action, const sdk::Host&, uint64_t seed)
    : Reinforce(ReinforceConfig::schema.read(params, "reinforce"), observation, action, seed) {}

Reinforce::Reinforce(const ReinforceConfig& config, const sdk::Space& observation,
                     const sdk::Space& action, uint64_t seed)
    : config_(checked(config, observation)),
      rng_(seed),
      policy_(observation, action, config_.hidden, nn_activation(config_.activation), config_.lr,
              config_.optimizer, config_.log_std_init, rng_),
      observation_size_(static_cast<int>(observation.size())),
      raw_size_(policy_.raw_size()) {
  if (config_.baseline)
    v_.emplace(observation_size_, config_.hidden, nn_activation(config_.activation),
               config_.baseline_lr, config_.optimizer, rng_);
  raw_now_.resize(static_cast<size_t>(raw_size_));
  last_state_.resize(static_cast<size_t>(observation_size_));
}

void Reinforce::begin_episode(bool training) {
  training_ = training;
  states_.clear();
  raws_.clear();
  rewards_.clear();
  last_terminated_ = false;
}

void Reinforce::act(std::span<const double> observation, bool explore, std::span<double> action) {
  policy_.act(observation, explore, rng_, raw_now_, action);
  if (training_) {
    states_.insert(states_.end(), observation.begin(), observation.end());
    raws_.insert(raws_.end(), raw_now_.begin(), raw_now_.end());
  }
}

void Reinforce::observe(const sdk::Transition& t) {
  rewards_.push_back(t.reward);
  last_state_.assign(t.next_observation.begin(), t.next_observation.end());
  last_terminated_ = t.terminated;
  ++steps_;
}

void Reinforce::end_episode(rl_episode_end_t reason) {
  // An aborted episode is incomplete: its returns are unknown, so no update.
  if (training_ && reason != RL_EPISODE_ABORTED && !rewards_.empty()) learn_from_episode();
  if (training_) ++episodes_;
  training_ = false;
}

void Reinforce::learn_from_episode() {
  const size_t T = rewards_.size();
  const Eigen::Map<const Mat> S(states_.data(), observation_size_, static_cast<nn::Index>(T));
  const Eigen::Map<const Mat> A(raws_.data(), raw_size_, static_cast<nn::Index>(T));

  // G_t = R_{t+1} + γ G_{t+1}; G_T = 0 at a terminal state, v̂(S_T) after a cut.
  const double bootstrap = (!last_terminated_ && v_) ? v_->value(last_state_) : 0.0;
  returns_.resize(T);
  nn::discounted_returns(rewards_, config_.gamma, bootstrap, returns_);

  // δ_t = G_t − v̂(S_t, w) with the baseline (S&B §13.4), else G_t.
  deltas_ = returns_;
  if (v_) {
    baseline_values_.resize(T);
    v_->values(S, baseline_values_);
    for (size_t t = 0; t < T; ++t) deltas_[t] -= baseline_values_[t];
    value_loss_ = v_->update(S, returns_);
  }
  if (config_.normalize_returns && T > 1) {
    double mean = 0.0, var = 0.0;
    for (double d : deltas_) mean += d;
    mean /= static_cast<double>(T);
    for (double d : deltas_) var += (d - mean) * (d - mean);
    const double sd = std::sqrt(var / static_cast<double>(T));
    for (double& d : deltas_) d = (d - mean) / (sd + 1e-8);
  }
  weights_.resize(T);
  double gamma_t = 1.0;
  for (size_t t = 0; t < T; ++t) {
    weights_[t] = (config_.discount_gradient ? gamma_t : 1.0) * deltas_[t];
    gamma_t *= config_.gamma;
  }
  const PolicyStepStats stats = policy_.update(S, A, weights_, config_.entropy_coef);
  policy_loss_ = stats.loss;
  entropy_ = stats.entropy;
  ++updates_;
}

void Reinforce::save(sdk::ByteWriter& out) const {
  out.string("reinforce/1");
  out.rng(rng_);
  policy_.save(out);
  if (v_) v_->save(out);
  out.pod(episodes_);
  out.pod(updates_);
  out.pod(steps_);
  out.pod(policy_loss_);
  out.pod(value_loss_);
  out.pod(entropy_);
}

void Reinforce::load(sdk::ByteReader& in) {
  if (in.string() != "reinforce/1")
    throw sdk::invalid_argument("checkpoint: not a reinforce/1 agent state");
  in.rng(rng_);
  policy_.load(in);
  if (v_) v_->load(in);
  in.pod(episodes_);
  in.pod(updates_);
  in.pod(steps_);
  in.pod(policy_loss_);
  in.pod(value_loss_);
  in.pod(entropy_);
}

void Reinforce::training_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"policy_loss", policy_loss_});
  out.push_back({"value_loss", value_loss_});
  out.push_back({"entropy", entropy_});
  out.push_back({"episodes", static_cast<double>(episodes_)});
  out.push_back({"updates", static_cast<double>(updates_)});
}

}  // namespace rl::pg
