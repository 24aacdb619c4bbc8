#include "bandit_env.hpp"

#include <algorithm>

namespace rl::bandit {

namespace {

const Config& validated(const Config& config) {
  config.validate();
  return config;
}

}  // namespace

Bandit::Bandit(const Config& config)
    : config_(validated(config)), q_star_(static_cast<size_t>(config.arms), 0.0) {}

Bandit::Bandit(const sdk::Params& params, const sdk::Host&)
    : Bandit(Config::schema.read(params, "bandit")) {}

void Bandit::reset(uint64_t seed) {
  rng_.reseed(seed);
  for (size_t a = 0; a < q_star_.size(); ++a) {
    if (config_.distribution == Distribution::Gaussian)
      q_star_[a] = rng_.normal(config_.mean, config_.q_std);  // q*(a) ~ N(mean, q_std²)
    else
      q_star_[a] = config_.probabilities ? (*config_.probabilities)[a] : rng_.uniform();
  }
  find_best();
  t_ = 0;
  reward_sum_ = regret_ = final_reward_sum_ = last_reward_ = 0.0;
  optimal_ = final_optimal_ = 0;
  last_optimal_ = 0;
}

void Bandit::find_best() {
  best_ = static_cast<uint32_t>(std::max_element(q_star_.begin(), q_star_.end()) - q_star_.begin());
}

double Bandit::draw_reward(uint32_t a) {
  if (config_.distribution == Distribution::Gaussian) return rng_.normal(q_star_[a], 1.0);
  return rng_.uniform() < q_star_[a] ? 1.0 : 0.0;
}

sdk::StepResult Bandit::step(uint32_t a) {
  const double reward = draw_reward(a);
  // Ties with the best arm count as optimal.
  const bool optimal = q_star_[a] >= q_star_[best_];
  ++t_;
  last_reward_ = reward;
  last_optimal_ = optimal;
  reward_sum_ += reward;
  regret_ += q_star_[best_] - q_star_[a];
  optimal_ += optimal;
  if (t_ > config_.steps - config_.final_window) {
    final_reward_sum_ += reward;
    final_optimal_ += optimal;
  }
  if (config_.walk_std > 0.0) {
    for (double& q : q_star_) q += rng_.normal(0.0, config_.walk_std);
    find_best();
  }
  return {reward, false, t_ >= config_.steps};
}

void Bandit::episode_metrics(std::vector<sdk::Metric>& out) const {
  const double t = static_cast<double>(std::max<int64_t>(t_, 1));
  const int64_t in_window = std::max<int64_t>(0, t_ - (config_.steps - config_.final_window));
  const double w = static_cast<double>(std::max<int64_t>(in_window, 1));
  out.push_back({"success", static_cast<double>(last_optimal_)});
  out.push_back({"last_reward", last_reward_});
  out.push_back({"mean_reward", reward_sum_ / t});
  out.push_back({"optimal_action", static_cast<double>(optimal_) / t});
  out.push_back({"regret", regret_});
  out.push_back({"final_reward", final_reward_sum_ / w});
  out.push_back({"final_optimal_action", static_cast<double>(final_optimal_) / w});
}

std::string Bandit::render_ansi() const {
  std::string out;
  for (size_t a = 0; a < q_star_.size(); ++a) {
    out += a == best_ ? "\x1b[1;32m*" : " ";
    out += " arm " + std::to_string(a) + ": q* = " + sdk::format_number(q_star_[a]);
    out += a == best_ ? "\x1b[0m\n" : "\n";
  }
  out += "step " + std::to_string(t_) + " of " + std::to_string(config_.steps) + ", mean reward " +
         sdk::format_number(t_ > 0 ? reward_sum_ / static_cast<double>(t_) : 0) + "\n";
  return out;
}

void Bandit::save(sdk::ByteWriter& out) const {
  out.vector(q_star_);
  out.rng(rng_);
  out.pod(t_);
  out.pod(reward_sum_);
  out.pod(regret_);
  out.pod(final_reward_sum_);
  out.pod(optimal_);
  out.pod(final_optimal_);
  out.pod(last_reward_);
  out.pod(last_optimal_);
}

void Bandit::load(sdk::ByteReader& in) {
  std::vector<double> q;
  in.vector(q, static_cast<int64_t>(q_star_.size()));
  sdk::Rng rng;
  in.rng(rng);
  const auto t = in.pod<int64_t>();
  if (t < 0 || t > config_.steps)
    throw sdk::Error(RL_STATUS_IO, "bandit checkpoint: corrupt step count " + std::to_string(t));
  const auto reward_sum = in.pod<double>();
  const auto regret = in.pod<double>();
  const auto final_reward_sum = in.pod<double>();
  const auto optimal = in.pod<int64_t>();
  const auto final_optimal = in.pod<int64_t>();
  const auto last_reward = in.pod<double>();
  const auto last_optimal = in.pod<uint8_t>();
  if (last_optimal > 1) throw sdk::Error(RL_STATUS_IO, "bandit checkpoint: corrupt flag");
  q_star_ = std::move(q);
  rng_ = rng;
  t_ = t;
  reward_sum_ = reward_sum;
  regret_ = regret;
  final_reward_sum_ = final_reward_sum;
  optimal_ = optimal;
  final_optimal_ = final_optimal;
  last_reward_ = last_reward;
  last_optimal_ = last_optimal;
  find_best();
}

}  // namespace rl::bandit
