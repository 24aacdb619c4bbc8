// rl/features/semi_gradient_td0.hpp — semi-gradient TD(0) for v̂(s, w) = w · x(s)
// (S&B §9.3, the boxed algorithm; linear case eq. 9.9).
#pragma once

#include <rl/features/feature_vector.hpp>
#include <vector>

namespace rl::features {

class SemiGradientTD0 {
 public:
  SemiGradientTD0(size_t d, double alpha, double gamma, double initial_weight = 0.0);

  double v(const FeatureVector& x) const { return x.dot(w_); }
  // One transition S → S' with reward R; `x_next` is ignored when S' is
  // terminal (v̂(terminal) = 0). Returns the TD error δ.
  double update(const FeatureVector& x, double reward, const FeatureVector& x_next, bool terminal);

  std::vector<double>& weights() { return w_; }
  const std::vector<double>& weights() const { return w_; }
  double alpha = 0.0, gamma = 1.0;

 private:
  std::vector<double> w_;
};

}  // namespace rl::features
