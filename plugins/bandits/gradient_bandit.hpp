// Gradient bandit algorithm (S&B 2.8): preferences H(a), the soft-max policy
// π(a) = e^H(a) / Σ_b e^H(b) (eq. 2.11), and stochastic gradient ascent
//   H(A) ← H(A) + α (R − R̄)(1 − π(A)),  H(a) ← H(a) − α (R − R̄) π(a), a ≠ A  (eq. 2.12)
// with the baseline R̄ the average of the rewards before this one (R̄_1 =
// R_1), or R̄ = 0 without a baseline.
#pragma once

#include "bandit_agent.hpp"

namespace rl::bandits {

struct GradientBanditConfig {
  double alpha;
  bool baseline;

  static constexpr auto schema = sdk::schema<GradientBanditConfig>(
      sdk::param("alpha", &GradientBanditConfig::alpha, 0.1)
          .range(0, 1e3)
          .doc("Step size α (0.1 and 0.4 in figure 2.5)."),
      sdk::param("baseline", &GradientBanditConfig::baseline, true)
          .doc("true: the average reward R̄ as baseline; false: R̄ = 0."));
};

class GradientBandit final : public BanditAgent {
 public:
  GradientBandit(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
                 const sdk::Host& host, uint64_t seed);

  const std::vector<double>& h() const { return h_; }
  const std::vector<double>& pi() const { return pi_; }

 protected:
  void start_run() override;
  // A ~ π when exploring, else argmax_a H(a).
  uint64_t select(bool explore) override;
  void update(uint64_t a, double reward) override;
  std::vector<std::vector<double>*> arrays() override { return {&h_, &pi_, &average_}; }

 private:
  void softmax();  // π from H (eq. 2.11)

  GradientBanditConfig config_;
  std::vector<double> h_, pi_;
  std::vector<double> average_;  // [0]: the mean of the rewards seen (size k for the checkpoint)
};

}  // namespace rl::bandits
