// rl/features/gradient_mc.hpp — gradient Monte Carlo for v̂(s, w) = w · x(s)
// (S&B §9.3, eq. 9.7 with the target U_t = G_t).
#pragma once

#include <rl/features/feature_vector.hpp>
#include <vector>

namespace rl::features {

class GradientMC {
 public:
  GradientMC(size_t d, double alpha, double gamma, double initial_weight = 0.0);

  double v(const FeatureVector& x) const { return x.dot(w_); }
  // Records S_t and R_{t+1} of the current episode.
  void record(const FeatureVector& x, double reward);
  // At the episode's end: for t = T−1 … 0, G ← γG + R_{t+1};
  // w ← w + α [G − v̂(S_t, w)] x(S_t). Clears the episode.
  void end_episode();

  std::vector<double>& weights() { return w_; }
  const std::vector<double>& weights() const { return w_; }
  double alpha = 0.0, gamma = 1.0;

 private:
  std::vector<double> w_;
  std::vector<FeatureVector> states_;
  std::vector<double> rewards_;
};

}  // namespace rl::features
