// Thompson sampling (S&B 2.10; Russo et al. 2018, "A Tutorial on Thompson
// Sampling", algorithms 2 and 3): keep a posterior over each q*(a), draw one
// sample θ(a) from each, take argmax_a θ(a), update the posterior of A.
//   beta: Bernoulli rewards, prior Beta(α0, β0); after R: α(A) += R, β(A) += 1 − R.
//   gaussian: rewards N(q*(a), σ²) with σ known, prior N(μ0, σ0²); the posterior
//     N(μ, 1/τ) has τ = 1/σ0² + N/σ², μ = (μ0/σ0² + ΣR/σ²) / τ.
#pragma once

#include "bandit_agent.hpp"

namespace rl::bandits {

enum class Prior { Beta, Gaussian };
inline constexpr const char* kPriors[] = {"beta", "gaussian", nullptr};

struct ThompsonConfig {
  Prior prior;
  double prior_alpha, prior_beta;
  double prior_mean, prior_std, noise_std;

  static constexpr auto schema = sdk::schema<ThompsonConfig>(
      sdk::param("prior", &ThompsonConfig::prior, Prior::Gaussian)
          .choices(kPriors)
          .doc("beta: Beta-Bernoulli (rewards must lie in [0, 1]); gaussian: normal rewards of "
               "known standard deviation noise_std."),
      sdk::param("prior_alpha", &ThompsonConfig::prior_alpha, 1.0)
          .range(1e-9, 1e9)
          .doc("beta: α0 of the Beta(α0, β0) prior (1, 1: uniform)."),
      sdk::param("prior_beta", &ThompsonConfig::prior_beta, 1.0)
          .range(1e-9, 1e9)
          .doc("beta: β0 of the Beta(α0, β0) prior."),
      sdk::param("prior_mean", &ThompsonConfig::prior_mean, 0.0)
          .range(-1e9, 1e9)
          .doc("gaussian: the prior mean μ0 of every q*(a)."),
      sdk::param("prior_std", &ThompsonConfig::prior_std, 1.0)
          .range(1e-9, 1e9)
          .doc("gaussian: the prior standard deviation σ0 of every q*(a)."),
      sdk::param("noise_std", &ThompsonConfig::noise_std, 1.0)
          .range(1e-9, 1e9)
          .doc("gaussian: the known standard deviation σ of the rewards."));
};

// A draw from Gamma(shape, 1) (Marsaglia & Tsang 2000; shape < 1 through
// Gamma(shape + 1) · U^(1/shape)), and from Beta(a, b) as X / (X + Y).
double gamma_sample(sdk::Rng& rng, double shape);
double beta_sample(sdk::Rng& rng, double a, double b);

class Thompson final : public BanditAgent {
 public:
  Thompson(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
           const sdk::Host& host, uint64_t seed);

  // The posterior mean of q*(a).
  double posterior_mean(uint64_t a) const;

 protected:
  void start_run() override;
  // argmax_a θ(a), θ(a) drawn from the posterior; greedy: its mean.
  uint64_t select(bool explore) override;
  void update(uint64_t a, double reward) override;
  // beta: x = α, y = β; gaussian: x = N(a), y = ΣR.
  std::vector<std::vector<double>*> arrays() override { return {&x_, &y_}; }

 private:
  ThompsonConfig config_;
  std::vector<double> x_, y_, theta_;
};

}  // namespace rl::bandits
