#include "gradient_bandit.hpp"

#include <algorithm>
#include <cmath>

namespace rl::bandits {

GradientBandit::GradientBandit(const sdk::Params& params, const sdk::Space& observation,
                               const sdk::Space& action, const sdk::Host&, uint64_t seed)
    : BanditAgent("gradient_bandit", observation, action, seed),
      config_(GradientBanditConfig::schema.read(params, "gradient_bandit")),
      h_(k_, 0.0),
      pi_(k_, 1.0 / static_cast<double>(k_)),
      average_(k_, 0.0) {
  if (!(config_.alpha > 0.0))
    sdk::bad_param("gradient_bandit", "alpha", config_.alpha, "would never learn; needs alpha > 0");
}

void GradientBandit::start_run() {
  h_.assign(k_, 0.0);  // H_1(a) = 0: all actions equally likely
  pi_.assign(k_, 1.0 / static_cast<double>(k_));
  average_.assign(k_, 0.0);
}

void GradientBandit::softmax() {
  const double top = *std::max_element(h_.begin(), h_.end());  // for numerical range only
  double sum = 0.0;
  for (uint64_t a = 0; a < k_; ++a) sum += pi_[a] = std::exp(h_[a] - top);
  for (double& p : pi_) p /= sum;
}

uint64_t GradientBandit::select(bool explore) {
  if (!explore) return argmax(h_);
  const double u = rng_.uniform();
  double cumulative = 0.0;
  for (uint64_t a = 0; a + 1 < k_; ++a) {
    cumulative += pi_[a];
    if (u < cumulative) return a;
  }
  return k_ - 1;
}

void GradientBandit::update(uint64_t a, double reward) {
  double& mean = average_[0];
  // R̄_t: the mean of R_1 … R_{t−1}, and R̄_1 = R_1 (t_ counts R_t).
  const double baseline = !config_.baseline ? 0.0 : t_ == 1 ? reward : mean;
  mean += (reward - mean) / static_cast<double>(t_);
  const double step = config_.alpha * (reward - baseline);
  for (uint64_t b = 0; b < k_; ++b) h_[b] += step * ((b == a ? 1.0 : 0.0) - pi_[b]);  // eq. 2.12
  softmax();
}

}  // namespace rl::bandits
