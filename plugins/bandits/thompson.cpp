#include "thompson.hpp"

#include <cmath>
#include <string>

namespace rl::bandits {

double gamma_sample(sdk::Rng& rng, double shape) {
  if (shape < 1.0) {
    const double u = 1.0 - rng.uniform();  // in (0, 1]
    return gamma_sample(rng, shape + 1.0) * std::pow(u, 1.0 / shape);
  }
  const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x, v;
    do {
      x = rng.normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = 1.0 - rng.uniform();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
    if (std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

double beta_sample(sdk::Rng& rng, double a, double b) {
  const double x = gamma_sample(rng, a), y = gamma_sample(rng, b);
  return x / (x + y);
}

Thompson::Thompson(const sdk::Params& params, const sdk::Space& observation,
                   const sdk::Space& action, const sdk::Host&, uint64_t seed)
    : BanditAgent("thompson", observation, action, seed),
      config_(ThompsonConfig::schema.read(params, "thompson")),
      theta_(k_, 0.0) {
  start_run();
}

void Thompson::start_run() {
  const bool beta = config_.prior == Prior::Beta;
  x_.assign(k_, beta ? config_.prior_alpha : 0.0);
  y_.assign(k_, beta ? config_.prior_beta : 0.0);
}

double Thompson::posterior_mean(uint64_t a) const {
  if (config_.prior == Prior::Beta) return x_[a] / (x_[a] + y_[a]);
  const double s0 = config_.prior_std * config_.prior_std,
               s = config_.noise_std * config_.noise_std;
  const double tau = 1.0 / s0 + x_[a] / s;
  return (config_.prior_mean / s0 + y_[a] / s) / tau;
}

uint64_t Thompson::select(bool explore) {
  for (uint64_t a = 0; a < k_; ++a) {
    if (!explore) {
      theta_[a] = posterior_mean(a);
    } else if (config_.prior == Prior::Beta) {
      theta_[a] = beta_sample(rng_, x_[a], y_[a]);
    } else {
      const double s0 = config_.prior_std * config_.prior_std;
      const double tau = 1.0 / s0 + x_[a] / (config_.noise_std * config_.noise_std);
      theta_[a] = rng_.normal(posterior_mean(a), 1.0 / std::sqrt(tau));
    }
  }
  return argmax(theta_);
}

void Thompson::update(uint64_t a, double reward) {
  if (config_.prior == Prior::Gaussian) {
    x_[a] += 1.0;     // N(a)
    y_[a] += reward;  // ΣR
    return;
  }
  if (!(reward >= 0.0 && reward <= 1.0))
    throw sdk::invalid_argument("thompson: prior = \"beta\" needs rewards in [0, 1]; got " +
                                sdk::format_number(reward) +
                                " (use prior = \"gaussian\" for other rewards)");
  x_[a] += reward;        // α(A) += R
  y_[a] += 1.0 - reward;  // β(A) += 1 − R
}

}  // namespace rl::bandits
